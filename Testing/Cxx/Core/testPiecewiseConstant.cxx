// Tests of mfPiecewiseConstant and of the PiecewiseConstant transport against exact oracles: a
// flat metric pulled back through a piecewise-affine map (every transport is Q(p)^T Q(q), also for
// segments through edges, vertices and inside faces), and the holonomy around one interior edge of
// a Regge geometry (the rotation by the deficit angle about the edge).
#include "mfCellMetric.h"
#include "mfConnection.h"
#include "mfError.h"
#include "mfMetric.h"
#include "mfPiecewiseConstant.h"
#include "mfRotation.h"
#include "mfRotationCoefficients.h"
#include "mfTestMeshes.h"
#include "mfTetMesh.h"
#include "mfTransport.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

Matrix3d randomSpd(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Matrix3d m;
  for (int i = 0; i < 9; ++i)
    m.data()[i] = u(rng);
  return Matrix3d::Identity() + m * m.transpose() + 0.3 * (m + m.transpose());
}

double angleOf(const Matrix3d& R)
{
  return mf::rotationAngle(Eigen::Quaterniond(R));
}

TEST(FaceRotation, IsARotationAndTheIdentityForEqualMetrics)
{
  std::mt19937 rng(3);
  const Vector3d x0(0.1, 0.2, 0.0), x1(1.0, 0.1, 0.2), x2(0.3, 0.9, 0.1);
  const Vector3d into = (x1 - x0).cross(x2 - x0);
  for (int i = 0; i < 50; ++i) {
    const Matrix3d Aa = mf::metricSqrt(randomSpd(rng)), Ab = mf::metricSqrt(randomSpd(rng));
    const Matrix3d R = mf::faceRotation(Aa, Ab, x0, x1, x2, into);
    EXPECT_LT((R.transpose() * R - Matrix3d::Identity()).norm(), 1e-13);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-13);
    // the reverse crossing is the inverse
    EXPECT_LT((mf::faceRotation(Ab, Aa, x0, x1, x2, -into) * R - Matrix3d::Identity()).norm(),
              1e-13);
    EXPECT_LT((mf::faceRotation(Aa, Aa, x0, x1, x2, into) - Matrix3d::Identity()).norm(), 1e-13);
  }
}

TEST(FaceRotation, DoesNotDependOnTheFaceBasisEvenWhenTheFaceMetricsDisagree)
{
  // U = (G_b^-1 G_a)^(1/2) is intrinsic: any vertex order (and the sign of the normal vector the
  // plane is given by) gives the same rotation.
  std::mt19937 rng(5);
  const Vector3d x[3] = {Vector3d(0.1, 0.2, 0.0), Vector3d(1.0, 0.1, 0.2), Vector3d(0.3, 0.9, 0.1)};
  const Vector3d into = Vector3d(0.2, -0.1, 1.0);
  for (int i = 0; i < 20; ++i) {
    const Matrix3d Aa = mf::metricSqrt(randomSpd(rng)), Ab = mf::metricSqrt(randomSpd(rng));
    const Matrix3d R = mf::faceRotation(Aa, Ab, x[0], x[1], x[2], into);
    int order[3] = {0, 1, 2};
    while (std::next_permutation(order, order + 3)) {
      const Matrix3d Rp = mf::faceRotation(Aa, Ab, x[order[0]], x[order[1]], x[order[2]], into);
      EXPECT_LT((Rp - R).norm(), 1e-13);
    }
  }
}

// ---- Flat metric pulled back through a piecewise-affine map -------------------------------------

/// phi = a smooth map sampled at the vertices and interpolated linearly in every tet: J_T is
/// constant per tet, g_T = J_T^T J_T a Regge metric (shared faces have the same image), flat, with
/// R_T = Q_T^T (J_T = Q_T S_T), so every transport is Q_T(p)^T Q_T(q).
struct PiecewiseAffine
{
  mf::TetMesh mesh;
  std::vector<Matrix3d> tetA, tetQ;

