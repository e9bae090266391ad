// Tests of mfMetricDesign: log-Euclidean interpolation of metric constraints on tet meshes
// (exact reproduction, constants, the maximum principle, closed forms on bar meshes, screening,
// grading) and the error contract.
#include "mfMetricDesign.h"

#include "mfExpectInputError.h"
#include "mfMedit.h"
#include "mfMetric.h"
#include "mfTestMeshes.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d randomSpd(std::mt19937& rng, double spread)
{
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(-spread, spread);
  const Matrix3d r =
    Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  return r * Vector3d(std::exp(u(rng)), std::exp(u(rng)), std::exp(u(rng))).asDiagonal() *
         r.transpose();
}

Vector3d logEigenvalues(const Matrix3d& a)
{
  return Eigen::SelfAdjointEigenSolver<Matrix3d>(a, Eigen::EigenvaluesOnly)
    .eigenvalues()
    .array()
    .log()
    .matrix();
}

// The box [0, length] x [0, width]^2 as an n^3 Kuhn lattice: orthoschemes, no obtuse dihedral
// angle, so the design weights are the exact P1 stiffness.
mf::TetMesh bar(int n, double length, double width)
{
  return mf::TetMesh::create(
    mftest::latticePoints(n, Vector3d::Zero(), Vector3d(length, width, width)),
    mftest::kuhnTets(n));
}

// A perturbed lattice: many obtuse dihedral angles, so the clamping of the weights matters.
mf::TetMesh jittered(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.15 / n, 0.15 / n);
  std::vector<Vector3d> points = mftest::latticePoints(n);
  mftest::moveInteriorPoints(points, n, [&] { return Vector3d(u(rng), u(rng), u(rng)); });
  return mf::TetMesh::create(points, mftest::kuhnTets(n));
}

std::vector<mf::MetricConstraint> endConstraints(const mf::TetMesh& mesh,
                                                 double length,
                                                 const Matrix3d& a0,
                                                 const Matrix3d& a1)
{
  std::vector<mf::MetricConstraint> constraints;
  for (int v = 0; v < mesh.numberOfPoints(); ++v) {
    if (mesh.points[v].x() == 0.0) {
      constraints.push_back({v, a0});
    } else if (mesh.points[v].x() == length) {
      constraints.push_back({v, a1});
    }
  }
  return constraints;
}

TEST(MetricDesign, ConstraintsAreReproducedExactly)
{
  const mf::TetMesh mesh = jittered(5, 3);
  std::mt19937 rng(11);
  std::vector<mf::MetricConstraint> constraints;
  for (int v = 0; v < mesh.numberOfPoints(); v += 17) {
    constraints.push_back({v, randomSpd(rng, 1.5)});
  }
  for (const mf::MetricDesignMode mode :
       {mf::MetricDesignMode::Harmonic, mf::MetricDesignMode::LowCurvature}) {
    mf::MetricDesignOptions options;
    options.mode = mode;
    const mf::MetricDesignResult result = mf::designMetric(mesh, constraints, options);
    EXPECT_EQ(result.constrainedVertices, static_cast<int>(constraints.size()));
    for (const mf::MetricConstraint& c : constraints) {
      EXPECT_LT((result.metricSqrt[c.vertex] - c.metricSqrt).norm(), 1e-12 * c.metricSqrt.norm())
        << "vertex " << c.vertex;
    }
  }
}

TEST(MetricDesign, OneConstantConstraintGivesTheConstantField)
{
  const mf::TetMesh mesh = jittered(4, 5);
  std::mt19937 rng(2);
  const Matrix3d a = randomSpd(rng, 1.0);
  for (const mf::MetricDesignMode mode :
       {mf::MetricDesignMode::Harmonic, mf::MetricDesignMode::LowCurvature}) {
    mf::MetricDesignOptions options;
    options.mode = mode;
    const mf::MetricDesignResult result = mf::designMetric(mesh, {{7, a}}, options);
    for (int v = 0; v < mesh.numberOfPoints(); ++v) {
      ASSERT_LT((result.metricSqrt[v] - a).norm(), 1e-11 * a.norm()) << "vertex " << v;
    }
  }
}

