// Tests of the MBO frame optimiser on voxel grids with analytic transports (no tet mesh): constant
// metrics (exact answer: the constant axis-aligned field, energy 0), the thesis's layered and
// radial metrics (invariants: straight singular lines along y, index balance, symmetry of the
// input), the unit ball (boundary alignment from the mesh's boundary triangles), uncoupled pairs,
// aborts and bad input. The building blocks have their own tests (testFrameLevels,
// testBoundarySurface, testRotation).
#include "mfError.h"
#include "mfFrameOptimizer.h"
#include "mfMedit.h"
#include "mfMetric.h"
#include "mfSingularGraph.h"
#include "mfSingularities.h"
#include "mfSphericalHarmonics.h"
#include "mfTransport.h"

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <string>

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {
constexpr double kPi = 3.14159265358979323846;

// A cube grid of n^3 voxels over [lo, hi]^3 with every voxel inside and identity transports.
mf::FrameFieldInput cubeInput(int n, double lo = 0.0, double hi = 1.0)
{
  mf::FrameFieldInput in;
  in.grid.dims = {{n, n, n}};
  const double h = (hi - lo) / n;
  in.grid.spacing = Vector3d::Constant(h);
  in.grid.origin = Vector3d::Constant(lo + 0.5 * h);
  const long long N = in.grid.voxelCount();
  in.mask.assign(N, 1);
  in.metricSqrt.assign(N, Matrix3d::Identity());
  for (int a = 0; a < 3; ++a)
    in.transport[a].assign(N, Quaterniond::Identity());
  return in;
}

Matrix3d crossMatrix(const Vector3d& v)
{
  Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Transports of a conformal metric A = e^f I (MATH.md 2: W = [grad f]_x exactly), integrated
// along each voxel-centre segment with the kernel's adaptive trapezoid rule.
template<class Grad>
void conformalTransports(mf::FrameFieldInput& in, const Grad& gradF)
{
  auto W = [&](const Vector3d& x) { return crossMatrix(gradF(x)); };
  mf::TransportSettings settings;
  settings.epsilon = 1e-10;
  settings.maxDepth = 20;
  for (long long v = 0; v < in.grid.voxelCount(); ++v) {
    const auto c = mf::voxelIjk(in.grid, v);
    for (int a = 0; a < 3; ++a) {
      if (c[a] + 1 >= in.grid.dims[a])
        continue;
      const Vector3d p = mf::voxelCentre(in.grid, v);
      const Vector3d q = p + in.grid.spacing[a] * Vector3d::Unit(a);
      in.transport[a][v] = Quaterniond(mf::transportStraight(W, p, q, settings)).normalized();
    }
  }
}

// The thesis's 2D analogue A = diag(h_k(z), 1, h_k(z)) on the unit cube (MATH.md 7): transport
// along x rotates about +y by -(h'/h) dx, along y and z it is the identity (MATH.md 2).
mf::FrameFieldInput layers2D(int n, double k)
{
  mf::FrameFieldInput in = cubeInput(n);
  const double h = 1.0 / n;
  for (long long v = 0; v < in.grid.voxelCount(); ++v) {
    const double z = mf::voxelCentre(in.grid, v).z();
    const double hz = mf::presetLayerProfile(k, z);
    in.metricSqrt[v] = Vector3d(hz, 1, hz).asDiagonal();
    const double slope = (z > 1.0 / 3 && z < 2.0 / 3) ? 3 * (k - 1) : 0.0;
    in.transport[0][v] = Quaterniond(Eigen::AngleAxisd(-(slope / hz) * h, Vector3d::UnitY()));
  }
  return in;
}

// Isotropic layers A = h_k(z) I.
mf::FrameFieldInput layersIsotropic(int n, double k)
{
  mf::FrameFieldInput in = cubeInput(n);
  for (long long v = 0; v < in.grid.voxelCount(); ++v)
    in.metricSqrt[v] =
      mf::presetLayerProfile(k, mf::voxelCentre(in.grid, v).z()) * Matrix3d::Identity();
  conformalTransports(in, [k](const Vector3d& x) {
    const double z = x.z();
    const double slope = (z > 1.0 / 3 && z < 2.0 / 3) ? 3 * (k - 1) : 0.0;
    return Vector3d(0, 0, slope / mf::presetLayerProfile(k, z));
  });
  return in;
}

// Radial layers: r = |x - c|_inf, A = h_k(2 r) I.
mf::FrameFieldInput radial(int n, double k)
{
  mf::FrameFieldInput in = cubeInput(n);
  for (long long v = 0; v < in.grid.voxelCount(); ++v) {
    const Vector3d d = mf::voxelCentre(in.grid, v) - Vector3d::Constant(0.5);
    in.metricSqrt[v] =
      mf::presetLayerProfile(k, 2 * d.cwiseAbs().maxCoeff()) * Matrix3d::Identity();
  }
  conformalTransports(in, [k](const Vector3d& x) {
    const Vector3d d = x - Vector3d::Constant(0.5);
    int b = 0;
    d.cwiseAbs().maxCoeff(&b);
    const double r = std::abs(d[b]);
    const double t = 2 * r;
    const double slope = (t > 1.0 / 3 && t < 2.0 / 3) ? 6 * (k - 1) : 0.0; // dh/dr
    Vector3d g = Vector3d::Zero();
    g[b] = (d[b] > 0 ? 1 : -1) * slope / mf::presetLayerProfile(k, t);
    return g;
  });
  return in;
}

std::vector<Quaterniond> transports(const mf::FrameFieldInput& in)
{
  const long long N = in.grid.voxelCount();
  std::vector<Quaterniond> T(3 * N);
  for (long long v = 0; v < N; ++v)
    for (int a = 0; a < 3; ++a)
      T[3 * v + a] = in.transport[a][v];
  return T;
}

mf::SingularityOptions singularityOptions(const mf::FrameFieldInput& in)
{
  mf::SingularityOptions o;
  // Frame axes R_i live in the g-orthonormal basis A^-1 e_i: a world direction d is A d there.
  o.localDirection = [&](int v, const Vector3d& d) { return Vector3d(in.metricSqrt[v] * d); };
  return o;
}

mf::SingularityGraph singularities(const mf::FrameFieldInput& in, const mf::FrameFieldResult& r)
{
  return mf::extractSingularities(
    in.grid, r.rotation, in.mask, transports(in), singularityOptions(in));
}

// The singular graph (whole curves between nodes) of the singular edges g of the result r.
mf::SingularGraph graphOf(const mf::FrameFieldInput& in,
                          const mf::FrameFieldResult& r,
                          const mf::SingularityGraph& g)
{
  return mf::buildSingularGraph(g, in.grid, r.rotation, in.mask, singularityOptions(in));
}

mf::SingularGraph graphOf(const mf::FrameFieldInput& in, const mf::FrameFieldResult& r)
{
  return graphOf(in, r, singularities(in, r));
}

// Smallest angle between frame R1 and frame R2 G over the octahedral group.
double frameDistance(const Matrix3d& R1, const Matrix3d& R2)
{
  double trace = 0;
  mf::nearestOctahedral(R1.transpose() * R2, &trace);
  return std::acos(std::clamp(0.5 * (trace - 1), -1.0, 1.0));
}

Matrix3d rot(const Quaterniond& q)
{
  return q.normalized().toRotationMatrix();
}

// Midpoints of singular edges, in voxel-index units doubled (exact integers), with their type.
std::set<std::array<int, 4>> edgeKeys(const mf::SingularityGraph& g, const mf::VoxelGrid& grid)
{
  std::set<std::array<int, 4>> keys;
  for (const auto& e : g.edges) {
    const Vector3d m = 0.5 * (g.points[e.points[0]] + g.points[e.points[1]]);
    const Vector3d u = (m - grid.origin).cwiseQuotient(grid.spacing) * 2;
    keys.insert({{static_cast<int>(std::lround(u.x())),
                  static_cast<int>(std::lround(u.y())),
                  static_cast<int>(std::lround(u.z())),
                  static_cast<int>(e.loop.type)}});
  }
  return keys;
}

int countType(const mf::SingularityGraph& g, mf::SingularityType t)
{
  return g.edgeCounts[static_cast<int>(t)];
}
} // namespace

// ---------------------------------------------------------------------------------------------
TEST(FrameOptimizer, ConstantMetricGivesTheConstantAxisAlignedField)
{
  for (const bool random : {false, true}) {
    mf::FrameFieldInput in = cubeInput(16);
    // A constant diagonal metric keeps the aligned directions A^-1 n on the axes.
    for (auto& A : in.metricSqrt)
      A = Vector3d(1, 2, 3).asDiagonal();
    mf::FrameOptimizerOptions opt;
    opt.initialField = random ? mf::InitialField::Random : mf::InitialField::Identity;
    const mf::FrameFieldResult r = mf::optimizeFrameField(in, opt);
    EXPECT_FALSE(r.aborted);
    // From the identity the field is exact at once; from a random field MBO converges to it
    // geometrically and stops at the relative tolerance (1e-5), a few thousand times below the
    // starting energy.
    const double tol = random ? 1e-6 : 1e-20;
    EXPECT_LT(r.finalEnergy, tol) << "random start " << random;
    EXPECT_LT(r.levels.front().initialEnergy, random ? 1e9 : tol);
    EXPECT_GT(r.levels.front().initialEnergy, random ? 100 : -1.0);
    EXPECT_NEAR(mf::frameFieldEnergy(in, r.rotation), r.finalEnergy, 1e-10);
    double worst = 0;
    for (const auto& q : r.rotation)
      worst = std::max(worst, frameDistance(Matrix3d::Identity(), rot(q)));
    EXPECT_LT(worst, random ? 1e-4 : 1e-12)
      << "frames must be axis-aligned (random start " << random << ")";
    const mf::SingularityGraph g = singularities(in, r);
    EXPECT_EQ(g.edges.size(), 0u);
    ASSERT_FALSE(r.levels.empty());
    EXPECT_EQ(r.levels.back().dims[0], 16);
    EXPECT_EQ(r.levels.front().dims[0], 8); // coarse to fine from 8^3
  }
}

TEST(FrameOptimizer, KindsOfTheBoxBoundary)
{
  const mf::FrameFieldInput in = cubeInput(6);
  const mf::FrameFieldResult r = mf::optimizeFrameField(in);
  int counts[4] = {0, 0, 0, 0};
  for (auto k : r.kind)
    ++counts[static_cast<int>(k)];
  // 4^3 interior, 6 faces of 4x4 aligned voxels, the 12 edges and 8 corners are fixed.
  EXPECT_EQ(counts[static_cast<int>(mf::VoxelKind::Interior)], 64);
  EXPECT_EQ(counts[static_cast<int>(mf::VoxelKind::Aligned)], 96);
  EXPECT_EQ(counts[static_cast<int>(mf::VoxelKind::Fixed)], 12 * 4 + 8);
  EXPECT_EQ(counts[static_cast<int>(mf::VoxelKind::Masked)], 0);
}

TEST(FrameOptimizer, EnergyBookkeeping)
{
  const mf::FrameFieldInput in = layers2D(16, 10);
  mf::FrameOptimizerOptions opt;
  const mf::FrameFieldResult r = mf::optimizeFrameField(in, opt);
  // The optimiser's energy is the independent sum over edges, and the local energies add up.
  EXPECT_NEAR(r.finalEnergy, mf::frameFieldEnergy(in, r.rotation), 1e-9 * r.finalEnergy);
  double sum = 0;
  for (double e : r.localEnergy)
    sum += e;
  EXPECT_NEAR(sum, r.finalEnergy, 1e-9 * r.finalEnergy);
  ASSERT_FALSE(r.energyHistory.empty());
  EXPECT_DOUBLE_EQ(r.energyHistory.back(), r.finalEnergy);
  int its = 0;
  for (const auto& l : r.levels)
    its += l.iterations;
  EXPECT_EQ(its, r.totalIterations);
  // One history entry per iteration, plus the final energy of every level that stopped early.
  EXPECT_GE(static_cast<int>(r.energyHistory.size()), r.totalIterations);
  // Every output rotation is a unit quaternion whose SH is its frame.
  for (std::size_t v = 0; v < r.rotation.size(); ++v) {
    EXPECT_NEAR(r.rotation[v].norm(), 1, 1e-12);
    EXPECT_LT((mf::frameSH(r.rotation[v]) - r.sh[v]).norm(), 1e-9);
  }
  // Boundary voxels: one frame axis along A^-1 n. On the x = 0 face, n = e_x and A^-1 n ~ e_x.
  for (int j = 1; j < 15; ++j)
    for (int k = 1; k < 15; ++k) {
      const Matrix3d R = rot(r.rotation[mf::voxelIndex(in.grid, 0, j, k)]);
      EXPECT_NEAR((R.transpose() * Vector3d::UnitX()).cwiseAbs().maxCoeff(), 1.0, 1e-9);
    }
}

TEST(FrameOptimizer, DeterministicForAnyThreadCount)
{
  const mf::FrameFieldInput in = layers2D(16, 10);
  mf::FrameOptimizerOptions one, two;
  one.threads = 1;
  two.threads = 3;
  const mf::FrameFieldResult a = mf::optimizeFrameField(in, one);
  const mf::FrameFieldResult b = mf::optimizeFrameField(in, two);
  ASSERT_EQ(a.rotation.size(), b.rotation.size());
  EXPECT_EQ(a.totalIterations, b.totalIterations);
  EXPECT_EQ(a.finalEnergy, b.finalEnergy);
  for (std::size_t v = 0; v < a.rotation.size(); ++v)
    ASSERT_EQ(a.rotation[v].coeffs(), b.rotation[v].coeffs()) << "voxel " << v;
}

// ---------------------------------------------------------------------------------------------
// The thesis's 2D analogue. Its curvature (conformal in the xz-plane, g = h^2 (dx^2 + dz^2) + dy^2)
// is a line of negative curvature -3(k-1) per unit length at z = 1/3, positive curvature in the
// middle third and +3(k-1)/k at z = 2/3, summing to 0 (Gauss-Bonnet with geodesic, right-angled
// boundary): singularities come in valence-5 / valence-3 pairs, all along y.
void checkLayers2D(const mf::SingularityGraph& g,
                   const mf::SingularGraph& graph,
                   const mf::VoxelGrid& grid,
                   const char* what)
{
  EXPECT_GT(graph.curves.size(), 0u) << what;
  for (const auto& c : graph.curves) {
    EXPECT_FALSE(c.closed) << what;
    EXPECT_NEAR(c.length, 1.0, 1e-12) << what << ": a singular curve must span the cube in y";
    const Vector3d a = g.points[c.points.front()], b = g.points[c.points.back()];
    EXPECT_NEAR(std::abs(b.y() - a.y()), 1.0, 1e-12) << what;
    for (int e : c.edges)
      EXPECT_EQ(g.edges[e].axis, 1) << what << ": a singular edge not parallel to y";
    EXPECT_TRUE(c.type == mf::SingularityType::Valence3 || c.type == mf::SingularityType::Valence5)
      << what;
  }
  EXPECT_EQ(countType(g, mf::SingularityType::Valence3),
            countType(g, mf::SingularityType::Valence5))
    << what << ": the indices must sum to 0";
  // Mirror symmetry x -> 1 - x of the input.
  std::set<std::array<int, 3>> lines;
  for (const auto& c : graph.curves) {
    const Vector3d a = g.points[c.points.front()];
    const Vector3d u = (a - grid.origin).cwiseQuotient(grid.spacing) * 2;
    lines.insert({{static_cast<int>(std::lround(u.x())),
                   static_cast<int>(std::lround(u.z())),
                   static_cast<int>(c.type)}});
  }
  const int mirror = 2 * (grid.dims[0] - 1); // doubled index of x -> 1 - x
  for (const auto& l : lines)
    EXPECT_TRUE(lines.count({{mirror - l[0], l[1], l[2]}})) << what << ": mirror image missing";
}

TEST(FrameOptimizer, Layers2DSingularitiesAreStraightLinesAlongY)
{
  std::size_t curves[2] = {0, 0};
  int idx = 0;
  for (const double k : {10.0, 4.0}) {
    const mf::FrameFieldInput in = layers2D(32, k);
    const mf::FrameFieldResult r = mf::optimizeFrameField(in);
    const mf::SingularityGraph g = singularities(in, r);
    const mf::SingularGraph graph = graphOf(in, r, g);
    checkLayers2D(g, graph, in.grid, k == 10 ? "k = 10" : "k = 4");
    // Valence 5 sits on the negative-curvature line (the first voxel row above z = 1/3), valence
    // 3 higher up, where the curvature is positive.
    for (const auto& c : graph.curves) {
      const double z = g.points[c.points.front()].z();
      if (c.type == mf::SingularityType::Valence5)
        EXPECT_LT(std::abs(z - 1.0 / 3), 1.0 / 32 + 1e-12) << "k = " << k;
      else
        EXPECT_GT(z, 1.0 / 3) << "k = " << k;
    }
    curves[idx++] = graph.curves.size();
  }
  // Less curvature, fewer singularities (the thesis: k = 4 gives fewer than k = 10).
  EXPECT_LT(curves[1], curves[0]);
}

// ---------------------------------------------------------------------------------------------
// Symmetry of the input -> symmetry of the result. The optimiser is equivariant (identity start,
// symmetric restriction and prolongation), so the frames agree to round-off except where the
// projection meets an exact tie. The singular graph is compared up to voxel resolution, at 32^3:
// at 16^3 the k = 10 layers have loop holonomies of 75 degrees, beyond what the octahedral
// matching can resolve (45).
int asymmetricFrames(const mf::FrameFieldInput& in,
                     const mf::FrameFieldResult& r,
                     const std::function<long long(const std::array<int, 3>&)>& image,
                     const Matrix3d& Q)
{
  int off = 0;
  for (long long v = 0; v < in.grid.voxelCount(); ++v) {
    const long long u = image(mf::voxelIjk(in.grid, v));
    if (frameDistance(Q * rot(r.rotation[v]), rot(r.rotation[u])) > 1e-6)
      ++off;
  }
  return off;
}

// Singular edges whose image under the symmetry has no singular edge within one voxel (doubled
// index units: Chebyshev distance <= 2). Types are not compared: at a residual of exactly 45
// degrees (which a symmetric field produces on its symmetry planes) the matching is a tie that
// any deterministic rule breaks the same way on both sides, not symmetrically.
int missingImages(const mf::SingularityGraph& g,
                  const mf::VoxelGrid& grid,
                  const std::function<std::array<int, 4>(const std::array<int, 4>&)>& image)
{
  const auto keys = edgeKeys(g, grid);
  int missing = 0;
  for (const auto& e : keys) {
    const std::array<int, 4> t = image(e);
    bool found = false;
    for (const auto& f : keys)
      found = found || (std::abs(f[0] - t[0]) <= 2 && std::abs(f[1] - t[1]) <= 2 &&
                        std::abs(f[2] - t[2]) <= 2);
    missing += found ? 0 : 1;
  }
  return missing;
}

// The singular graph is not empty and maps onto itself under `image` (see missingImages).
void expectSymmetricGraph(const mf::FrameFieldInput& in,
                          const mf::FrameFieldResult& r,
                          const std::function<std::array<int, 4>(const std::array<int, 4>&)>& image)
{
  const mf::SingularityGraph g = singularities(in, r);
  EXPECT_GT(g.edges.size(), 0u);
  EXPECT_EQ(missingImages(g, in.grid, image), 0)
    << "largest matching residual " << g.maxResidualAngle << " rad";
}

// Graph nodes and curves whose image under the world map `image` has no node of the same kind
// (resp. no curve point) within 1.5 voxels.
int missingGraphImages(const mf::SingularGraph& graph,
                       const mf::VoxelGrid& grid,
                       const std::function<Vector3d(const Vector3d&)>& image)
{
  const double tolerance = 1.5 * grid.spacing.maxCoeff();
  int missing = 0;
  for (const mf::SingularNode& node : graph.nodes) {
    bool found = false;
    for (const mf::SingularNode& other : graph.nodes)
      found = found || (other.type == node.type &&
                        (other.position - image(node.position)).norm() < tolerance);
    missing += found ? 0 : 1;
  }
  for (const mf::SingularGraphCurve& curve : graph.curves) {
    const Vector3d middle = image(curve.smoothed[curve.smoothed.size() / 2]);
    bool found = false;
    for (const mf::SingularGraphCurve& other : graph.curves)
      for (const Vector3d& p : other.smoothed)
        found = found || (p - middle).norm() < tolerance;
    missing += found ? 0 : 1;
  }
  return missing;
}

TEST(FrameOptimizer, IsotropicLayersAreInvariantUnderQuarterTurnsAboutZ)
{
  const Matrix3d Q = Eigen::AngleAxisd(0.5 * kPi, Vector3d::UnitZ()).toRotationMatrix();
  for (const int n : {16, 32}) {
    const mf::FrameFieldInput in = layersIsotropic(n, 10);
    const mf::FrameFieldResult r = mf::optimizeFrameField(in);
    // (i, j, k) -> (n - 1 - j, i, k): the quarter turn about the cube's vertical axis;
    // R(Q p) = Q R(p) up to the octahedral symmetry.
    EXPECT_EQ(asymmetricFrames(
                in,
                r,
                [&](const std::array<int, 3>& c) {
                  return mf::voxelIndex(in.grid, n - 1 - c[1], c[0], c[2]);
                },
                Q),
              0)
      << n;
    if (n == 32) {
      const int m = 2 * (n - 1);
      expectSymmetricGraph(in, r, [m](const std::array<int, 4>& e) {
        return std::array<int, 4>{{m - e[1], e[0], e[2], e[3]}};
      });
      // The graph: every node maps to a node of the same kind, every curve to a curve.
      const Vector3d centre(0.5, 0.5, 0);
      const mf::SingularGraph graph = graphOf(in, r);
      EXPECT_GT(graph.curves.size(), 0u);
      EXPECT_EQ(
        missingGraphImages(
          graph, in.grid, [&](const Vector3d& p) { return Vector3d(centre + Q * (p - centre)); }),
        0);
    }
  }
}

TEST(FrameOptimizer, RadialMetricIsPointSymmetric)
{
  // The preset profile is the one of mfMetric (spot checks against presetMetricSqrt).
  const mf::FrameFieldInput probe = radial(16, 10);
  const Eigen::AlignedBox3d box(Vector3d::Zero(), Vector3d::Ones());
  for (long long v : {0LL, 100LL, 2000LL, 2184LL, 4095LL}) {
    const Matrix3d A =
      mf::presetMetricSqrt(mf::MetricPreset::Radial, 10, mf::voxelCentre(probe.grid, v), box);
    EXPECT_LT((A - probe.metricSqrt[v]).norm(), 1e-12);
  }
  for (const int n : {16, 32}) {
    // k = 10 jumps by 54 per unit length at r = 1/6 (1.7 rad per loop at 32^3): the graph check
    // uses k = 3 there (0.4 rad), the frame check k = 10.
    const double k = n == 16 ? 10 : 3;
    const mf::FrameFieldInput in = radial(n, k);
    const mf::FrameFieldResult r = mf::optimizeFrameField(in);
    // p -> c - (p - c): frames are sets of lines, invariant under -I, so R(-p) = R(p) mod O.
    EXPECT_EQ(asymmetricFrames(
                in,
                r,
                [&](const std::array<int, 3>& c) {
                  return mf::voxelIndex(in.grid, n - 1 - c[0], n - 1 - c[1], n - 1 - c[2]);
                },
                Matrix3d::Identity()),
              0)
      << n;
    if (n == 32) {
      const int m = 2 * (n - 1);
      expectSymmetricGraph(in, r, [m](const std::array<int, 4>& e) {
        return std::array<int, 4>{{m - e[0], m - e[1], m - e[2], e[3]}};
      });
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The unit ball with a constant metric: boundary alignment with the mesh's boundary triangles.
struct BallRun
{
  mf::FrameFieldResult result;
  mf::SingularityGraph graph;
  long long inside = 0;
};

BallRun runBall(int n, double maxBlend = mf::BoundaryVoxelOptions().maxBlend)
{
  const mf::MeditMesh mesh =
    mf::readMedit(std::string(METRICFIELDS_DATA_DIR) + "/sphere_r0.17.mesh");
  std::vector<std::array<Vector3d, 3>> tris;
  for (const auto& t : mesh.triangles)
    tris.push_back({{mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]}});
  mf::FrameFieldInput in = cubeInput(n, -1.0, 1.0);
  in.surface = mf::BoundarySurface(tris);
  in.boundary.maxBlend = maxBlend;
  BallRun run;
  for (long long v = 0; v < in.grid.voxelCount(); ++v) {
    // Inside the inscribed polyhedron: closer to the centre than the nearest facet plane bound.
    in.mask[v] = mf::voxelCentre(in.grid, v).norm() < 0.97 ? 1 : 0;
    run.inside += in.mask[v];
  }
  run.result = mf::optimizeFrameField(in);
  run.graph = singularities(in, run.result);
  // Boundary voxels have one frame axis along the mean normal of the surface inside them, or
  // along that of the triangle nearest to their centre where the mean is more than maxBlend
  // degrees from it.
  for (long long v = 0; v < in.grid.voxelCount(); ++v) {
    if (run.result.kind[v] != mf::VoxelKind::Aligned)
      continue;
    mf::BoundaryNormals bn = in.surface.boxNormals(mf::voxelBox(in.grid, v));
    const mf::BoundaryNormals near =
      in.surface.nearestNormals(mf::voxelCentre(in.grid, v), 1e-6 * in.grid.spacing.minCoeff());
    if (std::abs(bn.n[0].dot(near.n[0])) < std::cos(maxBlend * kPi / 180))
      bn = near;
    const Matrix3d R = rot(run.result.rotation[v]);
    EXPECT_NEAR((R.transpose() * bn.n[0]).cwiseAbs().maxCoeff(), 1.0, 1e-9);
  }
  return run;
}

TEST(FrameOptimizer, UnitBallHasSingularCurvesOfStableLength)
{
  const BallRun coarse = runBall(16);
  const BallRun fine = runBall(32);
  EXPECT_GT(coarse.inside, 1500);
  EXPECT_GT(coarse.graph.edges.size(), 0u);
  EXPECT_GT(fine.graph.edges.size(), 0u);
  // Valence 3 dominates the ball's singular graph (positive curvature of the sphere).
  EXPECT_GT(countType(fine.graph, mf::SingularityType::Valence3),
            countType(fine.graph, mf::SingularityType::Valence5));
  const double L1 = coarse.graph.totalLength, L2 = fine.graph.totalLength;
  EXPECT_GT(L1, 4.0);
  EXPECT_LT(std::abs(L2 - L1), 0.3 * L2)
    << "total length " << L1 << " at 16^3, " << L2 << " at 32^3";
  // Always the nearest triangle's normal (checked inside runBall).
  EXPECT_GT(runBall(16, 0).graph.edges.size(), 0u);
}

// ---------------------------------------------------------------------------------------------
TEST(FrameOptimizer, UncoupledPairsAreIgnored)
{
  // The pairs across the plane between x-layers 3 and 4 are not coupled (a segment leaving a
  // non-convex domain): their transports are never read and carry no energy.
  mf::FrameFieldInput in = cubeInput(8);
  const long long N = in.grid.voxelCount();
  for (int a = 0; a < 3; ++a)
    in.pairValid[a].assign(N, 1);
  std::vector<Quaterniond> rot(N, Quaterniond::Identity());
  const Quaterniond turn(Eigen::AngleAxisd(0.3, Vector3d::UnitZ()));
  for (long long v = 0; v < N; ++v) {
    const auto c = mf::voxelIjk(in.grid, v);
    if (c[0] == 3) {
      in.pairValid[0][v] = 0;
      in.transport[0][v] = Quaterniond(std::nan(""), 0, 0, 0);
    }
    if (c[0] >= 4)
      rot[v] = turn;
  }
  EXPECT_LT(mf::frameFieldEnergy(in, rot), 1e-25); // round-off of D(I) x only
  // Coupled, the 64 pairs across the plane each cost (5/6)(1 - cos 4t) (SH-FACTS s2).
  mf::FrameFieldInput coupled = in;
  for (int a = 0; a < 3; ++a)
    coupled.pairValid[a].clear();
  for (auto& q : coupled.transport[0])
    if (std::isnan(q.w()))
      q = Quaterniond::Identity();
  EXPECT_NEAR(mf::frameFieldEnergy(coupled, rot), 64 * (5.0 / 6.0) * (1 - std::cos(1.2)), 1e-12);
  const mf::FrameFieldResult r = mf::optimizeFrameField(in);
  EXPECT_LT(r.finalEnergy, 1e-20);
  EXPECT_TRUE(in.pairValid[0].size() == static_cast<std::size_t>(N));
  in.pairValid[1].resize(5);
  EXPECT_THROW(mf::optimizeFrameField(in), mf::InputError);
}

TEST(FrameOptimizer, ThesisFourLineStructureIsAHigherLocalMinimumAtK10)
{
  // The thesis reports 4 singular lines for k = 10. At 32^3 the k = 4 optimum has exactly that
  // structure (2 valence-3 + 2 valence-5 lines); relaxed under k = 10 it stays a 4-line local
  // minimum, above the 8-line field the optimiser finds for k = 10 (measured 2189 vs 2004). And
  // conversely the 8-line field relaxed under k = 4 stays above the k = 4 optimum.
  const mf::FrameFieldInput k10 = layers2D(32, 10), k4 = layers2D(32, 4);
  const mf::FrameFieldResult r10 = mf::optimizeFrameField(k10);
  const mf::FrameFieldResult r4 = mf::optimizeFrameField(k4);
  EXPECT_EQ(graphOf(k4, r4).curves.size(), 4u);
  EXPECT_EQ(graphOf(k10, r10).curves.size(), 8u);
  mf::FrameOptimizerOptions from4;
  from4.initialRotation = r4.rotation;
  const mf::FrameFieldResult r10from4 = mf::optimizeFrameField(k10, from4);
  EXPECT_EQ(r10from4.levels.size(), 1u); // a warm restart runs on the given grid only
  EXPECT_EQ(graphOf(k10, r10from4).curves.size(), 4u);
  EXPECT_GT(r10from4.finalEnergy, 1.05 * r10.finalEnergy);
  mf::FrameOptimizerOptions from10;
  from10.initialRotation = r10.rotation;
  const mf::FrameFieldResult r4from10 = mf::optimizeFrameField(k4, from10);
  EXPECT_GT(r4from10.finalEnergy, 1.05 * r4.finalEnergy);
  // Restarting from the optimum itself changes little (and never by a new structure).
  const mf::FrameFieldResult again = mf::optimizeFrameField(k10, from10);
  EXPECT_LT(again.finalEnergy, 1.001 * r10.finalEnergy);
  EXPECT_EQ(graphOf(k10, again).curves.size(), 8u);
  from10.initialRotation.pop_back();
  EXPECT_THROW(mf::optimizeFrameField(k10, from10), mf::InputError);
}

TEST(FrameOptimizer, AbortStopsEarly)
{
  const mf::FrameFieldInput in = layers2D(16, 10);
  mf::FrameOptimizerOptions opt;
  int calls = 0;
  opt.progress = [&](double p) {
    EXPECT_GE(p, 0.0);
    EXPECT_LE(p, 1.0);
    return ++calls < 3;
  };
  const mf::FrameFieldResult r = mf::optimizeFrameField(in, opt);
  EXPECT_TRUE(r.aborted);
  EXPECT_EQ(r.totalIterations, 3);
  EXPECT_EQ(r.rotation.size(), static_cast<std::size_t>(in.grid.voxelCount()));
  EXPECT_NEAR(r.finalEnergy, mf::frameFieldEnergy(in, r.rotation), 1e-9 * r.finalEnergy);
}

// ---------------------------------------------------------------------------------------------
TEST(FrameOptimizer, BadInputIsRejectedWithAClearMessage)
{
  auto expectError = [](const mf::FrameFieldInput& in,
                        const std::string& text,
                        const mf::FrameOptimizerOptions& opt = mf::FrameOptimizerOptions()) {
    try {
      mf::optimizeFrameField(in, opt);
      ADD_FAILURE() << "no error, expected '" << text << "'";
    } catch (const mf::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  {
    mf::FrameFieldInput in = cubeInput(4);
    std::fill(in.mask.begin(), in.mask.end(), 0);
    expectError(in, "every voxel is masked");
  }
  {
    mf::FrameFieldInput in = cubeInput(4);
    in.transport[1][mf::voxelIndex(in.grid, 1, 2, 3)].w() = std::nan("");
    expectError(in, "voxel 57 (1, 2, 3) along +y is not a unit quaternion");
  }
  {
    mf::FrameFieldInput in = cubeInput(4);
    in.transport[0][5].coeffs() *= 2;
    expectError(in, "is not a unit quaternion");
  }
  {
    mf::FrameFieldInput in = cubeInput(4);
    in.metricSqrt[9](1, 1) = -1;
    expectError(in, "MetricSqrt at voxel 9 (1, 2, 0) is not a finite symmetric positive definite");
  }
  {
    mf::FrameFieldInput in = cubeInput(4);
    in.metricSqrt[3](0, 2) = std::numeric_limits<double>::infinity();
    expectError(in, "MetricSqrt at voxel 3");
  }
  {
    mf::FrameFieldInput in = cubeInput(4);
    in.transport[2].pop_back();
    expectError(in, "the +z transport has 63 entries");
  }
  {
    mf::FrameFieldInput in = cubeInput(4);
    in.grid.spacing[1] = 0;
    expectError(in, "positive spacing");
  }
  {
    mf::FrameOptimizerOptions opt;
    opt.tauMult = std::nan("");
    expectError(cubeInput(4), "tauMult must be finite", opt);
    opt = mf::FrameOptimizerOptions();
    opt.maxIterations = 0;
    expectError(cubeInput(4), "maxIterations must be >= 1", opt);
    opt = mf::FrameOptimizerOptions();
    opt.cgMaxIterations = 0;
    expectError(cubeInput(4), "cgMaxIterations", opt);
  }
  // A masked-out voxel's garbage is never read.
  mf::FrameFieldInput in = cubeInput(4);
  in.mask[0] = 0;
  in.metricSqrt[0](0, 0) = std::nan("");
  in.transport[0][0].w() = std::nan("");
  EXPECT_NO_THROW(mf::optimizeFrameField(in));
}

TEST(FrameOptimizer, MemoryEstimateGrowsLinearly)
{
  const double a = mf::frameOptimizerBytes(1 << 15), b = mf::frameOptimizerBytes(1 << 18);
  EXPECT_GT(a, 320.0 * (1 << 15)); // at least the four work vectors and the rotations
  EXPECT_NEAR((b - (1 << 20)) / (a - (1 << 20)), 8.0, 1e-9);
  // Single precision: the four work vectors take 36 instead of 72 bytes, the rotations 16
  // instead of 32.
  EXPECT_EQ(a - mf::frameOptimizerBytes(1 << 15, true), (4 * 36.0 + 16) * (1 << 15));
}

TEST(FrameOptimizer, SinglePrecisionKeepsTheGraphAndTheEnergy)
{
  // Float work vectors (computing in double, D(R) v in float lanes): the thesis layers at k = 10
  // end with the same singular curves and an energy within 0.1 % of the double run's.
  const mf::FrameFieldInput in = layers2D(32, 10);
  mf::FrameOptimizerOptions single;
  single.singlePrecision = true;
  const mf::FrameFieldResult d = mf::optimizeFrameField(in), f = mf::optimizeFrameField(in, single);
  EXPECT_NEAR(f.finalEnergy, d.finalEnergy, 1e-3 * d.finalEnergy);
  EXPECT_NE(f.finalEnergy, d.finalEnergy); // the option is not a no-op
  EXPECT_NEAR(mf::frameFieldEnergy(in, f.rotation), f.finalEnergy, 1e-6 * f.finalEnergy);
  const mf::SingularGraph gd = graphOf(in, d), gf = graphOf(in, f);
  ASSERT_EQ(gf.curves.size(), gd.curves.size());
  for (std::size_t c = 0; c < gd.curves.size(); ++c) {
    EXPECT_EQ(gf.curves[c].type, gd.curves[c].type) << "curve " << c;
    EXPECT_NEAR(gf.curves[c].length, gd.curves[c].length, 1e-3 * gd.curves[c].length);
  }
}

TEST(FrameOptimizer, ProjectionSkipBound)
{
  // FrameOptimizerOptions::projectionSkip keeps R when |y - x| <= t |y| / sqrt(20), x = D(R) x_ref:
  // |L_k x|^2 = 20/3 on every frame and x . L_k x = 0, so the gradient g_k = y . L_k x of
  // <y, D(R) x_ref> is (y - x) . L_k x and |g| <= sqrt(20) |y - x| <= t |y|, the warm projection's
  // acceptance test; the Hessian stays within 4 sqrt(20/3) |y - x| of -(20/3) I (|L_k| = 4).
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 200; ++i) {
    const Quaterniond R =
      Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    const mf::SH9 x = mf::frameSH(R);
    mf::SH9 d;
    for (int k = 0; k < 9; ++k)
      d[k] = normal(rng);
    d *= std::pow(10.0, -1 - 6 * std::uniform_real_distribution<double>()(rng)) / d.norm();
    const mf::SH9 y = x + d;
    Eigen::Matrix<double, 9, 3> Lx, Ly;
    for (int k = 0; k < 3; ++k) {
      Lx.col(k) = mf::shGenerator(k) * x;
      Ly.col(k) = mf::shGenerator(k) * y;
      EXPECT_NEAR(Lx.col(k).squaredNorm(), 20.0 / 3, 1e-12);
      EXPECT_NEAR(x.dot(Lx.col(k)), 0, 1e-15);
    }
    const Vector3d g = Lx.transpose() * y;
    EXPECT_LE(g.norm(), std::sqrt(20.0) * d.norm() * (1 + 1e-12) + 1e-16);
    const Matrix3d M = Ly.transpose() * Lx;
    const Matrix3d H = -0.5 * (M + M.transpose());
    const Vector3d lambda = Eigen::SelfAdjointEigenSolver<Matrix3d>(H).eigenvalues();
    EXPECT_LE((lambda + Vector3d::Constant(20.0 / 3)).cwiseAbs().maxCoeff(),
              4 * std::sqrt(20.0 / 3) * d.norm() + 1e-12);
    // With t = sqrt(20) |d| / |y| (the smallest projectionSkip that skips this voxel) the warm
    // projection accepts R's neighbourhood: it converges from R to a frame within t / 6 of R (the
    // rotation error of an accepted result, SH-FACTS s4), up to its own tolerance.
    const double t = std::sqrt(20.0) * d.norm() / y.norm();
    const mf::OctahedralProjection p = mf::projectOctahedralWarm(y, R);
    EXPECT_TRUE(p.warmAccepted);
    EXPECT_LT(frameDistance(rot(p.rotation), rot(R)), t / 6 * 1.5 + 2e-7) << "|d| " << d.norm();
  }
}

TEST(FrameOptimizer, ProjectionSkipKeepsTheGraphAndTheEnergy)
{
  // Skipping the settled voxels at the acceptance tolerance itself (1e-6): some projections are
  // skipped, the singular curves are the same and the energy moves by far less than the 0.1 %
  // the precision tests allow.
  const mf::FrameFieldInput in = layers2D(32, 10);
  mf::FrameOptimizerOptions skip;
  skip.projectionSkip = skip.projection.acceptGradient;
  const mf::FrameFieldResult d = mf::optimizeFrameField(in), s = mf::optimizeFrameField(in, skip);
  long long settled = 0;
  for (const auto& l : s.levels)
    settled += l.settledProjections;
  EXPECT_GT(settled, 0);
  EXPECT_NEAR(s.finalEnergy, d.finalEnergy, 1e-9 * d.finalEnergy); // measured: 2.6e-11
  const mf::SingularGraph gd = graphOf(in, d), gs = graphOf(in, s);
  ASSERT_EQ(gs.curves.size(), gd.curves.size());
  for (std::size_t c = 0; c < gd.curves.size(); ++c) {
    EXPECT_EQ(gs.curves[c].type, gd.curves[c].type) << "curve " << c;
    EXPECT_NEAR(gs.curves[c].length, gd.curves[c].length, 1e-6 * gd.curves[c].length);
  }
}
