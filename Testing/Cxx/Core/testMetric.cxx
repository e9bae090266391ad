// Tests of mfMetric: SPD checks, square roots, size field, the thesis presets (MATH.md 1, 7).
#include "mfError.h"
#include "mfExpectInputError.h"
#include "mfMetric.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d randomRotation(std::mt19937& rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

using mftest::expectInputError;

TEST(Metric, SqrtOfDiagonalAndRotatedDiagonal)
{
  const Matrix3d g = Vector3d(4.0, 9.0, 16.0).asDiagonal();
  const Matrix3d a = mf::metricSqrt(g);
  EXPECT_NEAR((a - Matrix3d(Vector3d(2.0, 3.0, 4.0).asDiagonal())).norm(), 0.0, 1e-14);

  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Matrix3d r = randomRotation(rng);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    const Vector3d d(std::exp(u(rng)), std::exp(u(rng)), std::exp(u(rng)));
    const Matrix3d gg = r * d.asDiagonal() * r.transpose();
    const Matrix3d expected = r * d.cwiseSqrt().asDiagonal() * r.transpose();
    const Matrix3d aa = mf::metricSqrt(gg);
    const double scale = d.maxCoeff();
    EXPECT_LT((aa - expected).norm(), 1e-13 * std::sqrt(scale)) << "trial " << trial;
    EXPECT_LT((aa * aa - gg).norm(), 1e-13 * scale) << "trial " << trial;
    EXPECT_EQ(aa, aa.transpose()) << "the root is exactly symmetric";
  }
}

TEST(Metric, SqrtSymmetrisesItsInput)
{
  // (g + g^T)/2 = diag(1, 4, 9) + off-diagonal 0: the antisymmetric part must be ignored.
  Matrix3d g = Vector3d(1.0, 4.0, 9.0).asDiagonal();
  g(0, 1) = 1e-12;
  g(1, 0) = -1e-12;
  EXPECT_NEAR(
    (mf::metricSqrt(g) - Matrix3d(Vector3d(1.0, 2.0, 3.0).asDiagonal())).norm(), 0.0, 1e-15);
}

TEST(Metric, CheckerAcceptsSpdAndSymmetrises)
{
  Matrix3d m;
  m << 2.0, 0.5, 0.1, 0.5, 3.0, 0.2, 0.1, 0.2, 4.0;
  Matrix3d almost = m;
  almost(0, 2) += 1e-12; // relative asymmetry 2.5e-13: round-off, accepted
  const Matrix3d s = mf::checkSymmetricPositiveDefinite(almost, 3, "g");
  EXPECT_EQ(s, s.transpose());
  EXPECT_DOUBLE_EQ(s(0, 2), 0.1 + 0.5e-12);
  // Scale invariance: a tiny but perfectly conditioned metric is fine.
  EXPECT_NO_THROW(mf::checkSymmetricPositiveDefinite(1e-30 * m, 0));
  EXPECT_NO_THROW(mf::checkSymmetricPositiveDefinite(1e30 * m, 0));
}

TEST(Metric, CheckerRejectsNonFinite)
{
  Matrix3d m = Matrix3d::Identity();
  m(1, 2) = std::numeric_limits<double>::quiet_NaN();
  expectInputError([&] { mf::checkSymmetricPositiveDefinite(m, 17, "metric g"); },
                   {"point 17", "metric g", "non-finite", "nan"});
  m(1, 2) = std::numeric_limits<double>::infinity();
  expectInputError([&] { mf::checkSymmetricPositiveDefinite(m, 4); },
                   {"point 4", "non-finite", "inf"});
}

TEST(Metric, CheckerRejectsNonSymmetric)
{
  Matrix3d m = Matrix3d::Identity();
  m(0, 1) = 1e-6;
  expectInputError([&] { mf::checkSymmetricPositiveDefinite(m, 42, "MetricSqrt"); },
                   {"point 42", "MetricSqrt", "not symmetric", "[[1, 9.9999999999999995e-07, 0]"});
  // Just beyond the tolerance is rejected too (relative 2e-10 > 1e-10).
  m(0, 1) = 2e-10;
  expectInputError([&] { mf::checkSymmetricPositiveDefinite(m, 1); }, {"not symmetric"});
}

