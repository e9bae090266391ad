// Tests of mfMetricCurvature: the holonomy of small loops per tet. Gauss-Bonnet on the thesis's
// 2D analogue (the integrated curvature of each half of the cube is the closed form of
// docs/frames-layers2d.md), zero for constant metrics, convergence to zero for a flat metric
// pulled back through a smooth map, and the rotation log.
#include "mfMetricCurvature.h"

#include "mfConnection.h"
#include "mfMetric.h"
#include "mfRotation.h"
#include "mfTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

std::vector<Matrix3d> vertexMetric(const mf::TetMesh& mesh,
                                   const std::function<Matrix3d(const Vector3d&)>& a)
{
  std::vector<Matrix3d> values;
  for (const Vector3d& p : mesh.points) {
    values.push_back(a(p));
  }
  return values;
}

Vector3d centroid(const mf::TetMesh& mesh, int t)
{
  return 0.25 * (mesh.vertex(t, 0) + mesh.vertex(t, 1) + mesh.vertex(t, 2) + mesh.vertex(t, 3));
}

TEST(MetricCurvature, RotationLogInvertsTheExponential)
{
  const Vector3d w(0.3, -1.1, 0.7);
  EXPECT_LT((mf::rotationLog(mf::rotationExp(w)) - w).norm(), 1e-14);
  EXPECT_LT(mf::rotationLog(Matrix3d::Identity()).norm(), 1e-300);
  const Vector3d tiny(1e-9, 2e-9, -3e-9);
  EXPECT_LT((mf::rotationLog(mf::rotationExp(tiny)) - tiny).norm(), 1e-22);
}

TEST(MetricCurvature, ConstantMetricsHaveNoCurvature)
{
  const mf::TetMesh mesh = mftest::kuhnCube(3);
  const Matrix3d a = (Matrix3d() << 2.0, 0.3, 0.0, 0.3, 1.0, 0.1, 0.0, 0.1, 0.5).finished();
  const mf::Connection connection(
    mesh, std::vector<Matrix3d>(mesh.numberOfPoints(), a), mf::ConnectionScheme::Recovered);
  for (const Matrix3d& c : mf::tetCurvature(mesh, connection)) {
    ASSERT_LT(c.norm(), 1e-12);
  }
}

// g = h^2 (dx^2 + dz^2) + dy^2 (the thesis's 2D analogue, k = 10): the holonomy lives in the
// xz-plane, about y, with density K h^2 = -(log h)''. Integrated over z in [0, 1/2] it is
// -(log h)'(1/2) = -27 / 5.5 per unit area in x and y (the kink at z = 1/3 carries -27, the middle
// third's positive part up to z = 1/2 gives back 27 (1 - 1/5.5)); over [1/2, 1] the opposite.
TEST(MetricCurvature, GaussBonnetOnTheTwoDimensionalAnalogue)
{
  const double k = 10.0;
  const Eigen::AlignedBox3d box(Vector3d::Zero(), Vector3d::Ones());
  // The recovered connection is continuous, so all of its curvature is inside the tets; the
  // per-tet schemes put part of it in the jumps of W across faces, which these loops do not see.
  for (const mf::ConnectionScheme scheme : {mf::ConnectionScheme::Recovered}) {
    const mf::TetMesh mesh = mftest::kuhnCube(12);
    const mf::Connection connection(mesh,
                                    vertexMetric(mesh,
                                                 [&](const Vector3d& x) {
                                                   return mf::presetMetricSqrt(
                                                     mf::MetricPreset::Layers2D, k, x, box);
                                                 }),
                                    scheme);
    const std::vector<Matrix3d> curvature = mf::tetCurvature(mesh, connection);
    double lower = 0.0, upper = 0.0, other = 0.0, total = 0.0;
    for (int t = 0; t < mesh.numberOfTets(); ++t) {
      const double v = mesh.volume(t);
      const double y = curvature[t](1, 1); // about y, loop in the xz-plane
      (centroid(mesh, t).z() < 0.5 ? lower : upper) += v * y;
      total += v * curvature[t].norm();
      other += v * (curvature[t].norm() - std::abs(y));
    }
    const double expected = (3.0 * (k - 1.0)) / (3.0 * 0.5 * (k - 1.0) - k + 2.0);
    SCOPED_TRACE(mf::connectionSchemeName(scheme));
    EXPECT_NEAR(std::abs(lower), expected, 0.05 * expected) << "lower " << lower;
    EXPECT_NEAR(upper, -lower, 0.05 * expected) << "upper " << upper;
    EXPECT_LT(lower * upper, 0.0);
    // Nothing but the y-rotation in the xz-plane loops.
    EXPECT_LT(other, 0.02 * total) << "other " << other << " of " << total;
  }
}

// A flat metric g = J^T J of the map phi(x) = (x + 0.15 sin(2y), y + 0.1 sin(3z), z): zero
// curvature in the continuum; the discrete one shrinks under refinement.
TEST(MetricCurvature, PulledBackFlatMetricConvergesToZero)
{
  const auto metric = [](const Vector3d& x) {
    Matrix3d j = Matrix3d::Identity();
    j(0, 1) = 0.3 * std::cos(2.0 * x.y());
    j(1, 2) = 0.3 * std::cos(3.0 * x.z());
    return mf::metricSqrt(j.transpose() * j);
  };
  std::vector<double> mean;
  for (const int n : {4, 8, 16}) {
    const mf::TetMesh mesh = mftest::kuhnCube(n);
    const mf::Connection connection(
      mesh, vertexMetric(mesh, metric), mf::ConnectionScheme::Recovered);
    const std::vector<Matrix3d> curvature = mf::tetCurvature(mesh, connection);
    double sum = 0.0;
    for (int t = 0; t < mesh.numberOfTets(); ++t) {
      sum += mesh.volume(t) * curvature[t].norm();
    }
    mean.push_back(sum);
  }
  std::printf("pulled-back flat metric, integrated |curvature| at n = 4, 8, 16: %g %g %g\n",
              mean[0],
              mean[1],
              mean[2]);
  // Measured 0.105, 0.077, 0.045: first order once the boundary layer (where the recovery is
  // one-sided) is resolved.
  EXPECT_LT(mean[1], 0.8 * mean[0]);
  EXPECT_LT(mean[2], 0.65 * mean[1]);
}
} // namespace
