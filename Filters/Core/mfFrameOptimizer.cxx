#include "mfFrameOptimizer.h"

#include "mfError.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <sstream>

namespace mf {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- link bits of a voxel ------------------------------------------------------------------
// bit a (0..2): coupled to v + e_a; bit 3 + a: coupled to v - e_a (that voxel's bit a).
inline bool plusLink(std::uint8_t l, int a)
{
  return (l >> a) & 1u;
}
inline bool minusLink(std::uint8_t l, int a)
{
  return (l >> (3 + a)) & 1u;
}

inline bool isIdentity(const Eigen::Quaterniond& q)
{
  return q.x() == 0 && q.y() == 0 && q.z() == 0;
}

// Whether voxels v and v + e_a (both inside, v not on the last layer) are coupled.
inline bool pairCoupled(const FrameFieldInput& in, int a, long long v)
{
  return in.pairValid[a].empty() || in.pairValid[a][static_cast<std::size_t>(v)] != 0;
}

std::string voxelName(const VoxelGrid& g, long long v)
{
  const auto c = voxelIjk(g, v);
  std::ostringstream s;
  s << "voxel " << v << " (" << c[0] << ", " << c[1] << ", " << c[2] << ")";
  return s.str();
}

// ---- geometry of the boundary surface ---------------------------------------------------------
// Closest point of triangle (a, b, c) to p, by the Voronoi regions of its vertices, edges and face
// (barycentric tests; exact enough for a distance, which is all it is used for).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

bool lexLess(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  for (int k = 0; k < 3; ++k) {
    if (a[k] != b[k])
      return a[k] < b[k];
  }
  return false;
}

// Sign-normalised normal: the first nonzero component positive (a line, not a direction).
Eigen::Vector3d canonicalLine(Eigen::Vector3d n)
{
  for (int k = 0; k < 3; ++k) {
    if (n[k] != 0) {
      if (n[k] < 0)
        n = -n;
      break;
    }
  }
  return n;
}

// ---- uniform random rotations (Shoemake), reproducible across platforms -----------------------
class SplitMix
{
public:
  explicit SplitMix(unsigned long long s) : State(s) {}
  unsigned long long next()
  {
    unsigned long long z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(this->next() >> 11) * 0x1.0p-53; }

private:
  unsigned long long State;
};

Eigen::Quaterniond randomRotation(SplitMix& rng)
{
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double twoPi = 6.283185307179586476925286766559;
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return canonicalQuaternion(Eigen::Quaterniond(b * std::cos(twoPi * u3),
                                                a * std::sin(twoPi * u2),
                                                a * std::cos(twoPi * u2),
                                                b * std::sin(twoPi * u3)));
}

// ---- one level of the solver ----------------------------------------------------------------
struct Level
{
  const FrameFieldInput* in = nullptr; // the finest input, or owned (coarse levels)
  FrameFieldInput owned;
  std::vector<std::uint8_t> links;
  std::vector<VoxelKind> kind;
  std::array<double, 3> weight{{1, 1, 1}};
  std::vector<double> degree; // sum of the weights of the voxel's links
  // Non-identity transports: dIndex[a][v] >= 0 indexes dTable (D of T_a[v]); -1 = identity/none.
  std::array<std::vector<int>, 3> dIndex;
  std::vector<WignerD> dTable;
  // Constraints: cIndex[v] indexes aligned (Aligned) or fixed (Fixed).
  std::vector<int> cIndex;
  std::vector<AlignedProjector> aligned;
  std::vector<Eigen::Quaterniond> fixedRotation;
  std::vector<SH9> fixedSH;
  long long linkCount = 0;
  long long boundaryCount = 0;