TEST(Metric, CheckerRejectsNonPositiveDefinite)
{
  expectInputError(
    [&] { mf::checkSymmetricPositiveDefinite(Vector3d(1.0, -1.0, 1.0).asDiagonal(), 9); },
    {"point 9", "not positive definite", "smallest eigenvalue -"});
  expectInputError(
    [&] { mf::checkSymmetricPositiveDefinite(Vector3d(1.0, 1.0, 0.0).asDiagonal(), 5); },
    {"point 5", "not positive definite"});
  // Numerically singular: the smallest eigenvalue is below the eigen-solver's error bound.
  expectInputError(
    [&] { mf::checkSymmetricPositiveDefinite(Vector3d(1.0, 1.0, 1e-20).asDiagonal(), 6); },
    {"point 6", "not positive definite"});
  // A parameter matrix (negative point id): the message names only the parameter.
  try {
    mf::checkSymmetricPositiveDefinite(Vector3d(1.0, -1.0, 1.0).asDiagonal(), -1, "ConstantMatrix");
    ADD_FAILURE() << "no error";
  } catch (const mf::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("ConstantMatrix is not positive definite", 0), 0u)
      << e.what();
  }
  // Positive diagonal but indefinite: eigenvalues of [[1,2],[2,1]] are 3 and -1.
  Matrix3d m;
  m << 1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0;
  expectInputError([&] { mf::metricSqrtChecked(m, 11); }, {"point 11", "metric g"});
}

TEST(Metric, ComponentLayouts)
{
  const double six[6] = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}; // XX YY ZZ XY YZ XZ
  Matrix3d expected;
  expected << 1.0, 4.0, 6.0, 4.0, 2.0, 5.0, 6.0, 5.0, 3.0;
  EXPECT_EQ(mf::symmetricFromVtk6(six), expected);

  const double nine[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const Matrix3d m = mf::matrixFromRowMajor9(nine);
  EXPECT_EQ(m(0, 1), 2.0);
  EXPECT_EQ(m(1, 0), 4.0);
  EXPECT_EQ(m(2, 1), 8.0);
  double back[9];
  mf::matrixToRowMajor9(m, back);
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(back[i], nine[i]);
  }
}

TEST(Metric, SizeField)
{
  EXPECT_EQ(mf::sizeFieldMetricSqrt(0.5, 0), Matrix3d(2.0 * Matrix3d::Identity()));
  EXPECT_EQ(mf::sizeFieldMetricSqrt(4.0, 0), Matrix3d(0.25 * Matrix3d::Identity()));
  expectInputError([] { mf::sizeFieldMetricSqrt(0.0, 12); }, {"point 12", "h = 0"});
  expectInputError([] { mf::sizeFieldMetricSqrt(-2.5, 13); }, {"point 13", "h = -2.5"});
  expectInputError([] { mf::sizeFieldMetricSqrt(std::nan(""), 14); }, {"point 14", "nan"});
  expectInputError([] { mf::sizeFieldMetricSqrt(std::numeric_limits<double>::infinity(), 15); },
                   {"point 15"});
}

const Eigen::AlignedBox3d unitCube(Vector3d::Zero(), Vector3d::Ones());

Matrix3d diag(double a, double b, double c)
{
  return Vector3d(a, b, c).asDiagonal();
}

TEST(Metric, ArrayTupleConversion)
{
  // 1 component: a size field; 6: VTK tensor order; 9: row-major; g (isMetric) or A itself.
  const double h[1] = {0.5};
  EXPECT_EQ(mf::metricSqrtFromTuple(h, 1, true, 0, "array 'h'"),
            Matrix3d(2.0 * Matrix3d::Identity()));
  const double g6[6] = {4.0, 9.0, 16.0, 0.0, 0.0, 0.0};
  EXPECT_TRUE(
    mf::metricSqrtFromTuple(g6, 6, true, 0, "array 'g'").isApprox(diag(2.0, 3.0, 4.0), 1e-15));
  EXPECT_EQ(mf::metricSqrtFromTuple(g6, 6, false, 0, "array 'A'"), diag(4.0, 9.0, 16.0));
  const double a9[9] = {2.0, 0.5, 0.0, 0.5, 3.0, 0.0, 0.0, 0.0, 1.0};
  const Matrix3d a = mf::metricSqrtFromTuple(a9, 9, false, 0, "array 'A'");
  EXPECT_EQ(a, mf::matrixFromRowMajor9(a9));
  const Matrix3d g = a * a;
  double g9[9];
  mf::matrixToRowMajor9(g, g9);
  EXPECT_TRUE(mf::metricSqrtFromTuple(g9, 9, true, 0, "array 'g'").isApprox(a, 1e-14));

  expectInputError([&] { mf::metricSqrtFromTuple(g6, 3, true, 5, "array 'v'"); },
                   {"array 'v' has 3 components"});
  const double nan6[6] = {1.0, 1.0, 1.0, std::nan(""), 0.0, 0.0};
  expectInputError([&] { mf::metricSqrtFromTuple(nan6, 6, true, 3, "array 'g'"); },
                   {"point 3: array 'g' has a non-finite value (1, 1, 1, nan, 0, 0)"});
  const double notSpd[6] = {1.0, -1.0, 1.0, 0.0, 0.0, 0.0};
  expectInputError([&] { mf::metricSqrtFromTuple(notSpd, 6, true, 8, "array 'g'"); },
                   {"point 8", "array 'g' (metric g)", "not positive definite"});
}