  explicit PiecewiseAffine(mf::TetMesh m) : mesh(std::move(m))
  {
    auto phi = [](const Vector3d& p) {
      const double x = p.x(), y = p.y(), z = p.z();
      return Vector3d(
        x + 0.3 * std::sin(2 * y), y + 0.2 * z * z + 0.1 * x, z + 0.25 * x * y + 0.2 * std::sin(x));
    };
    for (const Matrix3d& J : mftest::piecewiseAffineJacobians(mesh, phi)) {
      EXPECT_GT(J.determinant(), 0.0);
      const Matrix3d S = mf::metricSqrt(J.transpose() * J);
      tetA.push_back(S);
      tetQ.push_back(J * S.inverse());
    }
  }
  mf::Connection connection() const
  {
    return mf::Connection(mesh,
                          std::vector<Matrix3d>(mesh.numberOfPoints(), Matrix3d::Identity()),
                          mf::ConnectionScheme::PiecewiseConstant,
                          tetA);
  }
  Matrix3d exact(const Vector3d& q, const Vector3d& p) const
  {
    return tetQ[mesh.findTet(p)].transpose() * tetQ[mesh.findTet(q)];
  }
};

std::vector<std::pair<Vector3d, Vector3d>> testSegments(int n)
{
  std::vector<std::pair<Vector3d, Vector3d>> s;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  for (int i = 0; i < 60; ++i) // generic
    s.emplace_back(Vector3d(u(rng), u(rng), u(rng)), Vector3d(u(rng), u(rng), u(rng)));
  // lattice-aligned: through vertices, along edges, inside faces (the voxel-pair situations)
  const double h = 1.0 / n;
  for (int i = 0; i < 12; ++i) {
    const Vector3d a = h * Vector3d(1 + i % 2, 1 + (i / 2) % 2, 1 + i % 3);
    const Vector3d c = a + 0.5 * h * Vector3d::Ones(); // a cube centre, on a Kuhn diagonal
    s.emplace_back(a, a + h * Vector3d::UnitX());
    s.emplace_back(c, c + h * Vector3d::UnitY());
    s.emplace_back(c, c + h * Vector3d(1, 1, 0));
    s.emplace_back(a, a + h * Vector3d(1, 1, 1));
    s.emplace_back(c - 0.25 * h * Vector3d::UnitZ(), c + 0.5 * h * Vector3d::UnitZ());
  }
  return s;
}

TEST(PiecewiseConstantTransport, PiecewiseAffineFlatMetricIsExactOnEverySegment)
{
  for (double jitter : {0.0, 0.2}) {
    std::vector<Vector3d> points = mftest::latticePoints(4);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    if (jitter > 0)
      mftest::moveInteriorPoints(
        points, 4, [&] { return Vector3d(jitter / 4 * Vector3d(u(rng), u(rng), u(rng))); });
    const PiecewiseAffine f(mf::TetMesh::create(std::move(points), mftest::kuhnTets(4)));
    const mf::Connection conn = f.connection();
    mf::MeshTransporter transporter(f.mesh, conn);
    double worst = 0.0, worstReverse = 0.0;
    for (const auto& s : testSegments(4)) {
      const mf::SegmentTransport t = transporter.transport(s.first, s.second);
      ASSERT_TRUE(t.valid);
      worst = std::max(worst, (t.rotation - f.exact(s.first, s.second)).norm());
      const mf::SegmentTransport r = transporter.transport(s.second, s.first);
      worstReverse = std::max(worstReverse, (r.rotation - t.rotation.transpose()).norm());
    }
    EXPECT_LT(worst, 1e-12) << "jitter " << jitter;
    EXPECT_LT(worstReverse, 1e-12) << "jitter " << jitter;
  }
}

