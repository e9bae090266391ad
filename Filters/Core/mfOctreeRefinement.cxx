#include "mfOctreeRefinement.h"

#include "mfError.h"
#include "mfTransporterPool.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <unordered_map>

namespace mf {
namespace {
// The singular points hashed on a uniform grid, for distance queries.
class PointBuckets
{
public:
  PointBuckets(const std::vector<Eigen::Vector3d>& points, const Octree& tree, int level)
    : Points(points)
  {
    this->Origin = Eigen::Vector3d(tree.box()[0], tree.box()[2], tree.box()[4]);
    this->Cell = tree.cellSize(std::max(0, level - 2)).maxCoeff();
    for (int p = 0; p < static_cast<int>(points.size()); ++p)
      this->Buckets[this->key(this->cellOf(points[static_cast<std::size_t>(p)]))].push_back(p);
  }

  /// Whether a point lies within r of x.
  bool within(const Eigen::Vector3d& x, double r) const
  {
    const std::array<long long, 3> lo = this->cellOf(x - Eigen::Vector3d::Constant(r));
    const std::array<long long, 3> hi = this->cellOf(x + Eigen::Vector3d::Constant(r));
    for (long long k = lo[2]; k <= hi[2]; ++k)
      for (long long j = lo[1]; j <= hi[1]; ++j)
        for (long long i = lo[0]; i <= hi[0]; ++i) {
          const auto it = this->Buckets.find(this->key({{i, j, k}}));
          if (it == this->Buckets.end())
            continue;
          for (const int p : it->second)
            if ((this->Points[static_cast<std::size_t>(p)] - x).norm() <= r)
              return true;
        }
    return false;
  }

private:
  std::array<long long, 3> cellOf(const Eigen::Vector3d& x) const
  {
    std::array<long long, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<long long>(std::floor((x[a] - this->Origin[a]) / this->Cell));
    return c;
  }
  static long long key(const std::array<long long, 3>& c)
  {
    return ((c[2] + (1 << 20)) << 42) ^ ((c[1] + (1 << 20)) << 21) ^ (c[0] + (1 << 20));
  }
  const std::vector<Eigen::Vector3d>& Points;
  Eigen::Vector3d Origin;
  double Cell = 1;
  std::unordered_map<long long, std::vector<int>> Buckets;
};

Eigen::Matrix3d metricAt(const TetMesh& mesh,
                         const Connection& connection,
                         const Eigen::Vector3d& x,
                         bool* ok)
{
  const int tet = mesh.findTet(x);
  *ok = tet >= 0;
  return tet >= 0 ? connection.metricSqrt(tet, x) : Eigen::Matrix3d::Zero();
}
} // namespace

void OctreeRefinementOptions::validate() const
{
  auto level = [](int l, const char* name) {
    if (l < -1 || l > 15)
      throw InputError(std::string("octree refinement: ") + name +
                       " must be -1 (off) or in [0, 15], got " + std::to_string(l));
  };
  level(this->minimumLevel, "minimumLevel");
  level(this->boundaryLevel, "boundaryLevel");
  level(this->metricLevel, "metricLevel");
  level(this->holonomyLevel, "holonomyLevel");
  level(this->singularLevel, "singularLevel");
  auto nonNegative = [](double v, const char* name) {
    if (!std::isfinite(v) || !(v >= 0)) {
      std::ostringstream msg;
      msg << "octree refinement: " << name << " must be finite and >= 0, got " << v;
      throw InputError(msg.str());
    }
  };
  nonNegative(this->boundaryBand, "boundaryBand");
  nonNegative(this->metricThreshold, "metricThreshold");
  nonNegative(this->holonomyThreshold, "holonomyThreshold");
  nonNegative(this->singularBand, "singularBand");
  for (const Eigen::Vector3d& p : this->singularPoints)
    if (!p.allFinite())
      throw InputError("octree refinement: a singular point is not finite");
}

double metricVariation(const Octree& tree,
                       int node,
                       const TetMesh& mesh,
                       const Connection& connection)
{
  const Eigen::Vector3d c = tree.centre(node);
  const Eigen::Vector3d h = tree.cellSize(tree.node(node).level);
  bool ok = false;
  const Eigen::Matrix3d A = metricAt(mesh, connection, c, &ok);
  if (!ok)
    return 0;
  double sum2 = 0;
  for (int a = 0; a < 3; ++a) {
    // Central difference over the cube; one-sided (doubled) where an end lies outside.
    Eigen::Vector3d lo = c, hi = c;
    lo[a] -= 0.5 * h[a];
    hi[a] += 0.5 * h[a];
    bool okLo = false, okHi = false;
    const Eigen::Matrix3d Alo = metricAt(mesh, connection, lo, &okLo);
    const Eigen::Matrix3d Ahi = metricAt(mesh, connection, hi, &okHi);
    double d = 0;
    if (okLo && okHi)
      d = (Ahi - Alo).norm();
    else if (okHi)
      d = 2 * (Ahi - A).norm();
    else if (okLo)
      d = 2 * (A - Alo).norm();
    sum2 += d * d;
  }
  return std::sqrt(sum2) / A.norm();
}

double cubeFaceHolonomy(const Octree& tree, int node, MeshTransporter& transporter)
{
  const Eigen::Vector3d lo = tree.centre(node) - 0.5 * tree.cellSize(tree.node(node).level);
  const Eigen::Vector3d h = tree.cellSize(tree.node(node).level);
  auto corner = [&](int o) {
    return Eigen::Vector3d(
      lo[0] + ((o & 1) ? h[0] : 0), lo[1] + ((o & 2) ? h[1] : 0), lo[2] + ((o & 4) ? h[2] : 0));
  };
  // The 12 edges once: edge (o, a) from corner o (bit a clear) to o + 2^a.
  Eigen::Matrix3d edge[8][3];
  bool valid[8][3] = {};
  for (int o = 0; o < 8; ++o)
    for (int a = 0; a < 3; ++a)
      if (!(o & (1 << a))) {
        const SegmentTransport t = transporter.transport(corner(o), corner(o | (1 << a)));
        valid[o][a] = t.valid;
        edge[o][a] = t.rotation;
      }
  double worst = 0;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3, B = 1 << b, C = 1 << c;
    for (int side = 0; side < 2; ++side) {
      // c00 -> c10 -> c11 -> c01 -> c00 (right-handed about +a).
      const int c00 = side << a;
      if (!valid[c00][b] || !valid[c00 | B][c] || !valid[c00 | C][b] || !valid[c00][c])
        continue;
      const Eigen::Matrix3d H =
        edge[c00][c].transpose() * edge[c00 | C][b].transpose() * edge[c00 | B][c] * edge[c00][b];
      worst = std::max(worst, std::acos(std::clamp(0.5 * (H.trace() - 1), -1.0, 1.0)));
    }
  }
  return worst;
}