  const VoxelGrid& grid() const { return this->in->grid; }
  long long size() const { return this->in->grid.voxelCount(); }
  /// Frees the solver data (the input, links and kinds stay: prolongation reads them).
  void release()
  {
    this->dTable = {};
    this->aligned = {};
    this->fixedRotation = {};
    this->fixedSH = {};
    this->degree = {};
    for (auto& d : this->dIndex)
      d = {};
  }
  bool inside(long long v) const { return this->in->mask[static_cast<std::size_t>(v)] != 0; }
};

// Restricts the tangent space of a constrained voxel: aligned frames move in span(b0, b1), fixed
// ones not at all.
inline void constrain(const Level& L, long long v, SH9& u)
{
  switch (L.kind[static_cast<std::size_t>(v)]) {
    case VoxelKind::Interior:
      return;
    case VoxelKind::Aligned: {
      const AlignedProjector& P = L.aligned[static_cast<std::size_t>(L.cIndex[v])];
      u = P.basis(0) * P.basis(0).dot(u) + P.basis(1) * P.basis(1).dot(u);
      return;
    }
    default:
      u.setZero();
  }
}

// Calls f(weight, transported neighbour value) for every link of v: the neighbour's vector moved to
// v by D(R_qp) (q the neighbour, p = v).
template<class F>
inline void forEachTransported(const Level& L, const std::vector<SH9>& x, long long v, const F& f)
{
  const std::uint8_t l = L.links[static_cast<std::size_t>(v)];
  const VoxelGrid& g = L.grid();
  for (int a = 0; a < 3; ++a) {
    const long long s = voxelStride(g, a);
    if (plusLink(l, a)) {
      // q = v + e_a, R_qp = T_a[v]^T.
      const int d = L.dIndex[a][static_cast<std::size_t>(v)];
      const SH9& xq = x[static_cast<std::size_t>(v + s)];
      if (d < 0)
        f(L.weight[a], xq);
      else
        f(L.weight[a], L.dTable[static_cast<std::size_t>(d)].applyTranspose(xq));
    }
    if (minusLink(l, a)) {
      // q = v - e_a, R_qp = T_a[q].
      const int d = L.dIndex[a][static_cast<std::size_t>(v - s)];
      const SH9& xq = x[static_cast<std::size_t>(v - s)];
      if (d < 0)
        f(L.weight[a], xq);
      else
        f(L.weight[a], L.dTable[static_cast<std::size_t>(d)].apply(xq));
    }
  }
}

// (L x)_v = degree_v x_v - sum_links w D(R_qp) x_q.
inline SH9 laplacian(const Level& L, const std::vector<SH9>& x, long long v)
{
  SH9 out = L.degree[static_cast<std::size_t>(v)] * x[static_cast<std::size_t>(v)];
  forEachTransported(L, x, v, [&](double w, const SH9& t) { out -= w * t; });
  return out;
}

// Frame of a voxel with two or three distinct normals: axes m1 and m2 orthogonalised, in the
// metric.
Eigen::Quaterniond fixedFrame(const Eigen::Vector3d& m1, const Eigen::Vector3d& m2)
{
  Eigen::Matrix3d R;
  const Eigen::Vector3d e1 = m1.normalized();
  const Eigen::Vector3d e2 = (m2 - e1 * e1.dot(m2)).normalized();
  R.col(0) = e1;
  R.col(1) = e2;
  R.col(2) = e1.cross(e2);
  return canonicalQuaternion(quaternionFromMatrix(R));
}

// Links (both voxels inside, transport finite), weights, degrees and the cached D(R) of the
// non-identity transports. Sequential: cheap next to one MBO step, and the table order must be
// deterministic.
void setupLinks(Level& L)
{
  const FrameFieldInput& in = *L.in;
  const VoxelGrid& g = in.grid;
  const long long n = g.voxelCount();
  const double hmin = g.spacing.minCoeff();
  for (int a = 0; a < 3; ++a)
    L.weight[a] = (hmin / g.spacing[a]) * (hmin / g.spacing[a]);
  L.links.assign(static_cast<std::size_t>(n), 0);
  L.degree.assign(static_cast<std::size_t>(n), 0.0);
  L.dTable.clear();
  L.dTable.reserve(static_cast<std::size_t>(3 * n));
  L.linkCount = 0;
  for (int a = 0; a < 3; ++a)
    L.dIndex[a].assign(static_cast<std::size_t>(n), -1);
  for (long long v = 0; v < n; ++v) {
    if (!L.inside(v))
      continue;
    const auto c = voxelIjk(g, v);
    for (int a = 0; a < 3; ++a) {
      if (c[a] + 1 >= g.dims[a])
        continue;
      const long long u = v + voxelStride(g, a);
      const Eigen::Quaterniond& q = in.transport[a][static_cast<std::size_t>(v)];
      if (!L.inside(u) || !pairCoupled(in, a, v) || !q.coeffs().allFinite())
        continue;
      L.links[static_cast<std::size_t>(v)] |= std::uint8_t(1u << a);
      L.links[static_cast<std::size_t>(u)] |= std::uint8_t(1u << (3 + a));
      L.degree[static_cast<std::size_t>(v)] += L.weight[a];
      L.degree[static_cast<std::size_t>(u)] += L.weight[a];
      ++L.linkCount;
      if (!isIdentity(q)) {
        L.dIndex[a][static_cast<std::size_t>(v)] = static_cast<int>(L.dTable.size());
        L.dTable.emplace_back(q);
      }
    }
  }
}

// Kinds and boundary constraints from the voxels' normals.
void setupConstraints(Level& L, const std::vector<BoundaryNormals>& normals)
{
  const FrameFieldInput& in = *L.in;
  const long long n = in.grid.voxelCount();
  L.kind.assign(static_cast<std::size_t>(n), VoxelKind::Masked);
  L.cIndex.assign(static_cast<std::size_t>(n), -1);
  L.aligned.clear();
  L.fixedRotation.clear();
  L.fixedSH.clear();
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
    // Metric directions m = A^-1 n: R_i parallel to m makes g F_i parallel to n (MATH.md 5).
    const Eigen::Matrix3d& A = in.metricSqrt[static_cast<std::size_t>(v)];
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
    Eigen::Vector3d m[3];
    for (int k = 0; k < bn.count; ++k)
      m[k] = ldlt.solve(bn.n[k]).normalized();
    int second = -1;
    for (int k = 1; k < bn.count && second < 0; ++k) {
      if (std::abs(m[0].dot(m[k])) < 0.5) // at least 60 degrees apart
        second = k;
    }
    if (second > 0) {
      L.kind[static_cast<std::size_t>(v)] = VoxelKind::Fixed;
      L.cIndex[static_cast<std::size_t>(v)] = static_cast<int>(L.fixedRotation.size());
      const Eigen::Quaterniond q = fixedFrame(m[0], m[second]);
      L.fixedRotation.push_back(q);
      L.fixedSH.push_back(frameSH(q));
    } else {
      L.kind[static_cast<std::size_t>(v)] = VoxelKind::Aligned;
      L.cIndex[static_cast<std::size_t>(v)] = static_cast<int>(L.aligned.size());
      L.aligned.emplace_back(m[0]);
    }
  }
}

// The frame of voxel v after the constraints: aligned projection or the fixed frame.
void applyConstraint(const Level& L, long long v, Eigen::Quaterniond& rot, SH9& x)
{
  const VoxelKind k = L.kind[static_cast<std::size_t>(v)];
  if (k == VoxelKind::Aligned) {
    const AlignedProjection p = L.aligned[static_cast<std::size_t>(L.cIndex[v])].project(x);
    rot = p.rotation;
    x = p.sh;
  } else if (k == VoxelKind::Fixed) {
    rot = L.fixedRotation[static_cast<std::size_t>(L.cIndex[v])];
    x = L.fixedSH[static_cast<std::size_t>(L.cIndex[v])];
  }
}