TEST(Metric, ArrayTupleWithoutFiniteInverseIsRefused)
{
  // Found by fuzzing (Testing/Fuzz/fuzzMetricArray): SPD in exact arithmetic, but A or A^-1 is
  // not finite in double precision: a subnormal size (I / h overflows), a huge one (det A
  // underflows, so A^-1 overflows), and an A or a g so small that det A underflows. All are
  // outside the scales [kMinMetricScale, kMaxMetricScale] that A may have.
  for (const double h : {3.4223896256749e-310, 3.44e161}) {
    expectInputError([&] { mf::metricSqrtFromTuple(&h, 1, true, 2, "array 'h'"); },
                     {"point 2: size field h = ", "gives A = I / h outside"});
  }
  const double tinyA[6] = {1e-110, 1e-110, 1e-110, 0.0, 0.0, 0.0};
  expectInputError([&] { mf::metricSqrtFromTuple(tinyA, 6, false, 4, "array 'A'"); },
                   {"point 4", "array 'A' (A = g^(1/2)) gives A eigenvalues from 1e-110"});
  const double tinyG[6] = {1e-250, 1e-250, 1e-250, 0.0, 0.0, 0.0};
  expectInputError([&] { mf::metricSqrtFromTuple(tinyG, 6, true, 6, "array 'g'"); },
                   {"point 6", "array 'g' (metric g) gives A eigenvalues from 1e-125"});
  // Scales inside the range are accepted.
  const double h = 1e20;
  EXPECT_EQ(mf::metricSqrtFromTuple(&h, 1, true, 0, "array 'h'"),
            Matrix3d(Matrix3d::Identity() / h));
}

TEST(MetricPreset, Constant)
{
  EXPECT_EQ(
    mf::presetMetricSqrt(mf::MetricPreset::Constant, 10.0, Vector3d(0.3, 0.9, 0.5), unitCube),
    Matrix3d(Matrix3d::Identity()));
  // k is irrelevant for the constant preset, even if invalid.
  EXPECT_NO_THROW(
    mf::presetMetricSqrt(mf::MetricPreset::Constant, -1.0, Vector3d(0.3, 0.9, 0.5), unitCube));
}

TEST(MetricPreset, Layers2DHandValues)
{
  const auto p = [](double k, double x, double y, double z) {
    return mf::presetMetricSqrt(mf::MetricPreset::Layers2D, k, Vector3d(x, y, z), unitCube);
  };
  // Bottom layer: identity whatever x, y.
  EXPECT_EQ(p(10.0, 0.7, 0.2, 0.1), diag(1, 1, 1));
  EXPECT_EQ(p(10.0, 0.0, 0.0, 1.0 / 3.0), diag(1, 1, 1));
  // Middle layer, h_10(z) = 27 z - 8: z = 0.5 -> 5.5; z = 0.4 -> 2.8.
  EXPECT_LT((p(10.0, 0.1, 0.9, 0.5) - diag(5.5, 1, 5.5)).norm(), 1e-14);
  EXPECT_LT((p(10.0, 0.1, 0.9, 0.4) - diag(2.8, 1, 2.8)).norm(), 1e-14);
  // k = 4: h_4(z) = 9 z - 2: z = 0.5 -> 2.5.
  EXPECT_LT((p(4.0, 0.5, 0.5, 0.5) - diag(2.5, 1, 2.5)).norm(), 1e-14);
  // Top layer: diag(k, 1, k), and continuity at z = 2/3.
  EXPECT_EQ(p(10.0, 0.5, 0.5, 0.9), diag(10, 1, 10));
  EXPECT_EQ(p(10.0, 0.5, 0.5, 2.0 / 3.0), diag(10, 1, 10));
  EXPECT_NEAR(p(10.0, 0.5, 0.5, 2.0 / 3.0 - 1e-12)(0, 0), 10.0, 1e-10);
  EXPECT_NEAR(p(10.0, 0.5, 0.5, 1.0 / 3.0 + 1e-12)(0, 0), 1.0, 1e-10);
  // Outside the box the outer layers continue.
  EXPECT_EQ(p(10.0, 0.5, 0.5, -0.5), diag(1, 1, 1));
  EXPECT_EQ(p(10.0, 0.5, 0.5, 1.5), diag(10, 1, 10));
}