TEST(PiecewiseConstantTransport, RotationCoefficientsAreExactInTheGaugeOfTheVoxelMetric)
{
  // Voxel centres of dims 4 and 8 on the 4-lattice lie on Kuhn diagonals and their segments run
  // through edges and faces; the stored MetricSqrt is the metric of the tet each R is expressed in.
  const PiecewiseAffine f(mftest::kuhnCube(4));
  const mf::Connection conn = f.connection();
  for (int d : {4, 8, 5}) {
    const mf::VoxelGrid grid = mf::voxelGridOverBox(mf::meshBounds(f.mesh), {{d, d, d}});
    const mf::RotationCoefficients rc = mf::computeRotationCoefficients(f.mesh, conn, grid);
    EXPECT_EQ(rc.invalidPairs, 0);
    double worst = 0.0, worstA = 0.0;
    for (long long v = 0; v < grid.voxelCount(); ++v) {
      const int c[3] = {int(v % d), int((v / d) % d), int(v / (d * d))};
      const Vector3d q = grid.origin + Vector3d(c[0], c[1], c[2]).cwiseProduct(grid.spacing);
      worstA = std::max(
        worstA,
        (mf::matrixFromRowMajor9(&rc.metricSqrt[9 * v]) - f.tetA[f.mesh.findTet(q)]).norm());
      for (int a = 0; a < 3; ++a) {
        if (c[a] + 1 == d)
          continue;
        Vector3d p = q;
        p[a] = grid.origin[a] + (c[a] + 1) * grid.spacing[a]; // bit for bit as the kernel
        const Eigen::Vector4d quat = Eigen::Map<const Eigen::Vector4d>(&rc.rotations[a][4 * v]);
        worst = std::max(worst, (mf::rotationFromQuaternion(quat) - f.exact(q, p)).norm());
      }
    }
    EXPECT_LT(worst, 1e-12) << "dims " << d;
    EXPECT_EQ(worstA, 0.0);
  }
}

TEST(PiecewiseConstantTransport, CellOrderDoesNotChangeAnyBit)
{
  std::vector<Vector3d> points = mftest::latticePoints(3);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<std::array<int, 4>> tets = mftest::kuhnTets(3);
  // a curved metric (the mean of a non-flat vertex field, face metrics disagree)
  std::vector<Matrix3d> a;
  for (const Vector3d& x : points)
    a.push_back(Vector3d(1 + 3 * x.z() * x.z(), 1 + x.x(), 2 - x.y()).asDiagonal());
  std::vector<std::array<int, 4>> shuffled = tets;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  const mf::TetMesh m1 = mf::TetMesh::create(points, tets);
  const mf::TetMesh m2 = mf::TetMesh::create(points, shuffled);
  const mf::Connection c1(m1, a, mf::ConnectionScheme::PiecewiseConstant);
  const mf::Connection c2(m2, a, mf::ConnectionScheme::PiecewiseConstant);
  const mf::VoxelGrid grid = mf::voxelGridOverBox(mf::meshBounds(m1), {{6, 6, 6}});
  const mf::RotationCoefficients r1 = mf::computeRotationCoefficients(m1, c1, grid);
  const mf::RotationCoefficients r2 = mf::computeRotationCoefficients(m2, c2, grid);
  for (int k = 0; k < 3; ++k)
    EXPECT_TRUE(r1.rotations[k] == r2.rotations[k]) << "axis " << k;
  EXPECT_TRUE(r1.metricSqrt == r2.metricSqrt);
  // and the transports are not trivial (the test could not pass with identities)
  double maxAngle = 0.0;
  for (std::size_t v = 0; v + 4 <= r1.rotations[2].size(); v += 4)
    maxAngle = std::max(maxAngle, 2 * std::acos(std::min(1.0, r1.rotations[2][v])));
  EXPECT_GT(maxAngle, 0.05);
}

// ---- Regge geometry around one interior edge
// -----------------------------------------------------