struct OctreeCriteria::Buckets : PointBuckets
{
  using PointBuckets::PointBuckets;
};

OctreeCriteria::OctreeCriteria(const Octree& tree,
                               const OctreeRefinementOptions& options,
                               const OctreeRefinementInput& input)
  : Tree(tree), Options(options), Input(input)
{
  options.validate();
  if (options.boundaryLevel >= 0 && (!input.surface || input.surface->empty()))
    throw InputError("octree refinement: the boundary criterion needs the boundary surface");
  if ((options.metricLevel >= 0 || options.holonomyLevel >= 0) &&
      (!input.mesh || !input.connection))
    throw InputError(
      "octree refinement: the metric and holonomy criteria need the mesh and its connection");
  if (options.holonomyLevel >= 0)
    this->Transporters.reset(
      new MeshTransporterPool(*input.mesh, *input.connection, input.transport));
  if (options.singularLevel >= 0 && !options.singularPoints.empty())
    this->SingularPoints.reset(new Buckets(options.singularPoints, tree, options.singularLevel));
}

OctreeCriteria::~OctreeCriteria() = default;

unsigned OctreeCriteria::firing(int n, bool all) const
{
  const OctreeRefinementOptions& o = this->Options;
  const int l = this->Tree.node(n).level;
  unsigned out = 0;
  if (l < o.minimumLevel) {
    out |= Base;
    if (!all)
      return out;
  }
  const Eigen::Vector3d h = this->Tree.cellSize(l);
  const double halfDiagonal = 0.5 * h.norm();
  if (l < o.boundaryLevel) {
    if (this->Input.surface->within(this->Tree.centre(n),
                                    halfDiagonal + o.boundaryBand * h.maxCoeff())) {
      out |= Boundary;
      if (!all)
        return out;
    }
  }
  if (l < o.metricLevel &&
      metricVariation(this->Tree, n, *this->Input.mesh, *this->Input.connection) >
        o.metricThreshold) {
    out |= Metric;
    if (!all)
      return out;
  }
  if (this->Transporters && l < o.holonomyLevel) {
    std::unique_ptr<MeshTransporter> t = this->Transporters->take();
    const double angle = cubeFaceHolonomy(this->Tree, n, *t);
    this->Transporters->give(std::move(t));
    if (angle > o.holonomyThreshold) {
      out |= Holonomy;
      if (!all)
        return out;
    }
  }
  if (this->SingularPoints && l < o.singularLevel &&
      this->SingularPoints->within(this->Tree.centre(n),
                                   halfDiagonal + o.singularBand * h.maxCoeff()))
    out |= Singular;
  return out;
}

void refineOctree(Octree& tree,
                  const OctreeRefinementOptions& options,
                  const OctreeRefinementInput& input,
                  const ParallelFor& parallelFor)
{
  const OctreeCriteria criteria(tree, options, input);
  tree.refine([&](int n) { return criteria.firing(n, false) != 0; }, parallelFor);
  tree.balance();
}
} // namespace mf