TEST(MetricPreset, LayersIsotropicHandValues)
{
  const auto p = [](double k, double z) {
    return mf::presetMetricSqrt(
      mf::MetricPreset::LayersIsotropic, k, Vector3d(0.25, 0.75, z), unitCube);
  };
  EXPECT_EQ(p(10.0, 0.2), diag(1, 1, 1));
  EXPECT_LT((p(10.0, 0.5) - diag(5.5, 5.5, 5.5)).norm(), 1e-14);
  EXPECT_LT((p(4.0, 0.6) - diag(3.4, 3.4, 3.4)).norm(), 1e-14); // 9 * 0.6 - 2
  EXPECT_EQ(p(4.0, 0.95), diag(4, 4, 4));
}

TEST(MetricPreset, RadialHandValues)
{
  const auto p = [](double k, double x, double y, double z) {
    return mf::presetMetricSqrt(mf::MetricPreset::Radial, k, Vector3d(x, y, z), unitCube);
  };
  EXPECT_EQ(p(10.0, 0.5, 0.5, 0.5), diag(1, 1, 1));
  EXPECT_EQ(p(10.0, 0.6, 0.5, 0.45), diag(1, 1, 1)); // r = 0.1 < 1/6
  // r = max(0.25, 0, 0.2) = 0.25: h = 1 + 6 * 9 * (0.25 - 1/6) = 5.5.
  EXPECT_LT((p(10.0, 0.75, 0.5, 0.3) - diag(5.5, 5.5, 5.5)).norm(), 1e-13);
  // Same r from the other side and along another axis (infinity norm, point symmetry).
  EXPECT_LT((p(10.0, 0.5, 0.25, 0.6) - diag(5.5, 5.5, 5.5)).norm(), 1e-13);
  // k = 4, r = 0.3: h = 1 + 18 * (0.3 - 1/6) = 3.4.
  EXPECT_LT((p(4.0, 0.5, 0.5, 0.8) - diag(3.4, 3.4, 3.4)).norm(), 1e-13);
  EXPECT_EQ(p(10.0, 0.05, 0.5, 0.5), diag(10, 10, 10)); // r = 0.45
  EXPECT_EQ(p(10.0, 1.0, 1.0, 1.0), diag(10, 10, 10));  // corner
}

TEST(MetricPreset, NormalisedToTheBoundingBox)
{
  const Eigen::AlignedBox3d box(Vector3d(-1.0, 0.0, 10.0), Vector3d(3.0, 2.0, 16.0));
  // z = 13 is t = 0.5 of [10, 16].
  EXPECT_LT((mf::presetMetricSqrt(mf::MetricPreset::Layers2D, 10.0, Vector3d(0.0, 0.0, 13.0), box) -
             diag(5.5, 1, 5.5))
              .norm(),
            1e-13);
  // (2, 1, 13) normalises to (0.75, 0.5, 0.5): r = 0.25.
  EXPECT_LT((mf::presetMetricSqrt(mf::MetricPreset::Radial, 10.0, Vector3d(2.0, 1.0, 13.0), box) -
             diag(5.5, 5.5, 5.5))
              .norm(),
            1e-13);
}

TEST(MetricPreset, BadParameters)
{
  const Vector3d x(0.5, 0.5, 0.5);
  expectInputError([&] { mf::presetMetricSqrt(mf::MetricPreset::Layers2D, 0.0, x, unitCube); },
                   {"k = 0"});
  expectInputError([&] { mf::presetMetricSqrt(mf::MetricPreset::Radial, -3.0, x, unitCube); },
                   {"k = -3"});
  expectInputError(
    [&] { mf::presetMetricSqrt(mf::MetricPreset::LayersIsotropic, std::nan(""), x, unitCube); },
    {"k = nan"});
  const Eigen::AlignedBox3d flatZ(Vector3d(0, 0, 1), Vector3d(1, 1, 1));
  expectInputError([&] { mf::presetMetricSqrt(mf::MetricPreset::Layers2D, 10.0, x, flatZ); },
                   {"axis z"});
  const Eigen::AlignedBox3d flatX(Vector3d(0, 0, 0), Vector3d(0, 1, 1));
  expectInputError([&] { mf::presetMetricSqrt(mf::MetricPreset::Radial, 10.0, x, flatX); },
                   {"axis x"});
  // The layers only need a z extent.
  EXPECT_NO_THROW(mf::presetMetricSqrt(mf::MetricPreset::Layers2D, 10.0, x, flatX));
}

TEST(MetricPreset, Names)
{
  for (auto p : {mf::MetricPreset::Constant,
                 mf::MetricPreset::Layers2D,
                 mf::MetricPreset::LayersIsotropic,
                 mf::MetricPreset::Radial}) {
    EXPECT_EQ(mf::metricPresetFromName(mf::metricPresetName(p)), p);
  }
  EXPECT_EQ(std::string(mf::metricPresetName(mf::MetricPreset::LayersIsotropic)), "layers-iso");
  expectInputError([] { mf::metricPresetFromName("spherical"); }, {"spherical"});
}
} // namespace