/// The edge e0 = (0,0,0) -> e1 = (0,0,1) surrounded by n tets (e0, e1, r_k, r_k+1), r_k on the unit
/// circle at z = 1/2. Tet k gets the metric of the linear map that fixes the edge and turns r_k,
/// r_k+1 to the angles alpha * 2 pi k / n: neighbouring tets agree on their shared face (a Regge
/// metric), each tet is flat, and the dihedral angles at the edge sum to 2 pi alpha: deficit
/// 2 pi (1 - alpha).
struct ReggeEdge
{
  int n;
  mf::TetMesh mesh;
  std::vector<Matrix3d> tetA;

  ReggeEdge(int count, double alpha) : n(count)
  {
    std::vector<Vector3d> pts = {Vector3d(0, 0, 0), Vector3d(0, 0, 1)};
    auto ring = [&](double angle) { return Vector3d(std::cos(angle), std::sin(angle), 0.5); };
    for (int k = 0; k < n; ++k)
      pts.push_back(ring(2 * kPi * k / n));
    std::vector<std::array<int, 4>> tets;
    for (int k = 0; k < n; ++k) {
      tets.push_back({{0, 1, 2 + k, 2 + (k + 1) % n}});
      Matrix3d E, F;
      E << ring(2 * kPi * k / n), ring(2 * kPi * (k + 1) / n), Vector3d(0, 0, 1);
      F << ring(alpha * 2 * kPi * k / n), ring(alpha * 2 * kPi * (k + 1) / n), Vector3d(0, 0, 1);
      const Matrix3d J = F * E.inverse();
      tetA.push_back(mf::metricSqrt(J.transpose() * J));
    }
    mesh = mf::TetMesh::create(pts, tets);
  }
  Vector3d centroid(int t) const
  {
    Vector3d c = Vector3d::Zero();
    for (int k = 0; k < 4; ++k)
      c += 0.25 * mesh.vertex(t, k);
    return c;
  }
};

TEST(PiecewiseConstantTransport, HolonomyAroundAnInteriorEdgeIsTheReggeDeficit)
{
  for (double alpha : {0.9, 0.97, 1.08}) {
    const ReggeEdge r(6, alpha);
    const double deficit = 2 * kPi * (1 - alpha);
    const mf::Connection conn(r.mesh,
                              std::vector<Matrix3d>(r.mesh.numberOfPoints(), Matrix3d::Identity()),
                              mf::ConnectionScheme::PiecewiseConstant,
                              r.tetA);
    mf::MeshTransporter transporter(r.mesh, conn);
    // the loop through the tet centroids, counter-clockwise about +z (the edge direction)
    Matrix3d H = Matrix3d::Identity();
    for (int k = 0; k < r.n; ++k) {
      const int a = r.mesh.findTet(r.centroid(k));
      ASSERT_EQ(a, k);
      const mf::SegmentTransport t =
        transporter.transport(r.centroid(k), r.centroid((k + 1) % r.n));
      ASSERT_TRUE(t.valid);
      H = t.rotation * H;
    }
    // H turns frames by the deficit, counter-clockwise about the edge as tet 0's orthonormal
    // coordinates see it (A_0 e_z: the g-direction of the edge mapped by R = A F).
    const Vector3d axis = (r.tetA[0] * Vector3d::UnitZ()).normalized();
    const Matrix3d expected = Eigen::AngleAxisd(deficit, axis).toRotationMatrix();
    EXPECT_LT((H - expected).norm(), 1e-12) << "alpha " << alpha;
    EXPECT_NEAR(angleOf(H), std::abs(deficit), 1e-12);
  }
}

