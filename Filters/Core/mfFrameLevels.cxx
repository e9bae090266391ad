#include "mfFrameLevels.h"

#include "mfError.h"
#include "mfFeatureEdges.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace mf {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Frame of a voxel fixed by two normals (a feature edge or corner): the metric directions m1 and
// m2 orthonormalised symmetrically (neither face is preferred when they are not orthogonal).
Eigen::Quaterniond fixedFrame(const Eigen::Vector3d& m1, const Eigen::Vector3d& m2)
{
  return canonicalQuaternion(
    quaternionFromMatrix(orthonormalFrame(m1.normalized(), m2.normalized())));
}
} // namespace

std::vector<double> FrameLevel::degrees() const
{
  std::vector<double> d(static_cast<std::size_t>(this->size()));
  for (long long v = 0; v < this->size(); ++v)
    d[static_cast<std::size_t>(v)] = this->degree(v);
  return d;
}

void setupLinks(FrameLevel& L)
{
  const FrameFieldInput& in = *L.in;
  const VoxelGrid& g = in.grid;
  const long long n = g.voxelCount();
  const double hmin = g.spacing.minCoeff();
  for (int a = 0; a < 3; ++a)
    L.weight[a] = (hmin / g.spacing[a]) * (hmin / g.spacing[a]);
  L.links.assign(static_cast<std::size_t>(n), 0);
  L.linkCount = 0;
  for (long long v = 0; v < n; ++v) {
    if (!L.inside(v))
      continue;
    const auto c = voxelIjk(g, v);
    for (int a = 0; a < 3; ++a) {
      if (c[a] + 1 >= g.dims[a])
        continue;
      const long long u = v + voxelStride(g, a);
      const Eigen::Quaterniond q = in.transportAt(a, v);
      if (!L.inside(u) || !in.coupled(a, v) || !q.coeffs().allFinite())
        continue;
      L.links[static_cast<std::size_t>(v)] |= std::uint8_t(1u << a);
      L.links[static_cast<std::size_t>(u)] |= std::uint8_t(1u << (3 + a));
      ++L.linkCount;
    }
  }
}

void ConstraintIndex::reset(long long n)
{
  const std::size_t words = static_cast<std::size_t>((n + 63) / 64);
  this->Bits.assign(words, 0);
  this->Before.assign(words, 0);
  this->Record.clear();
  this->Filled = 0;
}

void ConstraintIndex::add(long long v, int record)
{
  // The calls ascend: the words up to v's start after every voxel added so far (the words after
  // the last constrained voxel are never read).
  const std::size_t w = static_cast<std::size_t>(v >> 6);
  for (; this->Filled <= w; ++this->Filled)
    this->Before[this->Filled] = static_cast<std::uint32_t>(this->Record.size());
  this->Bits[w] |= std::uint64_t(1) << (v & 63);
  this->Record.push_back(record);
}

void setupConstraints(FrameLevel& L, const std::vector<BoundaryNormals>& normals)
{
  const FrameFieldInput& in = *L.in;
  const long long n = in.grid.voxelCount();
  L.kind.assign(static_cast<std::size_t>(n), VoxelKind::Masked);
  L.cIndex.reset(n);
  L.constraints.clear();
  L.boundaryCount = 0;
  for (long long v = 0; v < n; ++v) {
    if (!L.inside(v))
      continue;
    const BoundaryNormals& bn = normals[static_cast<std::size_t>(v)];
    if (bn.count == 0) {
      L.kind[static_cast<std::size_t>(v)] = VoxelKind::Interior;
      continue;
    }
    ++L.boundaryCount;
    const BoundaryConstraint c = boundaryConstraint(in.metricAt(v), bn);
    L.kind[static_cast<std::size_t>(v)] = c.kind;
    L.cIndex.add(v, L.constraints.add(c));
  }
}

BoundaryConstraint boundaryConstraint(const Eigen::Matrix3d& A, const BoundaryNormals& bn)
{
  BoundaryConstraint c;
  if (bn.count == 0)
    return c;
  // Metric directions m = A^-1 n: R_i parallel to m makes g F_i parallel to n (MATH.md 5).
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
  Eigen::Vector3d m[3];
  for (int k = 0; k < bn.count; ++k)
    m[k] = ldlt.solve(bn.n[k]).normalized();
  c.axis = m[0];
  // Two normals only where the source says the frame is fixed (a classified feature edge or
  // corner of the surface, an edge or corner of the mask); parallel ones cannot fix it.
  if (bn.count >= 2 && std::abs(m[0].dot(m[1])) < 1 - 1e-12) {
    c.kind = VoxelKind::Fixed;
    c.fixed = fixedFrame(m[0], m[1]);
  } else {
    c.kind = VoxelKind::Aligned;
  }
  return c;
}