// Smallest nonzero eigenvalue of the weighted scalar grid Laplacian, by inverse iteration with CG,
// deflating the constant of every connected component (its null space).
double smallestLaplacianEigenvalue(const Level& L)
{
  const VoxelGrid& g = L.grid();
  const long long n = g.voxelCount();
  std::vector<int> component(static_cast<std::size_t>(n), -1);
  int components = 0;
  std::vector<long long> stack;
  for (long long s = 0; s < n; ++s) {
    if (!L.inside(s) || component[s] >= 0)
      continue;
    component[s] = components;
    stack.assign(1, s);
    while (!stack.empty()) {
      const long long v = stack.back();
      stack.pop_back();
      const std::uint8_t l = L.links[v];
      for (int a = 0; a < 3; ++a) {
        const long long s2 = voxelStride(g, a);
        if (plusLink(l, a) && component[v + s2] < 0) {
          component[v + s2] = components;
          stack.push_back(v + s2);
        }
        if (minusLink(l, a) && component[v - s2] < 0) {
          component[v - s2] = components;
          stack.push_back(v - s2);
        }
      }
    }
    ++components;
  }
  auto apply = [&](const std::vector<double>& x, std::vector<double>& y) {
    for (long long v = 0; v < n; ++v) {
      if (component[v] < 0) {
        y[v] = 0;
        continue;
      }
      double s = L.degree[v] * x[v];
      const std::uint8_t l = L.links[v];
      for (int a = 0; a < 3; ++a) {
        if (plusLink(l, a))
          s -= L.weight[a] * x[v + voxelStride(g, a)];
        if (minusLink(l, a))
          s -= L.weight[a] * x[v - voxelStride(g, a)];
      }
      y[v] = s;
    }
  };
  auto deflate = [&](std::vector<double>& x) {
    std::vector<double> sum(static_cast<std::size_t>(components), 0.0);
    std::vector<long long> count(static_cast<std::size_t>(components), 0);
    for (long long v = 0; v < n; ++v) {
      if (component[v] >= 0) {
        sum[component[v]] += x[v];
        ++count[component[v]];
      }
    }
    for (long long v = 0; v < n; ++v) {
      if (component[v] >= 0)
        x[v] -= sum[component[v]] / static_cast<double>(count[component[v]]);
      else
        x[v] = 0;
    }
  };
  auto dot = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (long long v = 0; v < n; ++v)
      s += a[v] * b[v];
    return s;
  };
  std::vector<double> x(static_cast<std::size_t>(n)), y(x.size()), r(x.size()), p(x.size()),
    q(x.size());
  SplitMix rng(12345);
  for (auto& e : x)
    e = rng.uniform() - 0.5;
  deflate(x);
  double nx = std::sqrt(dot(x, x));
  if (!(nx > 0))
    return 1.0; // no non-constant vector (every component a single voxel): no diffusion scale
  for (auto& e : x)
    e /= nx;
  double lambda = 0;
  for (int outer = 0; outer < 60; ++outer) {
    // CG for L y = x on the deflated space (L is SPD there).
    std::fill(y.begin(), y.end(), 0.0);
    r = x;
    p = r;
    double rr = dot(r, r);
    const double rr0 = rr;
    for (int it = 0; it < 4000 && rr > 1e-24 * rr0; ++it) {
      apply(p, q);
      const double alpha = rr / dot(p, q);
      for (long long v = 0; v < n; ++v) {
        y[v] += alpha * p[v];
        r[v] -= alpha * q[v];
      }
      const double rrn = dot(r, r);
      for (long long v = 0; v < n; ++v)
        p[v] = r[v] + (rrn / rr) * p[v];
      rr = rrn;
    }
    deflate(y);
    const double ny = std::sqrt(dot(y, y));
    if (!(ny > 0))
      break;
    for (long long v = 0; v < n; ++v)
      x[v] = y[v] / ny;
    apply(x, q);
    const double next = dot(x, q);
    if (outer > 2 && std::abs(next - lambda) <= 1e-9 * next) {
      lambda = next;
      break;
    }
    lambda = next;
  }
  return lambda > 0 ? lambda : 1.0;
}

// Prolongation: fine voxel f from its parent P, moved by the half-steps of the fine transports
// from the parent centre to the child centre along each axis (sqrt(T) or its inverse).
void prolongate(const Level& coarse,
                const std::vector<Eigen::Quaterniond>& coarseRot,
                const Level& fine,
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
      // Half-steps along the three axes; they do not commute, so the product is averaged over
      // the 6 axis orders (any fixed order breaks the symmetries of the input between axes).
      Eigen::Quaterniond H[3];
      for (int a = 0; a < 3; ++a) {
        // The fine link between the two children along a in f's row.
        const long long first = (c[a] % 2 == 0) ? f : f - voxelStride(fg, a);
        H[a] = Eigen::Quaterniond::Identity();
        if (plusLink(fine.links[first], a)) {
          const Eigen::Quaterniond h = quaternionSqrt(in.transport[a][first]);
          H[a] = c[a] % 2 == 1 ? h : h.conjugate();
        }
      }
      static const int orders[6][3] = {
        {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
      Eigen::Quaterniond products[6];
      for (int o = 0; o < 6; ++o)
        products[o] = H[orders[o][2]] * H[orders[o][1]] * H[orders[o][0]];
      const Eigen::Quaterniond R = quaternionMean(products, 6) * coarseRot[P];
      rot[f] = canonicalQuaternion(R.normalized());
      x[f] = frameSH(rot[f]);
      applyConstraint(fine, f, rot[f], x[f]);
    }
  });
}

struct Workspace
{
  std::vector<SH9> x, y, r, p, q;
  std::vector<Eigen::Quaterniond> rot;
};

// Energy of x (direct sum of squared differences) and optionally the local energies.
double levelEnergy(const Level& L,
                   const std::vector<SH9>& x,
                   const BlockLoop& blocks,
                   std::vector<double>* local)
{
  const auto s = blocks.sum<1>([&](long long b, long long e, double* acc) {
    for (long long v = b; v < e; ++v) {
      if (!L.inside(v)) {
        if (local)
          (*local)[v] = 0;
        continue;
      }
      double ev = 0;
      forEachTransported(
        L, x, v, [&](double w, const SH9& t) { ev += w * (t - x[v]).squaredNorm(); });
      if (local)
        (*local)[v] = 0.5 * ev;
      acc[0] += 0.5 * ev;
    }
  });
  return s[0];
}

struct StepStats
{
  int cgIterations = 0;
  long long cold = 0;
  double change2 = 0, norm2 = 0; // ||x_new - x||^2, ||x||^2
  double projectionSeconds = 0;
};

