// Tests of mfRotationCoefficients: a constant metric gives identity transports, the thesis's
// layered metric gives closed-form rotations about y, a non-convex domain masks voxels and
// invalidates the pairs whose segment leaves it, and the result does not depend on the thread
// count; progress can stop the computation and bad options are refused.
#include "mfConnection.h"
#include "mfError.h"
#include "mfRotation.h"
#include "mfRotationCoefficients.h"
#include "mfTestMeshes.h"
#include "mfTetMesh.h"
#include "mfTransport.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

/// [0, n]^3 as the Kuhn lattice, the interior vertices moved by up to `jitter` per coordinate.
mf::TetMesh lattice(int n, double jitter = 0.0, unsigned seed = 1)
{
  std::vector<Vector3d> points = mftest::latticePoints(n, Vector3d::Zero(), Vector3d::Constant(n));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  if (jitter > 0) {
    mftest::moveInteriorPoints(points, n, [&]() {
      Vector3d d;
      for (int a = 0; a < 3; ++a)
        d[a] = u(rng);
      return d;
    });
  }
  return mf::TetMesh::create(std::move(points), mftest::kuhnTets(n));
}

std::vector<Matrix3d> metricAt(const mf::TetMesh& mesh,
                               const std::function<Matrix3d(const Vector3d&)>& A)
{
  std::vector<Matrix3d> a;
  for (const Vector3d& x : mesh.points)
    a.push_back(A(x));
  return a;
}

Matrix3d rotationOf(const mf::RotationCoefficients& r, int axis, long long v)
{
  const double* q = r.rotations[axis].data() + 4 * v;
  return mf::rotationFromQuaternion(Eigen::Vector4d(q[0], q[1], q[2], q[3]));
}

/// [0, n]^3 (Kuhn lattice) without the tets whose centroid satisfies `removed`.
mf::TetMesh latticeWithout(int n, const std::function<bool(const Vector3d&)>& removed)
{
  const mf::TetMesh full = lattice(n);
  std::vector<std::array<int, 4>> tets;
  for (const auto& t : full.tets) {
    Vector3d c = Vector3d::Zero();
    for (int v : t)
      c += 0.25 * full.points[static_cast<std::size_t>(v)];
    if (!removed(c))
      tets.push_back(t);
  }
  return mf::TetMesh::create(full.points, std::move(tets));
}

TEST(RotationCoefficients, ConstantMetricGivesIdentityTransports)
{
  // A constant A has zero curl, so W = 0 in every scheme and every transport is the identity.
  const mf::TetMesh mesh = lattice(3, 0.15, 3);
  Matrix3d A;
  A << 2.0, 0.3, 0.0, 0.3, 1.0, 0.1, 0.0, 0.1, 1.5;
  for (mf::ConnectionScheme scheme : {mf::ConnectionScheme::Thesis,
                                      mf::ConnectionScheme::Recovered,
                                      mf::ConnectionScheme::Centroid,
                                      mf::ConnectionScheme::PiecewiseConstant}) {
    const mf::Connection connection(
      mesh, metricAt(mesh, [&](const Vector3d&) { return A; }), scheme);
    const mf::VoxelGrid grid = mf::voxelGridOverBox({{0.5, 2.5, 0.5, 2.5, 0.5, 2.5}}, {{4, 3, 5}});
    const auto r = mf::computeRotationCoefficients(mesh, connection, grid);
    ASSERT_FALSE(r.aborted);
    EXPECT_EQ(r.invalidPairs, 0);
    for (long long v = 0; v < grid.voxelCount(); ++v) {
      EXPECT_EQ(r.mask[static_cast<std::size_t>(v)], 1);
      for (int k = 0; k < 9; ++k)
        EXPECT_NEAR(r.metricSqrt[static_cast<std::size_t>(9 * v + k)], A(k / 3, k % 3), 1e-14);
      const int c[3] = {
        static_cast<int>(v % 4), static_cast<int>((v / 4) % 3), static_cast<int>(v / 12)};
      for (int a = 0; a < 3; ++a) {
        const bool hasNeighbour = c[a] + 1 < grid.dims[a];
        EXPECT_EQ(r.pairValid[static_cast<std::size_t>(3 * v + a)], hasNeighbour ? 1 : 0);
        EXPECT_LT((rotationOf(r, a, v) - Matrix3d::Identity()).norm(), 1e-13);
      }
    }
  }
}