void ConstraintRecords::clear()
{
  this->aligned.clear();
  this->fixed.clear();
}

int ConstraintRecords::add(const BoundaryConstraint& c)
{
  if (c.kind == VoxelKind::Fixed) {
    this->fixed.push_back(c.fixed);
    return static_cast<int>(this->fixed.size()) - 1;
  }
  this->aligned.emplace_back(c.axis);
  return static_cast<int>(this->aligned.size()) - 1;
}

void ConstraintRecords::apply(VoxelKind kind, int index, Eigen::Quaterniond& rot, SH9& x) const
{
  if (kind == VoxelKind::Aligned) {
    const AlignedProjection p = this->aligned[static_cast<std::size_t>(index)].project(x);
    rot = p.rotation;
    x = p.sh;
  } else if (kind == VoxelKind::Fixed) {
    rot = this->fixed[static_cast<std::size_t>(index)];
    x = frameSH(rot);
  }
}

void applyConstraint(const FrameLevel& L, long long v, Eigen::Quaterniond& rot, SH9& x)
{
  const VoxelKind k = L.kind[static_cast<std::size_t>(v)];
  if (k == VoxelKind::Aligned || k == VoxelKind::Fixed)
    L.constraints.apply(k, L.cIndex[v], rot, x);
}

Eigen::Quaterniond halfStepMove(const Eigen::Quaterniond (&H)[3])
{
  static const int orders[6][3] = {
    {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  Eigen::Quaterniond products[6];
  for (int o = 0; o < 6; ++o)
    products[o] = H[orders[o][2]] * H[orders[o][1]] * H[orders[o][0]];
  return quaternionMean(products, 6);
}

void prolongate(const FrameLevel& coarse,
                const std::vector<Eigen::Quaterniond>& coarseRot,
                const FrameLevel& fine,
                std::vector<Eigen::Quaterniond>& rot,
                std::vector<SH9>& x,
                const BlockLoop& blocks)
{
  const VoxelGrid& fg = fine.grid();
  const VoxelGrid& cg = coarse.grid();
  const FrameFieldInput& in = *fine.in;
  blocks.run([&](long long b, long long e) {
    for (long long f = b; f < e; ++f) {
      if (!fine.inside(f)) {
        rot[f] = Eigen::Quaterniond::Identity();
        x[f].setZero();
        continue;
      }
      const auto c = voxelIjk(fg, f);
      const long long P = voxelIndex(cg, c[0] / 2, c[1] / 2, c[2] / 2);
      // Half-steps along the three axes.
      Eigen::Quaterniond H[3];
      for (int a = 0; a < 3; ++a) {
        // The fine link between the two children along a in f's row.
        const long long first = (c[a] % 2 == 0) ? f : f - voxelStride(fg, a);
        H[a] = Eigen::Quaterniond::Identity();
        if (plusLink(fine.links[first], a)) {
          const Eigen::Quaterniond h = quaternionSqrt(in.transportAt(a, first));
          H[a] = c[a] % 2 == 1 ? h : h.conjugate();
        }
      }
      const Eigen::Quaterniond R = halfStepMove(H) * coarseRot[P];
      rot[f] = canonicalQuaternion(R.normalized());
      x[f] = frameSH(rot[f]);
      applyConstraint(fine, f, rot[f], x[f]);
    }
  });
}

FrameFieldInput restrictFrameFieldInput(const FrameFieldInput& f)
{
  const VoxelGrid& fg = f.grid;
  for (int a = 0; a < 3; ++a) {
    if (fg.dims[a] < 2 || fg.dims[a] % 2 != 0) {
      throw InputError("frame optimiser: cannot coarsen a grid with dimension " +
                       std::to_string(fg.dims[a]) + " (must be even)");
    }
  }
  FrameFieldInput c;
  c.grid.dims = {{fg.dims[0] / 2, fg.dims[1] / 2, fg.dims[2] / 2}};
  c.grid.spacing = 2 * fg.spacing;
  c.grid.origin = fg.origin + 0.5 * fg.spacing;
  c.surface = f.surface;
  c.boundary = f.boundary;
  const long long n = c.grid.voxelCount();
  c.mask.assign(static_cast<std::size_t>(n), 0);
  c.metricSqrt.assign(static_cast<std::size_t>(n), Eigen::Matrix3d::Identity());
  for (int a = 0; a < 3; ++a) {
    c.transport[a].assign(static_cast<std::size_t>(n), Eigen::Quaterniond(kNaN, kNaN, kNaN, kNaN));
    c.pairValid[a].assign(static_cast<std::size_t>(n), 0);
  }
  auto fineInside = [&](int i, int j, int k) { return f.mask[voxelIndex(fg, i, j, k)] != 0; };
  for (long long V = 0; V < n; ++V) {
    const auto C = voxelIjk(c.grid, V);
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    int count = 0;
    for (int dk = 0; dk < 2; ++dk)
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const long long u = voxelIndex(fg, 2 * C[0] + di, 2 * C[1] + dj, 2 * C[2] + dk);
          if (f.mask[u]) {
            sum += f.metricAt(u);
            ++count;
          }
        }
    if (count > 0) {
      c.mask[V] = 1;
      c.metricSqrt[V] = sum / count;
    }
  }
  for (long long V = 0; V < n; ++V) {
    if (!c.mask[V])
      continue;
    const auto C = voxelIjk(c.grid, V);
    for (int a = 0; a < 3; ++a) {
      if (C[a] + 1 >= c.grid.dims[a] || !c.mask[V + voxelStride(c.grid, a)])
        continue;
      const int b = (a + 1) % 3, d = (a + 2) % 3;
      Eigen::Quaterniond rows[4];
      int used = 0;
      for (int sb = 0; sb < 2; ++sb)
        for (int sd = 0; sd < 2; ++sd) {
          std::array<int, 3> idx;
          idx[b] = 2 * C[b] + sb;
          idx[d] = 2 * C[d] + sd;
          bool in[4];
          long long id[4];
          for (int t = 0; t < 4; ++t) {
            idx[a] = 2 * C[a] + t;
            id[t] = voxelIndex(fg, idx[0], idx[1], idx[2]);
            in[t] = fineInside(idx[0], idx[1], idx[2]);
          }
          if (!in[1] || !in[2] || !f.coupled(a, id[1]))
            continue; // the middle link is missing: this row does not connect the coarse voxels
          Eigen::Quaterniond R = f.transportAt(a, id[1]);
          if (in[0] && f.coupled(a, id[0]))
            R = R * quaternionSqrt(f.transportAt(a, id[0]));
          if (in[3] && f.coupled(a, id[2]))
            R = quaternionSqrt(f.transportAt(a, id[2])) * R;
          rows[used++] = R.normalized();
        }
      if (used > 0) {
        c.transport[a][V] = quaternionMean(rows, used);
        c.pairValid[a][V] = 1;
      }
    }
  }
  return c;
}

double maxLoopHolonomy(const FrameFieldInput& input)
{
  const VoxelGrid& g = input.grid;
  auto linked = [&](long long v, int a) {
    const auto c = voxelIjk(g, v);
    return c[a] + 1 < g.dims[a] && input.mask[v] && input.mask[v + voxelStride(g, a)] &&
           input.coupled(a, v) && input.transportAt(a, v).coeffs().allFinite();
  };
  double worst = 0;
  for (long long v = 0; v < g.voxelCount(); ++v) {
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3;
      if (!linked(v, a) || !linked(v, b) || !linked(v + voxelStride(g, a), b) ||
          !linked(v + voxelStride(g, b), a))
        continue;
      // a -> b: v -> v+e_a -> v+e_a+e_b -> v+e_b -> v, later factors on the left.
      const Eigen::Quaterniond H = input.transportAt(b, v).conjugate() *
                                   input.transportAt(a, v + voxelStride(g, b)).conjugate() *
                                   input.transportAt(b, v + voxelStride(g, a)) *
                                   input.transportAt(a, v);
      worst = std::max(worst, rotationAngle(H));
    }
  }
  return worst;
}

FrameHierarchy buildFrameHierarchy(const FrameFieldInput& input, const FrameOptimizerOptions& opt)
{
  FrameHierarchy h;
  h.levels.push_back(std::make_unique<FrameLevel>());
  h.levels.back()->in = &input;
  auto canCoarsen = [&](const VoxelGrid& g) {
    for (int a = 0; a < 3; ++a) {
      if (g.dims[a] % 2 != 0 || g.dims[a] < 2 * opt.coarsestSize)
        return false;
    }
    return true;
  };
  bool resolved = true;
  while (canCoarsen(h.levels.back()->grid())) {
    auto L = std::make_unique<FrameLevel>();
    L->owned = restrictFrameFieldInput(*h.levels.back()->in);
    L->in = &L->owned;
    // (Holonomy angles are at most pi: no need to compute them for the default limit.)
    if (resolved && opt.coarseToFine &&
        (opt.maxCoarseHolonomy >= 3.14159265358979323846 ||
         maxLoopHolonomy(L->owned) <= opt.maxCoarseHolonomy))
      ++h.resolvedDepth;
    else
      resolved = false;
    h.levels.push_back(std::move(L));
  }
  std::reverse(h.levels.begin(), h.levels.end());
  return h;
}

} // namespace mf