TEST(PiecewiseConstantTransport, ThroughTheCurvedEdgeIsTheMeanOfTheTwoWaysAround)
{
  // From tet 0 to the opposite tet 3 through the edge: the ways 0-1-2-3 and 0-5-4-3 differ by
  // the deficit rotation; the rule takes half of it from each.
  const double alpha = 0.9, deficit = 2 * kPi * (1 - alpha);
  const ReggeEdge r(6, alpha);
  mf::PiecewiseConstantTransitions tr(r.mesh, r.tetA);
  auto across = [&](int a, int c) {
    Matrix3d R;
    EXPECT_TRUE(tr.transition(a, c, R));
    return R;
  };
  const Matrix3d left = across(2, 3) * across(1, 2) * across(0, 1);
  const Matrix3d right = across(4, 3) * across(5, 4) * across(0, 5);
  const Matrix3d mean = across(0, 3);
  EXPECT_NEAR(angleOf(left.transpose() * right), std::abs(deficit), 1e-12);
  EXPECT_NEAR(angleOf(left.transpose() * mean), std::abs(deficit) / 2, 1e-12);
  EXPECT_NEAR(angleOf(right.transpose() * mean), std::abs(deficit) / 2, 1e-12);
  EXPECT_LT((across(3, 0) - mean.transpose()).norm(), 1e-14);
  // A segment through the edge's interior (q and p exactly point-symmetric about (0, 0, 1/2)):
  // the mean. One that misses the edge by rounding (between the computed centroids) passes through
  // the thin slivers of tets 1 and 2, and takes that way round: the piecewise-constant transport
  // jumps by the deficit across a curved edge.
  const mf::Connection conn(r.mesh,
                            std::vector<Matrix3d>(r.mesh.numberOfPoints(), Matrix3d::Identity()),
                            mf::ConnectionScheme::PiecewiseConstant,
                            r.tetA);
  const Vector3d q = r.centroid(0), p(-q.x(), -q.y(), q.z());
  ASSERT_EQ(q.z(), 0.5);
  ASSERT_EQ(r.mesh.findTet(p), 3);
  const mf::SegmentTransport t = mf::transportSegment(r.mesh, conn, q, p);
  ASSERT_TRUE(t.valid);
  EXPECT_LT((t.rotation - mean).norm(), 1e-14);
  const mf::SegmentTransport t2 = mf::transportSegment(r.mesh, conn, q, r.centroid(3));
  ASSERT_TRUE(t2.valid);
  EXPECT_LT(std::min((t2.rotation - left).norm(), (t2.rotation - right).norm()), 1e-14);
}

TEST(PiecewiseConstantConnection, CellMetricIsCheckedAndDefaultsToTheVertexMean)
{
  const mf::TetMesh mesh = mftest::kuhnCube(1);
  std::vector<Matrix3d> a;
  for (const Vector3d& x : mesh.points)
    a.push_back(Matrix3d::Identity() * (1 + x.sum()));
  const mf::Connection mean(mesh, a, mf::ConnectionScheme::PiecewiseConstant);
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    Matrix3d m = Matrix3d::Zero();
    for (int k = 0; k < 4; ++k)
      m += 0.25 * a[mesh.tets[t][k]];
    EXPECT_LT((mean.tetMetricSqrt()[t] - m).norm(), 1e-15);
    EXPECT_EQ(mean.metricSqrt(t, mesh.vertex(t, 0)), mean.tetMetricSqrt()[t]);
    EXPECT_EQ(mean.W(t, mesh.vertex(t, 1)), Matrix3d::Zero());
  }
  std::vector<Matrix3d> cells(mesh.numberOfTets(), Matrix3d::Identity());
  cells[4](1, 1) = -2.0;
  try {
    mf::Connection c(mesh, a, mf::ConnectionScheme::PiecewiseConstant, cells);
    ADD_FAILURE() << "no error";
  } catch (const mf::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cell 4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not positive definite"), std::string::npos) << msg;
  }
  cells.pop_back();
  EXPECT_THROW(mf::Connection(mesh, a, mf::ConnectionScheme::PiecewiseConstant, cells),
               mf::InputError);
  // the other schemes ignore a cell metric
  EXPECT_NO_THROW(mf::Connection(mesh, a, mf::ConnectionScheme::Recovered, cells));
}