TEST(MetricDesign, HarmonicObeysTheMaximumPrincipleOnLogEigenvalues)
{
  const mf::TetMesh mesh = jittered(6, 9);
  std::mt19937 rng(4);
  std::vector<mf::MetricConstraint> constraints;
  double lo = 1e300, hi = -1e300;
  for (int v = 3; v < mesh.numberOfPoints(); v += 29) {
    constraints.push_back({v, randomSpd(rng, 2.0)});
    const Vector3d e = logEigenvalues(constraints.back().metricSqrt);
    lo = std::min(lo, e[0]);
    hi = std::max(hi, e[2]);
  }
  const mf::MetricDesignResult result = mf::designMetric(mesh, constraints, {});
  double seenLo = 1e300, seenHi = -1e300;
  for (const Matrix3d& a : result.metricSqrt) {
    const Vector3d e = logEigenvalues(a);
    seenLo = std::min(seenLo, e[0]);
    seenHi = std::max(seenHi, e[2]);
  }
  EXPECT_GE(seenLo, lo - 1e-12);
  EXPECT_LE(seenHi, hi + 1e-12);
  // The interpolant is not trivially the extremes: it spans most of the range.
  EXPECT_LT(seenHi - seenLo, hi - lo + 1e-12);
  EXPECT_GT(seenHi - seenLo, 0.5 * (hi - lo));
}

TEST(MetricDesign, TwoEndConstraintsOnABarGiveTheGeometricMean)
{
  // log g linear along the bar: A(x) = exp((1 - t) log A0 + t log A1), t = x / L, exactly
  // (P1 reproduces linear fields; both modes: a linear field has zero discrete Laplacian inside).
  const double length = 4.0;
  const mf::TetMesh mesh = bar(6, length, 0.5);
  std::mt19937 rng(8);
  const Matrix3d a0 = randomSpd(rng, 1.0);
  const Matrix3d a1 = randomSpd(rng, 1.0);
  const Matrix3d l0 = mf::logSymmetricPositiveDefinite(a0);
  const Matrix3d l1 = mf::logSymmetricPositiveDefinite(a1);
  const auto constraints = endConstraints(mesh, length, a0, a1);
  mf::MetricDesignOptions harmonic;
  const mf::MetricDesignResult result = mf::designMetric(mesh, constraints, harmonic);
  for (int v = 0; v < mesh.numberOfPoints(); ++v) {
    const double t = mesh.points[v].x() / length;
    const Matrix3d expected = mf::expSymmetric((1.0 - t) * l0 + t * l1);
    ASSERT_LT((result.metricSqrt[v] - expected).norm(), 1e-10) << "vertex " << v;
  }
  // Isotropic sizes: h(x) = h0^(1 - t) h1^t.
  const auto sizes =
    endConstraints(mesh, length, Matrix3d::Identity() / 0.01, Matrix3d::Identity() / 0.1);
  const mf::MetricDesignResult sized = mf::designMetric(mesh, sizes, harmonic);
  for (int v = 0; v < mesh.numberOfPoints(); ++v) {
    const double t = mesh.points[v].x() / length;
    EXPECT_NEAR(1.0 / sized.metricSqrt[v](0, 0), std::pow(0.01, 1.0 - t) * std::pow(0.1, t), 1e-12);
  }
}

TEST(MetricDesign, InteriorSizeBlendsWithTheScreeningClosedForm)
{
  // 1D screened problem u'' = (u - u_i) / l^2, u(0) = u(L) = u_b:
  // u = u_i + (u_b - u_i) cosh((x - L/2) / l) / cosh(L / (2 l)), u = log of the size.
  const double length = 1.0, l = 0.2;
  const mf::TetMesh mesh = bar(24, length, 0.1);
  const auto constraints =
    endConstraints(mesh, length, Matrix3d::Identity() / 0.02, Matrix3d::Identity() / 0.02);
  mf::MetricDesignOptions options;
  options.interiorSize = 0.1;
  options.transitionLength = l;
  const mf::MetricDesignResult result = mf::designMetric(mesh, constraints, options);
  double worst = 0.0;
  for (int v = 0; v < mesh.numberOfPoints(); ++v) {
    const double x = mesh.points[v].x();
    const double ub = std::log(0.02), ui = std::log(0.1);
    const double u =
      ui + (ub - ui) * std::cosh((x - 0.5 * length) / l) / std::cosh(0.5 * length / l);
    worst = std::max(worst, std::abs(-std::log(result.metricSqrt[v](0, 0)) - u));
  }
  EXPECT_LT(worst, 0.01 * std::abs(std::log(0.1 / 0.02))) << "max error in log size " << worst;
  // With no constraint at all the interior size is everywhere.
  const mf::MetricDesignResult plain = mf::designMetric(mesh, {}, options);
  for (const Matrix3d& a : plain.metricSqrt) {
    ASSERT_LT((a - Matrix3d::Identity() / 0.1).norm(), 1e-9);
  }
}