// Start of an MBO iteration: warm start y = x of the heat step (I + tau L) y = x, residual
// r = -tau P L x, p = z = r / (1 + tau deg) (Jacobi). The same pass gives the energy of x (direct
// sum of squared differences, robust near 0), returned; *rz = r . z.
double startStep(const Level& L, Workspace& w, double tau, const BlockLoop& blocks, double* rz)
{
  const auto a0 = blocks.sum<2>([&](long long b, long long e, double* acc) {
    for (long long v = b; v < e; ++v) {
      w.y[v] = w.x[v];
      if (!L.inside(v)) {
        w.r[v].setZero();
        w.p[v].setZero();
        continue;
      }
      SH9 lx = L.degree[v] * w.x[v];
      double ev = 0;
      forEachTransported(L, w.x, v, [&](double wt, const SH9& t) {
        lx -= wt * t;
        ev += wt * (t - w.x[v]).squaredNorm();
      });
      acc[0] += 0.5 * ev;
      SH9 r = -tau * lx;
      constrain(L, v, r);
      w.r[v] = r;
      const double d = 1 + tau * L.degree[v];
      w.p[v] = r / d;
      acc[1] += r.squaredNorm() / d;
    }
  });
  *rz = a0[1];
  return a0[0];
}

// Rest of the iteration: PCG on the constrained space, then projection of every voxel.
StepStats finishStep(const Level& L,
                     Workspace& w,
                     double tau,
                     double rz,
                     const FrameOptimizerOptions& opt,
                     const BlockLoop& blocks)
{
  StepStats st;
  const double stop = opt.cgTolerance * opt.cgTolerance * rz;
  for (int it = 0; it < opt.cgMaxIterations && rz > stop && rz > 0; ++it) {
    const auto a1 = blocks.sum<1>([&](long long b, long long e, double* acc) {
      for (long long v = b; v < e; ++v) {
        if (!L.inside(v)) {
          w.q[v].setZero();
          continue;
        }
        SH9 q = w.p[v] + tau * laplacian(L, w.p, v);
        constrain(L, v, q);
        w.q[v] = q;
        acc[0] += w.p[v].dot(q);
      }
    });
    if (!(a1[0] > 0))
      break; // p = 0 up to round-off
    const double alpha = rz / a1[0];
    const auto a2 = blocks.sum<1>([&](long long b, long long e, double* acc) {
      for (long long v = b; v < e; ++v) {
        if (!L.inside(v))
          continue;
        w.y[v] += alpha * w.p[v];
        w.r[v] -= alpha * w.q[v];
        acc[0] += w.r[v].squaredNorm() / (1 + tau * L.degree[v]);
      }
    });
    ++st.cgIterations;
    const double beta = a2[0] / rz;
    rz = a2[0];
    if (rz <= stop)
      break;
    blocks.run([&](long long b, long long e) {
      for (long long v = b; v < e; ++v) {
        if (L.inside(v))
          w.p[v] = w.r[v] / (1 + tau * L.degree[v]) + beta * w.p[v];
      }
    });
  }
  // Projection onto the octahedral variety (warm-started) or onto the boundary constraint.
  const auto projectionStart = std::chrono::steady_clock::now();
  const auto a3 = blocks.sum<3>([&](long long b, long long e, double* acc) {
    for (long long v = b; v < e; ++v) {
      if (!L.inside(v))
        continue;
      SH9 nx;
      switch (L.kind[v]) {
        case VoxelKind::Interior: {
          const OctahedralProjection p = projectOctahedralWarm(w.y[v], w.rot[v], opt.projection);
          w.rot[v] = p.rotation;
          nx = p.sh;
          if (!p.warmAccepted)
            acc[2] += 1;
          break;
        }
        case VoxelKind::Aligned: {
          const AlignedProjection p = L.aligned[L.cIndex[v]].project(w.y[v]);
          w.rot[v] = p.rotation;
          nx = p.sh;
          break;
        }
        default:
          nx = w.x[v];
      }
      acc[0] += (nx - w.x[v]).squaredNorm();
      acc[1] += w.x[v].squaredNorm();
      w.x[v] = nx;
    }
  });
  st.change2 = a3[0];
  st.norm2 = a3[1];
  st.cold = static_cast<long long>(a3[2]);
  st.projectionSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - projectionStart).count();
  return st;
}

void checkFiniteOption(double v, const char* name, bool positive)
{
  if (!std::isfinite(v) || (positive ? !(v > 0) : !(v >= 0))) {
    std::ostringstream msg;
    msg << "frame optimiser: " << name << " must be finite and " << (positive ? "> 0" : ">= 0")
        << ", got " << v;
    throw InputError(msg.str());
  }
}
} // namespace

std::array<int, 3> voxelIjk(const VoxelGrid& g, long long v)
{
  const long long nx = g.dims[0], ny = g.dims[1];
  return {
    {static_cast<int>(v % nx), static_cast<int>((v / nx) % ny), static_cast<int>(v / (nx * ny))}};
}

Eigen::Vector3d voxelCentre(const VoxelGrid& g, long long v)
{
  const auto c = voxelIjk(g, v);
  return g.origin + Eigen::Vector3d(c[0] * g.spacing[0], c[1] * g.spacing[1], c[2] * g.spacing[2]);
}

long long voxelStride(const VoxelGrid& g, int a)
{
  return a == 0 ? 1 : a == 1 ? g.dims[0] : static_cast<long long>(g.dims[0]) * g.dims[1];
}

bool isBoundaryVoxel(const VoxelGrid& g, const std::vector<unsigned char>& mask, long long v)
{
  if (!mask[static_cast<std::size_t>(v)])
    return false;
  const auto c = voxelIjk(g, v);
  for (int a = 0; a < 3; ++a) {
    if (c[a] == 0 || c[a] + 1 == g.dims[a] || !mask[v - voxelStride(g, a)] ||
        !mask[v + voxelStride(g, a)])
      return true;
  }
  return false;
}