TEST(PiecewiseConstantConnection, EdgeLengthMetricAgreesOnSharedFaces)
{
  // The vertex mean gives neighbouring tets different face metrics; the edge-length metric gives
  // both the same (their common edges have the same lengths), and reproduces a constant metric.
  std::vector<Vector3d> points = mftest::latticePoints(3);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  mftest::moveInteriorPoints(
    points, 3, [&] { return Vector3d(0.05 * Vector3d(u(rng), u(rng), u(rng))); });
  const mf::TetMesh mesh = mf::TetMesh::create(points, mftest::kuhnTets(3));
  std::vector<Matrix3d> a;
  for (const Vector3d& x : mesh.points) {
    Matrix3d m;
    m << 1 + x.z(), 0.3 * x.x(), 0, 0.3 * x.x(), 2 - x.y(), 0.2 * x.z(), 0, 0.2 * x.z(), 1.5;
    a.push_back(m);
  }
  int fallbacks = -1;
  const std::vector<Matrix3d> edge = mf::tetEdgeLengthMetricSqrt(mesh, a, &fallbacks);
  const std::vector<Matrix3d> mean = mf::tetMeanMetricSqrt(mesh, a);
  EXPECT_EQ(fallbacks, 0);
  double worstEdge = 0.0, worstMean = 0.0;
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    for (int k = 0; k < 4; ++k) {
      const int n = mesh.neighbors[t][k];
      if (n < 0)
        continue;
      Eigen::Matrix<double, 3, 2> T;
      const Vector3d& x0 = mesh.vertex(t, (k + 1) % 4);
      T.col(0) = mesh.vertex(t, (k + 2) % 4) - x0;
      T.col(1) = mesh.vertex(t, (k + 3) % 4) - x0;
      auto gram = [&](const Matrix3d& A) { return Eigen::Matrix2d((A * T).transpose() * (A * T)); };
      worstEdge =
        std::max(worstEdge, (gram(edge[t]) - gram(edge[n])).norm() / gram(edge[t]).norm());
      worstMean =
        std::max(worstMean, (gram(mean[t]) - gram(mean[n])).norm() / gram(mean[t]).norm());
    }
  }
  EXPECT_LT(worstEdge, 1e-13);
  EXPECT_GT(worstMean, 1e-3);
  Matrix3d c;
  c << 2.0, 0.3, 0.0, 0.3, 1.0, 0.1, 0.0, 0.1, 1.5;
  for (const Matrix3d& e :
       mf::tetEdgeLengthMetricSqrt(mesh, std::vector<Matrix3d>(mesh.numberOfPoints(), c)))
    EXPECT_LT((e - c).norm(), 1e-13);
}