TEST(MetricDesign, GradingBoundsTheGrowthAlongEveryEdge)
{
  const mf::TetMesh mesh = jittered(8, 1);
  // Fine at one corner, coarse everywhere else: without grading the size jumps.
  std::vector<mf::MetricConstraint> constraints{{0, Matrix3d::Identity() / 0.005}};
  mf::MetricDesignOptions options;
  options.interiorSize = 0.5;
  options.transitionLength = 0.05;
  options.grading = 0.3;
  const mf::MetricDesignResult result = mf::designMetric(mesh, constraints, options);
  EXPECT_GT(result.gradedVertices, 0);
  EXPECT_LT((result.metricSqrt[0] - constraints[0].metricSqrt).norm(), 1e-12 / 0.005);
  int edges = 0;
  for (const auto& tet : mesh.tets) {
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        if (i == j) {
          continue;
        }
        const Matrix3d gu = result.metricSqrt[tet[i]] * result.metricSqrt[tet[i]];
        const Matrix3d gv = result.metricSqrt[tet[j]] * result.metricSqrt[tet[j]];
        const Vector3d e = mesh.points[tet[j]] - mesh.points[tet[i]];
        const double growth = 1.0 + options.grading * std::sqrt(e.dot(gu * e));
        // g_v is at least as fine as g_u propagated: (g_u / growth^2) <= g_v in Loewner order.
        const double excess = Eigen::GeneralizedSelfAdjointEigenSolver<Matrix3d>(
                                gu / (growth * growth), gv, Eigen::EigenvaluesOnly)
                                .eigenvalues()[2];
        ASSERT_LE(excess, 1.0 + 1e-6) << "edge " << tet[i] << " -> " << tet[j];
        ++edges;
      }
    }
  }
  EXPECT_GT(edges, 0);
  // Isotropic sizes grow at most G per unit length from the corner constraint.
  for (int v = 0; v < mesh.numberOfPoints(); ++v) {
    const double h = 1.0 / result.metricSqrt[v](0, 0);
    ASSERT_LE(h, 0.005 + options.grading * 3.0 * mesh.points[v].norm() + 1e-12);
  }
}

TEST(MetricDesign, SharedMeshesGiveFiniteSpdMetrics)
{
  for (const std::string name :
       {"cubeM.mesh", "sphere_r0.17.mesh", "bunny.mesh", "octopus-low.mesh", "sphere_r0.12.mesh"}) {
    const mf::MeditMesh medit = mf::readMedit(std::string(METRICFIELDS_DATA_DIR) + "/" + name);
    const mf::TetMesh mesh = mf::TetMesh::create(medit.vertices, medit.tetrahedra);
    std::vector<mf::MetricConstraint> constraints;
    for (const int v : mf::boundaryVertices(mesh)) {
      constraints.push_back({v, Matrix3d::Identity() / 0.02});
    }
    for (const mf::MetricDesignMode mode :
         {mf::MetricDesignMode::Harmonic, mf::MetricDesignMode::LowCurvature}) {
      mf::MetricDesignOptions options;
      options.mode = mode;
      options.interiorSize = 0.1;
      const mf::MetricDesignResult result = mf::designMetric(mesh, constraints, options);
      for (int v = 0; v < mesh.numberOfPoints(); ++v) {
        const Matrix3d& a = result.metricSqrt[v];
        ASSERT_TRUE(a.allFinite()) << name << " vertex " << v;
        ASSERT_GT(Eigen::SelfAdjointEigenSolver<Matrix3d>(a).eigenvalues()[0], 0.0)
          << name << " vertex " << v;
      }
    }
  }
}