std::vector<BoundaryNormals> maskBoundaryNormals(const VoxelGrid& g,
                                                 const std::vector<unsigned char>& mask)
{
  std::vector<BoundaryNormals> out(static_cast<std::size_t>(g.voxelCount()));
  for (long long v = 0; v < g.voxelCount(); ++v) {
    if (!mask[v])
      continue;
    const auto c = voxelIjk(g, v);
    BoundaryNormals& bn = out[v];
    for (int a = 0; a < 3; ++a) {
      const bool lo = c[a] == 0 || !mask[v - voxelStride(g, a)];
      const bool hi = c[a] + 1 == g.dims[a] || !mask[v + voxelStride(g, a)];
      if (lo || hi)
        bn.n[bn.count++] = Eigen::Vector3d::Unit(a);
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
BoundarySurface::BoundarySurface(std::vector<std::array<Eigen::Vector3d, 3>> triangles)
  : Triangles(std::move(triangles))
{
  Eigen::AlignedBox3d box;
  this->Normals.resize(this->Triangles.size());
  double meanEdge = 0;
  for (std::size_t t = 0; t < this->Triangles.size(); ++t) {
    const auto& T = this->Triangles[t];
    const Eigen::Vector3d c = (T[1] - T[0]).cross(T[2] - T[0]);
    const double len = c.norm();
    if (!(T[0].allFinite() && T[1].allFinite() && T[2].allFinite()) || !(len > 0)) {
      std::ostringstream msg;
      msg << "boundary surface: triangle " << t << " (" << T[0].transpose() << "; "
          << T[1].transpose() << "; " << T[2].transpose() << ") is "
          << (len > 0 ? "not finite" : "degenerate (zero area)");
      throw InputError(msg.str());
    }
    this->Normals[t] = canonicalLine(c / len);
    for (const auto& p : T)
      box.extend(p);
    meanEdge += (T[1] - T[0]).norm() + (T[2] - T[1]).norm() + (T[0] - T[2]).norm();
  }
  if (this->Triangles.empty())
    return;
  meanEdge /= 3.0 * static_cast<double>(this->Triangles.size());
  // Cells about two mean edges wide, at most 64 per axis.
  const Eigen::Vector3d ext = box.sizes();
  this->Cell = std::max(2 * meanEdge, ext.maxCoeff() / 64);
  if (!(this->Cell > 0))
    this->Cell = 1;
  this->Lower = box.min();
  for (int a = 0; a < 3; ++a)
    this->Cells[a] = std::max(1, static_cast<int>(std::ceil(ext[a] / this->Cell)) + 1);
  const long long nc = static_cast<long long>(this->Cells[0]) * this->Cells[1] * this->Cells[2];
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(nc));
  for (std::size_t t = 0; t < this->Triangles.size(); ++t) {
    Eigen::AlignedBox3d tb;
    for (const auto& p : this->Triangles[t])
      tb.extend(p);
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::clamp(
        static_cast<int>((tb.min()[a] - this->Lower[a]) / this->Cell), 0, this->Cells[a] - 1);
      hi[a] = std::clamp(
        static_cast<int>((tb.max()[a] - this->Lower[a]) / this->Cell), 0, this->Cells[a] - 1);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          lists[i + this->Cells[0] * (j + static_cast<long long>(this->Cells[1]) * k)].push_back(
            static_cast<int>(t));
  }
  this->CellStart.assign(static_cast<std::size_t>(nc + 1), 0);
  for (long long c = 0; c < nc; ++c)
    this->CellStart[c + 1] = this->CellStart[c] + static_cast<int>(lists[c].size());
  this->CellItems.reserve(static_cast<std::size_t>(this->CellStart[nc]));
  for (const auto& l : lists)
    this->CellItems.insert(this->CellItems.end(), l.begin(), l.end());
}

BoundaryNormals BoundarySurface::nearestNormals(const Eigen::Vector3d& x,
                                                double tieTolerance,
                                                double* distance) const
{
  BoundaryNormals out;
  if (this->Triangles.empty())
    return out;
  // Search shells of cells around x's (clamped) cell. After shell k, every unvisited triangle
  // lies entirely in cells at Chebyshev index > k, hence farther than k * Cell - (distance from x
  // to its cell, which is 0 inside the grid or measured by `outside`).
  int home[3];
  double outside = 0;
  for (int a = 0; a < 3; ++a) {
    const double u = (x[a] - this->Lower[a]) / this->Cell;
    const int c = static_cast<int>(std::floor(u));
    home[a] = std::clamp(c, 0, this->Cells[a] - 1);
    if (u < 0)
      outside = std::max(outside, -u * this->Cell);
    if (u > this->Cells[a])
      outside = std::max(outside, (u - this->Cells[a]) * this->Cell);
  }
  struct Hit
  {
    double d;
    int t;
  };
  std::vector<Hit> hits;
  double best = std::numeric_limits<double>::infinity();
  const int maxShell = std::max({this->Cells[0], this->Cells[1], this->Cells[2]});
  for (int k = 0; k <= maxShell; ++k) {
    for (int dk = -k; dk <= k; ++dk)
      for (int dj = -k; dj <= k; ++dj)
        for (int di = -k; di <= k; ++di) {
          if (std::max({std::abs(di), std::abs(dj), std::abs(dk)}) != k)
            continue;
          const int i = home[0] + di, j = home[1] + dj, l = home[2] + dk;
          if (i < 0 || j < 0 || l < 0 || i >= this->Cells[0] || j >= this->Cells[1] ||
              l >= this->Cells[2])
            continue;
          const long long c = i + this->Cells[0] * (j + static_cast<long long>(this->Cells[1]) * l);
          for (int s = this->CellStart[c]; s < this->CellStart[c + 1]; ++s) {
            const int t = this->CellItems[s];
            const auto& T = this->Triangles[t];
            const double d = (closestOnTriangle(x, T[0], T[1], T[2]) - x).norm();
            if (d <= best + tieTolerance) {
              hits.push_back({d, t});
              best = std::min(best, d);
            }
          }
        }
    if (best + tieTolerance < k * this->Cell - outside)
      break;
  }
  // Keep ties, order them independently of the triangle order, merge near-parallel normals.
  std::vector<Hit> ties;
  for (const Hit& h : hits) {
    if (h.d <= best + tieTolerance)
      ties.push_back(h);
  }
  std::sort(ties.begin(), ties.end(), [&](const Hit& a, const Hit& b) {
    if (a.d != b.d)
      return a.d < b.d;
    return lexLess(this->Normals[a.t], this->Normals[b.t]);
  });
  const double cos30 = 0.86602540378443864676;
  for (const Hit& h : ties) {
    const Eigen::Vector3d& n = this->Normals[h.t];
    bool merged = false;
    for (int k = 0; k < out.count; ++k)
      merged = merged || std::abs(out.n[k].dot(n)) > cos30;
    if (!merged && out.count < 3)
      out.n[out.count++] = n;
  }
  if (distance)
    *distance = best;
  return out;
}

std::vector<BoundaryNormals> surfaceBoundaryNormals(const VoxelGrid& g,
                                                    const std::vector<unsigned char>& mask,
                                                    const BoundarySurface& surface,
                                                    const ParallelFor& parallelFor)
{
  std::vector<BoundaryNormals> out(static_cast<std::size_t>(g.voxelCount()));
  const double tie = 1e-6 * g.spacing.minCoeff();
  const ParallelFor pf = parallelFor ? parallelFor : threadParallelFor();
  BlockLoop blocks(pf, g.voxelCount());
  blocks.run([&](long long b, long long e) {
    for (long long v = b; v < e; ++v) {
      if (isBoundaryVoxel(g, mask, v))
        out[v] = surface.nearestNormals(voxelCentre(g, v), tie);
    }
  });
  // A boundary voxel must get a normal even if the surface is degenerate around it.
  for (long long v = 0; v < g.voxelCount(); ++v) {
    if (isBoundaryVoxel(g, mask, v) && out[v].count == 0)
      throw InputError("boundary surface: no triangle found near boundary " + voxelName(g, v));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
void FrameFieldInput::validate() const
{
  const VoxelGrid& g = this->grid;
  for (int a = 0; a < 3; ++a) {
    if (g.dims[a] < 1) {
      std::ostringstream msg;
      msg << "frame optimiser: grid dimension " << a << " is " << g.dims[a] << " (must be >= 1)";
      throw InputError(msg.str());
    }
    if (!(g.spacing[a] > 0) || !std::isfinite(g.spacing[a]) || !std::isfinite(g.origin[a])) {
      std::ostringstream msg;
      msg << "frame optimiser: grid spacing " << g.spacing.transpose() << " / origin "
          << g.origin.transpose() << " must be finite with positive spacing";
      throw InputError(msg.str());
    }
  }
  const std::size_t n = static_cast<std::size_t>(g.voxelCount());
  auto sizeError = [&](const char* what, std::size_t got) {
    std::ostringstream msg;
    msg << "frame optimiser: " << what << " has " << got << " entries, the grid " << g.dims[0]
        << " x " << g.dims[1] << " x " << g.dims[2] << " has " << n << " voxels";
    throw InputError(msg.str());
  };
  if (this->mask.size() != n)
    sizeError("the mask", this->mask.size());
  if (this->metricSqrt.size() != n)
    sizeError("MetricSqrt", this->metricSqrt.size());
  const char* names[3] = {"the +x transport", "the +y transport", "the +z transport"};
  const char* valid[3] = {"PairValid (x)", "PairValid (y)", "PairValid (z)"};
  for (int a = 0; a < 3; ++a) {
    if (this->transport[a].size() != n)
      sizeError(names[a], this->transport[a].size());
    if (!this->pairValid[a].empty() && this->pairValid[a].size() != n)
      sizeError(valid[a], this->pairValid[a].size());
  }
  long long inside = 0;
  for (long long v = 0; v < g.voxelCount(); ++v) {
    if (!this->mask[v])
      continue;
    ++inside;
    const Eigen::Matrix3d& A = this->metricSqrt[v];
    const Eigen::Matrix3d S = 0.5 * (A + A.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S, Eigen::EigenvaluesOnly);
    if (!A.allFinite() ||
        (A - A.transpose()).cwiseAbs().maxCoeff() > 1e-9 * A.cwiseAbs().maxCoeff() ||
        !(eig.eigenvalues()[0] > 0)) {
      std::ostringstream msg;
      msg << "frame optimiser: MetricSqrt at " << voxelName(g, v)
          << " is not a finite symmetric positive definite matrix: [" << A.row(0) << "; "
          << A.row(1) << "; " << A.row(2) << "]";
      throw InputError(msg.str());
    }
    const auto c = voxelIjk(g, v);
    for (int a = 0; a < 3; ++a) {
      if (c[a] + 1 >= g.dims[a] || !this->mask[v + voxelStride(g, a)] || !pairCoupled(*this, a, v))
        continue;
      const Eigen::Quaterniond& q = this->transport[a][v];
      if (!q.coeffs().allFinite() || std::abs(q.norm() - 1) > 1e-6) {
        std::ostringstream msg;
        msg << "frame optimiser: the transport from " << voxelName(g, v) << " along +"
            << "xyz"[a] << " is not a unit quaternion: (" << q.w() << ", " << q.x() << ", " << q.y()
            << ", " << q.z() << ")";
        throw InputError(msg.str());
      }
    }
  }
  if (inside == 0)
    throw InputError("frame optimiser: the domain is empty (every voxel is masked)");
}

void FrameOptimizerOptions::validate() const
{
  if (this->maxIterations < 1) {
    throw InputError("frame optimiser: maxIterations must be >= 1, got " +
                     std::to_string(this->maxIterations));
  }
  checkFiniteOption(this->tauMult, "tauMult", true);
  checkFiniteOption(this->tauExp, "tauExp", false);
  checkFiniteOption(this->refineTau, "refineTau", true);
  if (!(this->maxCoarseHolonomy >= 0)) {
    throw InputError("frame optimiser: maxCoarseHolonomy must be >= 0");
  }
  checkFiniteOption(this->relativeTolerance, "relativeTolerance", false);
  checkFiniteOption(this->cgTolerance, "cgTolerance", false);
  if (this->cgMaxIterations < 1) {
    throw InputError("frame optimiser: cgMaxIterations must be >= 1, got " +
                     std::to_string(this->cgMaxIterations));
  }
  if (this->coarsestSize < 1) {
    throw InputError("frame optimiser: coarsestSize must be >= 1, got " +
                     std::to_string(this->coarsestSize));
  }
}

// ---------------------------------------------------------------------------------------------
Eigen::Quaterniond quaternionMean(const Eigen::Quaterniond* q, int n)
{
  Eigen::Vector4d s = Eigen::Vector4d::Zero();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector4d c = q[k].coeffs();
    s += (c.dot(q[0].coeffs()) < 0 ? -c : c);
  }
  const double len = s.norm();
  if (!(len > 0))
    return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::Vector4d(s / len));
}

Eigen::Quaterniond quaternionSqrt(const Eigen::Quaterniond& q)
{
  // With w >= 0, (1 + q) / |1 + q| halves the angle about the same axis (never zero).
  const Eigen::Quaterniond c = canonicalQuaternion(q.normalized());
  Eigen::Vector4d s = c.coeffs();
  s[3] += 1; // Eigen stores (x, y, z, w)
  return Eigen::Quaterniond(Eigen::Vector4d(s / s.norm()));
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
            sum += f.metricSqrt[u];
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
          if (!in[1] || !in[2] || !pairCoupled(f, a, id[1]))
            continue; // the middle link is missing: this row does not connect the coarse voxels
          Eigen::Quaterniond R = f.transport[a][id[1]];
          if (in[0] && pairCoupled(f, a, id[0]))
            R = R * quaternionSqrt(f.transport[a][id[0]]);
          if (in[3] && pairCoupled(f, a, id[2]))
            R = quaternionSqrt(f.transport[a][id[2]]) * R;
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

double frameOptimizerBytes(long long voxels)
{
  // Per voxel of a level: 5 SH work vectors (360), rotation (32), kind/links/indices (~22), the
  // cached D(R) phases of up to 3 transports (576), the degree (8), an aligned projector for
  // boundary voxels (~10 % at 64^3, 456 bytes each); the result adds rotation, SH, local energy
  // and kind (113). Coarse levels add 1/7 of this plus their own inputs (~210 per coarse voxel).
  const double perVoxel = 360 + 32 + 22 + 576 + 8 + 46 + 113;
  const double v = static_cast<double>(voxels);
  return v * perVoxel * (8.0 / 7.0) + v / 7.0 * 210.0 + (1 << 20);
}

double maxLoopHolonomy(const FrameFieldInput& input)
{
  const VoxelGrid& g = input.grid;
  auto linked = [&](long long v, int a) {
    const auto c = voxelIjk(g, v);
    return c[a] + 1 < g.dims[a] && input.mask[v] && input.mask[v + voxelStride(g, a)] &&
           pairCoupled(input, a, v) && input.transport[a][v].coeffs().allFinite();
  };
  double worst = 0;
  for (long long v = 0; v < g.voxelCount(); ++v) {
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3;
      if (!linked(v, a) || !linked(v, b) || !linked(v + voxelStride(g, a), b) ||
          !linked(v + voxelStride(g, b), a))
        continue;
      // a -> b: v -> v+e_a -> v+e_a+e_b -> v+e_b -> v, later factors on the left.
      const Eigen::Quaterniond H =
        input.transport[b][v].conjugate() * input.transport[a][v + voxelStride(g, b)].conjugate() *
        input.transport[b][v + voxelStride(g, a)] * input.transport[a][v];
      worst = std::max(worst, rotationAngle(H));
    }
  }
  return worst;
}

double frameFieldEnergy(const FrameFieldInput& input,
                        const std::vector<Eigen::Quaterniond>& rotation)
{
  const VoxelGrid& g = input.grid;
  const double hmin = g.spacing.minCoeff();
  double E = 0;
  for (long long v = 0; v < g.voxelCount(); ++v) {
    if (!input.mask[v])
      continue;
    const auto c = voxelIjk(g, v);
    const SH9 xv = frameSH(rotation[v]);
    for (int a = 0; a < 3; ++a) {
      if (c[a] + 1 >= g.dims[a])
        continue;
      const long long u = v + voxelStride(g, a);
      if (!input.mask[u] || !pairCoupled(input, a, v) ||
          !input.transport[a][v].coeffs().allFinite())
        continue;
      const double w = (hmin / g.spacing[a]) * (hmin / g.spacing[a]);
      // q = v, p = u: ||D(R_qp) x_q - x_p||^2.
      E += w * (applyWigner(input.transport[a][v], xv) - frameSH(rotation[u])).squaredNorm();
    }
  }
  return E;
}

// ---------------------------------------------------------------------------------------------
FrameFieldResult optimizeFrameField(const FrameFieldInput& input, const FrameOptimizerOptions& opt)
{
  input.validate();
  opt.validate();
  const ParallelFor pf = opt.parallelFor ? opt.parallelFor : threadParallelFor(opt.threads);

  // The hierarchy, coarse first. Built even without coarse-to-fine: the coarsest level gives
  // lambda_1 cheaply (its transports are then never used).
  std::vector<std::unique_ptr<Level>> levels;
  levels.push_back(std::make_unique<Level>());
  levels.back()->in = &input;
  auto canCoarsen = [&](const VoxelGrid& g) {
    for (int a = 0; a < 3; ++a) {
      if (g.dims[a] % 2 != 0 || g.dims[a] < 2 * opt.coarsestSize)
        return false;
    }
    return true;
  };
  // Levels up to `resolved` (counted from the finest) resolve the connection; coarser ones only
  // serve lambda_1.
  int resolvedDepth = 0;
  bool resolved = true;
  while (canCoarsen(levels.back()->grid())) {
    auto L = std::make_unique<Level>();
    L->owned = restrictFrameFieldInput(*levels.back()->in);
    L->in = &L->owned;
    // (Holonomy angles are at most pi: no need to compute them for the default limit.)
    if (resolved && opt.coarseToFine &&
        (opt.maxCoarseHolonomy >= 3.14159265358979323846 ||
         maxLoopHolonomy(L->owned) <= opt.maxCoarseHolonomy))
      ++resolvedDepth;
    else
      resolved = false;
    levels.push_back(std::move(L));
  }
  std::reverse(levels.begin(), levels.end());
  const int finest = static_cast<int>(levels.size()) - 1;
  const bool given = !opt.initialRotation.empty();
  if (given && opt.initialRotation.size() != static_cast<std::size_t>(input.grid.voxelCount())) {
    throw InputError("frame optimiser: initialRotation has " +
                     std::to_string(opt.initialRotation.size()) + " entries, the grid has " +
                     std::to_string(input.grid.voxelCount()) + " voxels");
  }
  const int first = given ? finest : finest - resolvedDepth;

  // lambda_1 on the coarsest level, scaled by 1/4 per refinement (the spacing halves).
  setupLinks(*levels[0]);
  const double lambdaCoarsest = smallestLaplacianEigenvalue(*levels[0]);

  FrameFieldResult result;
  double totalWork = 0, doneWork = 0;
  for (int l = first; l <= finest; ++l)
    totalWork += static_cast<double>(levels[l]->size());

  Workspace w;
  for (int l = first; l <= finest; ++l) {
    const auto levelStart = std::chrono::steady_clock::now();
    Level& L = *levels[l];
    const VoxelGrid& g = L.grid();
    const long long n = g.voxelCount();
    BlockLoop blocks(pf, n);
    setupLinks(L);
    setupConstraints(L,
                     L.in->surface.empty()
                       ? maskBoundaryNormals(g, L.in->mask)
                       : surfaceBoundaryNormals(g, L.in->mask, L.in->surface, pf));
    std::vector<Eigen::Quaterniond> rot(static_cast<std::size_t>(n),
                                        Eigen::Quaterniond::Identity());
    w.x.assign(static_cast<std::size_t>(n), SH9::Zero());
    if (l == first) {
      SplitMix rng(opt.seed);
      for (long long v = 0; v < n; ++v) {
        if (!L.inside(v))
          continue;
        if (given) {
          const Eigen::Quaterniond& q = opt.initialRotation[static_cast<std::size_t>(v)];
          if (!q.coeffs().allFinite() || !(q.norm() > 0))
            throw InputError("frame optimiser: initialRotation at voxel " + std::to_string(v) +
                             " is zero or not finite");
          rot[v] = canonicalQuaternion(q.normalized());
        } else if (opt.initialField == InitialField::Random)
          rot[v] = randomRotation(rng);
        w.x[v] = frameSH(rot[v]);
        applyConstraint(L, v, rot[v], w.x[v]);
      }
    } else {
      prolongate(*levels[l - 1], w.rot, L, rot, w.x, blocks);
      levels[l - 1]->release();
    }
    w.rot.swap(rot);
    rot = {};
    w.y.assign(w.x.size(), SH9::Zero());
    w.r.assign(w.x.size(), SH9::Zero());
    w.p.assign(w.x.size(), SH9::Zero());
    w.q.assign(w.x.size(), SH9::Zero());

    FrameFieldLevelReport rep;
    rep.dims = g.dims;
    rep.lambda1 = lambdaCoarsest / std::pow(4.0, l);
    const double energyFloor = 1e-14 * static_cast<double>(std::max<long long>(L.linkCount, 1));
    double prevEnergy = 0, prevChange = 0;
    for (int it = 1;; ++it) {
      // Coarsest level: Palmer's schedule in the level's own lambda_1. Refinement levels start
      // from the prolongated (2x2x2-blocky) field: refineTau / it^tauExp in fine grid units.
      const double tau =
        l == first && !given
          ? opt.tauMult / (rep.lambda1 * std::pow(static_cast<double>(it), opt.tauExp))
          : opt.refineTau / std::pow(static_cast<double>(it), opt.tauExp);
      // E of the field after iteration it - 1 (the same pass starts the heat step's CG).
      double rz = 0;
      const double E = startStep(L, w, tau, blocks, &rz);
      if (it == 1) {
        rep.initialEnergy = E;
      } else {
        result.energyHistory.push_back(E);
        rep.converged = std::abs(E - prevEnergy) <= opt.relativeTolerance * prevEnergy ||
                        prevChange <= opt.relativeTolerance || E <= energyFloor;
      }
      rep.finalEnergy = E;
      if (rep.converged || it > opt.maxIterations || result.aborted)
        break;
      const StepStats st = finishStep(L, w, tau, rz, opt, blocks);
      ++rep.iterations;
      rep.cgIterations += st.cgIterations;
      rep.coldProjections += st.cold;
      rep.projectionSeconds += st.projectionSeconds;
      prevEnergy = E;
      prevChange = st.norm2 > 0 ? std::sqrt(st.change2 / st.norm2) : 0;
      const double progress =
        (doneWork + static_cast<double>(n) * it / opt.maxIterations) / totalWork;
      if (opt.progress && !opt.progress(std::min(progress, 1.0)))
        result.aborted = true; // the energy of the current field is still recorded
    }
    rep.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - levelStart).count();
    result.totalIterations += rep.iterations;
    result.levels.push_back(rep);
    doneWork += static_cast<double>(n);
  }

  // Output on the finest grid.
  Level& F = *levels[finest];
  BlockLoop blocks(pf, F.size());
  result.kind = F.kind;
  result.localEnergy.assign(static_cast<std::size_t>(F.size()), 0.0);
  result.finalEnergy = levelEnergy(F, w.x, blocks, &result.localEnergy);
  result.rotation = std::move(w.rot);
  result.sh = std::move(w.x);
  for (long long v = 0; v < F.size(); ++v) {
    if (!F.inside(v)) {
      result.rotation[v] = Eigen::Quaterniond::Identity();
      result.sh[v].setZero();
    }
  }
  return result;
}
} // namespace mf