TEST(PiecewiseConstantConnection, EdgeLengthRuleReproducesAConstantMetricAndFallsBackWhenNoneFits)
{
  // A metric constant on a perturbed lattice: the edge-length rule gives that tensor back in every
  // tet, so the connection is flat: every transport is the identity.
  std::vector<Vector3d> points = mftest::latticePoints(3);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  mftest::moveInteriorPoints(
    points, 3, [&] { return Vector3d(0.06 * Vector3d(u(rng), u(rng), u(rng))); });
  const mf::TetMesh mesh = mf::TetMesh::create(points, mftest::kuhnTets(3));
  Matrix3d c;
  c << 2.0, 0.4, -0.1, 0.4, 1.2, 0.3, -0.1, 0.3, 0.8;
  const std::vector<Matrix3d> constant(mesh.numberOfPoints(), c);
  int fallbacks = -1;
  const std::vector<Matrix3d> cells =
    mf::cellMetricSqrt(mesh, constant, mf::CellMetric::EdgeLengths, &fallbacks);
  EXPECT_EQ(fallbacks, 0);
  for (const Matrix3d& e : cells)
    EXPECT_LT((e - c).norm(), 1e-12);
  const mf::Connection flat(mesh, constant, mf::ConnectionScheme::PiecewiseConstant, cells);
  mf::MeshTransporter transporter(mesh, flat, mf::TransportSettings());
  const mf::SegmentTransport t =
    transporter.transport(Vector3d(0.11, 0.23, 0.31), Vector3d(0.87, 0.71, 0.64));
  ASSERT_TRUE(t.valid);
  EXPECT_LT((t.rotation - Matrix3d::Identity()).norm(), 1e-12);

  // A varying metric: each rule gives its own function's values, and they differ.
  std::vector<Matrix3d> a;
  for (const Vector3d& x : mesh.points)
    a.push_back(c * (1 + 0.8 * x.x() * x.y()) + Matrix3d::Identity() * x.z());
  const std::vector<Matrix3d> edge = mf::cellMetricSqrt(mesh, a, mf::CellMetric::EdgeLengths);
  const std::vector<Matrix3d> mean = mf::cellMetricSqrt(mesh, a, mf::CellMetric::VertexMean);
  const std::vector<Matrix3d> expected = mf::tetEdgeLengthMetricSqrt(mesh, a);
  const mf::Connection byDefault(mesh, a, mf::ConnectionScheme::PiecewiseConstant);
  double worst = 0.0, worstMean = 0.0, apart = 0.0;
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    worst = std::max(worst, (edge[t] - expected[t]).norm());
    worstMean = std::max(worstMean, (mean[t] - byDefault.tetMetricSqrt()[t]).norm());
    apart = std::max(apart, (edge[t] - mean[t]).norm());
  }
  EXPECT_EQ(worst, 0.0);
  EXPECT_LT(worstMean, 1e-15);
  EXPECT_GT(apart, 1e-3);

  // One tet whose edge lengths break the triangle inequality (|01| = 100 > 2 x 35.4 = |02| +
  // |12|): no metric has them, the tet keeps the mean and is counted.
  const mf::TetMesh one = mf::TetMesh::create(
    {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0.5, 0.8, 0), Vector3d(0.5, 0.3, 0.8)},
    {{0, 1, 2, 3}});
  const Matrix3d stretched = Eigen::Vector3d(100, 1, 1).asDiagonal();
  const std::vector<Matrix3d> b = {
    stretched, stretched, Matrix3d::Identity(), Matrix3d::Identity()};
  const std::vector<Matrix3d> kept =
    mf::cellMetricSqrt(one, b, mf::CellMetric::EdgeLengths, &fallbacks);
  EXPECT_EQ(fallbacks, 1);
  EXPECT_LT((kept[0] - mf::tetMeanMetricSqrt(one, b)[0]).norm(), 1e-15);
  mf::cellMetricSqrt(one, b, mf::CellMetric::VertexMean, &fallbacks);
  EXPECT_EQ(fallbacks, 0);
}

TEST(PiecewiseConstantConnection, CellMetricNames)
{
  EXPECT_EQ(mf::cellMetricFromName("mean"), mf::CellMetric::VertexMean);
  EXPECT_EQ(mf::cellMetricFromName("edge-lengths"), mf::CellMetric::EdgeLengths);
  EXPECT_EQ(std::string(mf::cellMetricName(mf::CellMetric::EdgeLengths)), "edge-lengths");
  EXPECT_EQ(std::string(mf::cellMetricName(mf::CellMetric::VertexMean)), "mean");
  try {
    mf::cellMetricFromName("regge");
    ADD_FAILURE() << "no error";
  } catch (const mf::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown cell metric 'regge' (expected mean or edge-lengths)");
  }
}

TEST(PiecewiseConstantConnection, NamesAndAliases)
{
  EXPECT_EQ(mf::connectionSchemeFromName("piecewise-constant"),
            mf::ConnectionScheme::PiecewiseConstant);
  EXPECT_EQ(mf::connectionSchemeFromName("regge"), mf::ConnectionScheme::PiecewiseConstant);
  EXPECT_EQ(mf::connectionSchemeFromName("constant"), mf::ConnectionScheme::Centroid);
  EXPECT_EQ(std::string(mf::connectionSchemeName(mf::ConnectionScheme::Centroid)), "centroid");
  EXPECT_EQ(std::string(mf::connectionSchemeName(mf::ConnectionScheme::PiecewiseConstant)),
            "piecewise-constant");
}
} // namespace