TEST(RotationCoefficients, LinearLayersGiveClosedFormRotationsAboutY)
{
  // A = diag(h, 1, h) with h = 1 + z / 2 is linear, so the lattice interpolant is exact and the
  // thesis W has the single entry W[0][1] = -h'/h (MATH.md 2). W is constant along x-segments:
  // the +x transport is the rotation about +y by -(h'/h) dx exactly; +y and +z are the identity.
  const mf::TetMesh mesh = lattice(4);
  auto h = [](double z) { return 1.0 + 0.5 * z; };
  const mf::Connection connection(
    mesh,
    metricAt(mesh,
             [&](const Vector3d& x) {
               return Vector3d(h(x.z()), 1.0, h(x.z())).asDiagonal().toDenseMatrix();
             }),
    mf::ConnectionScheme::Thesis);
  const mf::VoxelGrid grid = mf::voxelGridOverBox(mf::meshBounds(mesh), {{4, 4, 4}});
  EXPECT_EQ(grid.origin, Vector3d(0.5, 0.5, 0.5));
  EXPECT_EQ(grid.spacing, Vector3d(1.0, 1.0, 1.0));
  mf::RotationCoefficientOptions options;
  options.epsilon = 1e-12;
  const auto r = mf::computeRotationCoefficients(mesh, connection, grid, options);
  EXPECT_EQ(r.invalidPairs, 0);
  EXPECT_EQ(r.statistics.depthCapHits, 0);
  EXPECT_GT(r.tetsVisited, 0);
  for (long long v = 0; v < grid.voxelCount(); ++v) {
    const int i = static_cast<int>(v % 4), k = static_cast<int>(v / 16);
    const double z = grid.origin.z() + k;
    if (i < 3) {
      const Matrix3d expected =
        Eigen::AngleAxisd(-0.5 / h(z), Vector3d::UnitY()).toRotationMatrix();
      EXPECT_LT((rotationOf(r, 0, v) - expected).norm(), 1e-12) << "voxel " << v;
    }
    EXPECT_LT((rotationOf(r, 1, v) - Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_LT((rotationOf(r, 2, v) - Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(r.metricSqrt[static_cast<std::size_t>(9 * v)], h(z), 1e-14);
  }
}

TEST(RotationCoefficients, NonConvexDomainMasksCentresAndInvalidatesPairs)
{
  // [0, 4]^3 minus the slot 2 < x < 3, z > 2.
  const mf::TetMesh mesh =
    latticeWithout(4, [](const Vector3d& c) { return c.x() > 2 && c.x() < 3 && c.z() > 2; });
  const mf::Connection connection(
    mesh,
    metricAt(mesh, [](const Vector3d&) { return Matrix3d::Identity(); }),
    mf::ConnectionScheme::Recovered);

  // 3 voxels along x: centres x = 2/3, 2, 10/3. The centre x = 2 lies on the slot's wall (in the
  // closed domain), so above z = 2 the pair 2 -> 10/3 has both centres inside but crosses the
  // void: invalid, stored as the identity.
  {
    const mf::VoxelGrid grid = mf::voxelGridOverBox(mf::meshBounds(mesh), {{3, 4, 4}});
    const auto r = mf::computeRotationCoefficients(mesh, connection, grid);
    for (long long v = 0; v < grid.voxelCount(); ++v) {
      const int i = static_cast<int>(v % 3), j = static_cast<int>((v / 3) % 4),
                k = static_cast<int>(v / 12);
      EXPECT_EQ(r.mask[static_cast<std::size_t>(v)], 1);
      const bool crosses = i == 1 && k >= 2;
      EXPECT_EQ(r.pairValid[static_cast<std::size_t>(3 * v)], i < 2 && !crosses ? 1 : 0);
      EXPECT_EQ(r.pairValid[static_cast<std::size_t>(3 * v + 1)], j < 3 ? 1 : 0);
      EXPECT_EQ(r.pairValid[static_cast<std::size_t>(3 * v + 2)], k < 3 ? 1 : 0);
      if (crosses) {
        EXPECT_EQ(r.rotations[0][static_cast<std::size_t>(4 * v)], 1.0);
      }
    }
    EXPECT_EQ(r.invalidPairs, 4 * 2);
  }

  // 4 voxels along x: the centres x = 2.5, z = 2.5 and 3.5 are in the slot: masked, zero metric,
  // and every pair touching them invalid: +x into and out of them (8 + 8), +y between them (6),
  // +z into them from below (4) and between them (4).
  {
    const mf::VoxelGrid grid = mf::voxelGridOverBox(mf::meshBounds(mesh), {{4, 4, 4}});
    const auto r = mf::computeRotationCoefficients(mesh, connection, grid);
    int masked = 0;
    for (long long v = 0; v < grid.voxelCount(); ++v) {
      const int i = static_cast<int>(v % 4), k = static_cast<int>(v / 16);
      const bool inSlot = i == 2 && k >= 2;
      EXPECT_EQ(r.mask[static_cast<std::size_t>(v)], inSlot ? 0 : 1) << "voxel " << v;
      if (inSlot) {
        ++masked;
        for (int c = 0; c < 9; ++c)
          EXPECT_EQ(r.metricSqrt[static_cast<std::size_t>(9 * v + c)], 0.0);
        for (int a = 0; a < 3; ++a)
          EXPECT_EQ(r.pairValid[static_cast<std::size_t>(3 * v + a)], 0);
      }
    }
    EXPECT_EQ(masked, 8);
    EXPECT_EQ(r.invalidPairs, 30);
  }
}

TEST(RotationCoefficients, ResultDoesNotDependOnTheThreadCount)
{
  const mf::TetMesh mesh = lattice(4, 0.2, 9);
  const mf::Connection connection(mesh,
                                  metricAt(mesh,
                                           [](const Vector3d& x) {
                                             Matrix3d A;
                                             A << 1 + 0.1 * x.x(), 0.05 * x.y(), 0.0, 0.05 * x.y(),
                                               1 + 0.05 * x.z() * x.z(), 0.0, 0.0, 0.0, 1.0;
                                             return A;
                                           }),
                                  mf::ConnectionScheme::Thesis);
  const mf::VoxelGrid grid = mf::voxelGridOverBox(mf::meshBounds(mesh), {{24, 20, 18}});
  mf::RotationCoefficientOptions one;
  one.threads = 1;
  mf::RotationCoefficientOptions four;
  four.parallelFor = mf::threadParallelFor(4);
  const auto a = mf::computeRotationCoefficients(mesh, connection, grid, one);
  const auto b = mf::computeRotationCoefficients(mesh, connection, grid, four);
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_EQ(a.rotations[axis], b.rotations[axis]);
  EXPECT_EQ(a.pairValid, b.pairValid);
  EXPECT_EQ(a.mask, b.mask);
  EXPECT_EQ(a.metricSqrt, b.metricSqrt);
  EXPECT_EQ(a.statistics.evaluations, b.statistics.evaluations);
  EXPECT_EQ(a.tetsVisited, b.tetsVisited);
  double turned = 0.0;
  for (double q : a.rotations[0])
    turned = std::max(turned, 1.0 - q); // some w < 1: the metric does rotate frames
  EXPECT_GT(turned, 1e-6);
}

TEST(RotationCoefficients, ProgressCanStopAndBadOptionsAreRefused)
{
  const mf::TetMesh mesh = lattice(2);
  const mf::Connection connection(
    mesh,
    metricAt(mesh, [](const Vector3d&) { return Matrix3d::Identity(); }),
    mf::ConnectionScheme::Recovered);
  const mf::VoxelGrid grid = mf::voxelGridOverBox(mf::meshBounds(mesh), {{32, 32, 32}});
  mf::RotationCoefficientOptions options;
  std::vector<double> seen;
  options.progress = [&](double p) {
    seen.push_back(p);
    return p < 0.5;
  };
  const auto r = mf::computeRotationCoefficients(mesh, connection, grid, options);
  EXPECT_TRUE(r.aborted);
  ASSERT_GE(seen.size(), 3u);
  for (std::size_t k = 1; k < seen.size(); ++k)
    EXPECT_GT(seen[k], seen[k - 1]);
  EXPECT_LT(seen.back(), 1.0);

  auto expectThrow = [&](const mf::RotationCoefficientOptions& o,
                         const mf::VoxelGrid& g,
                         const std::string& fragment) {
    try {
      mf::computeRotationCoefficients(mesh, connection, g, o);
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const mf::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  mf::RotationCoefficientOptions bad;
  bad.epsilon = 0.0;
  expectThrow(bad, grid, "Epsilon must be finite and > 0");
  bad = mf::RotationCoefficientOptions();
  bad.maximumSubdivisionDepth = 41;
  expectThrow(bad, grid, "MaximumSubdivisionDepth must be in [1, 40]");
  mf::VoxelGrid empty = grid;
  empty.dims[1] = 0;
  expectThrow(mf::RotationCoefficientOptions(), empty, "axis 1 has 0 voxels");
}
} // namespace