TEST(MetricDesign, StretchedMetricSqrtStretchesAlongTheDirection)
{
  const Vector3d d = Vector3d(1, 2, 2) / 3.0;
  const Matrix3d a = mf::stretchedMetricSqrt(0.1, 3.0 * d, 4.0);
  EXPECT_LT((a * d - d / 0.4).norm(), 1e-12);
  const Vector3d across = Vector3d(2, -1, 0).normalized();
  EXPECT_LT((a * across - across / 0.1).norm(), 1e-12);
  EXPECT_LT((a - a.transpose()).norm(), 1e-15);
}

TEST(MetricDesign, IntersectionKeepsTheFinerMetricInEveryDirection)
{
  const Matrix3d fine = Matrix3d::Identity() / (0.1 * 0.1);
  const Matrix3d coarse = Matrix3d::Identity() / (0.3 * 0.3);
  EXPECT_LT((mf::intersectMetrics(fine, coarse) - fine).norm(), 1e-9);
  EXPECT_LT((mf::intersectMetrics(coarse, fine) - fine).norm(), 1e-9);
  const Matrix3d a = Vector3d(1, 4, 9).asDiagonal();
  const Matrix3d b = Vector3d(4, 1, 1).asDiagonal();
  EXPECT_LT((mf::intersectMetrics(a, b) - Matrix3d(Vector3d(4, 4, 9).asDiagonal())).norm(), 1e-9);
}

TEST(MetricDesign, NearestVertexAndBoundaryVertices)
{
  const mf::TetMesh mesh = mftest::kuhnCube(2);
  EXPECT_EQ(mf::nearestVertex(mesh, Vector3d(0.49, 0.02, 0.98)),
            mftest::latticeVertexId(2, 1, 0, 2));
  EXPECT_EQ(mf::nearestVertex(mesh, Vector3d(5, 5, 5)), mftest::latticeVertexId(2, 2, 2, 2));
  EXPECT_EQ(mf::boundaryVertices(mesh).size(), 26u); // all but the centre of the 3^3 lattice
}

TEST(MetricDesign, BadInputIsRejectedWithAReason)
{
  const mf::TetMesh mesh = mftest::kuhnCube(2);
  mftest::expectInputError([&] { mf::designMetric(mesh, {}, {}); }, {"no constraint"});
  mftest::expectInputError(
    [&] {
      mf::designMetric(mesh, {{99, Matrix3d::Identity()}}, {});
    },
    {"vertex 99", "27 points"});
  Matrix3d notSpd = Matrix3d::Identity();
  notSpd(2, 2) = -1.0;
  mftest::expectInputError(
    [&] {
      mf::designMetric(mesh, {{3, notSpd}}, {});
    },
    {"constraint MetricSqrt", "3"});
  mf::MetricDesignOptions bad;
  bad.grading = std::nan("");
  mftest::expectInputError(
    [&] {
      mf::designMetric(mesh, {{3, Matrix3d::Identity()}}, bad);
    },
    {"grading"});
  mftest::expectInputError([] { mf::stretchedMetricSqrt(0.1, Vector3d::Zero(), 2.0); },
                           {"direction"});
  mftest::expectInputError([] { mf::metricDesignModeFromName("smooth"); }, {"smooth"});
  // Two separate cubes, a constraint in one only.
  std::vector<Vector3d> points = mftest::latticePoints(1);
  std::vector<std::array<int, 4>> tets = mftest::kuhnTets(1);
  const int offset = static_cast<int>(points.size());
  for (const Vector3d& p : mftest::latticePoints(1)) {
    points.push_back(p + Vector3d(3, 0, 0));
  }
  for (auto t : mftest::kuhnTets(1)) {
    for (int& v : t) {
      v += offset;
    }
    tets.push_back(t);
  }
  const mf::TetMesh two = mf::TetMesh::create(points, tets);
  mftest::expectInputError(
    [&] {
      mf::designMetric(two, {{0, Matrix3d::Identity()}}, {});
    },
    {"has no constraint"});
}
} // namespace
