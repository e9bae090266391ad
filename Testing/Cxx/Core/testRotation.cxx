// Tests of mfRotation: the quaternion/matrix conversions (including the half turns where trace
// formulas fail), the exponentials against Rodrigues' formula, the storage encoding's round trip,
// and the square root and mean used by the optimiser's restriction and prolongation.
#include "mfRotation.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

double rotationDistance(const Matrix3d& a, const Matrix3d& b)
{
  return (a - b).norm();
}

Matrix3d rodrigues(const Vector3d& w)
{
  const double t = w.norm();
  return t == 0 ? Matrix3d::Identity().eval() : Eigen::AngleAxisd(t, w / t).toRotationMatrix();
}

Quaterniond randomQuaternion(std::mt19937& rng)
{
  std::normal_distribution<double> n(0, 1);
  return Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

TEST(Rotation, QuaternionMatrixRoundTrip)
{
  std::mt19937 rng(1);
  std::vector<Eigen::Quaterniond> qs;
  for (int i = 0; i < 500; ++i)
    qs.push_back(randomQuaternion(rng));
  // 180-degree turns (w = 0) and turns close to them: the cases where acos/trace formulas fail.
  qs.emplace_back(0, 1, 0, 0);
  qs.emplace_back(0, 0, 1, 0);
  qs.emplace_back(0, 0, 0, 1);
  qs.emplace_back(0, 0.6, 0, 0.8);
  qs.emplace_back(1e-9, 0.6, -0.8, 0);
  qs.emplace_back(1, 0, 0, 0);
  for (auto q : qs) {
    q.normalize();
    const Eigen::Matrix3d R = mf::rotationMatrix(q);
    EXPECT_LT((R - q.toRotationMatrix()).norm(), 4e-15);
    const Eigen::Quaterniond p = mf::quaternionFromMatrix(R);
    EXPECT_GE(p.w(), 0);
    EXPECT_NEAR(p.norm(), 1, 1e-15);
    const double d = std::min((p.coeffs() - q.coeffs()).norm(), (p.coeffs() + q.coeffs()).norm());
    EXPECT_LT(d, 1e-15) << q.coeffs().transpose();
  }
  // A non-unit quaternion gives the same rotation.
  const Eigen::Quaterniond q = randomQuaternion(rng);
  EXPECT_LT((mf::rotationMatrix(Eigen::Quaterniond(3 * q.coeffs())) - mf::rotationMatrix(q)).norm(),
            1e-15);
}

TEST(Rotation, QuaternionExpAndAngle)
{
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d w(u(rng), u(rng), u(rng));
    if (i % 4 == 0)
      w *= 1e-5; // the Taylor branch
    if (i % 4 == 1)
      w *= 1e-9;
    const Eigen::Quaterniond q = mf::quaternionExp(w);
    EXPECT_NEAR(q.norm(), 1, 1e-15);
    EXPECT_LT((mf::rotationMatrix(q) - rodrigues(w)).norm(), 2e-15);
    if (w.norm() <= kPi) {
      EXPECT_NEAR(mf::rotationAngle(q), w.norm(), 2e-15 * std::max(1.0, w.norm()));
    }
  }
  EXPECT_EQ(mf::rotationAngle(mf::quaternionExp(Eigen::Vector3d::Zero())), 0);
  EXPECT_NEAR(mf::rotationAngle(Eigen::Quaterniond(0, 0, 1, 0)), kPi, 1e-15);
}

TEST(Rotation, RotationExpIsRodrigues)
{
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double scale = std::pow(10.0, -8 + 0.05 * i); // from 1e-8 to 1e2 radians
    const Vector3d w = scale * Vector3d(n(rng), n(rng), n(rng));
    const Matrix3d R = mf::rotationExp(w);
    const Matrix3d ref = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    EXPECT_LT(rotationDistance(R, ref), 4e-15 * (1.0 + w.norm())) << "w = " << w.transpose();
    EXPECT_LT((R.transpose() * R - Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    // exp(-w) is the transpose, exactly: this is what makes R_pq = R_qp^T hold to round-off.
    EXPECT_EQ(mf::rotationExp(-w), R.transpose());
  }
  EXPECT_EQ(mf::rotationExp(Vector3d::Zero()), Matrix3d::Identity());
  // Around the series threshold |w| = 1e-3 both branches agree to round-off.
  const Vector3d axis = Vector3d(1, 2, -2) / 3.0;
  for (double t : {1e-3 * (1 - 1e-12), 1e-3 * (1 + 1e-12)}) {
    EXPECT_LT(
      rotationDistance(mf::rotationExp(t * axis), Eigen::AngleAxisd(t, axis).toRotationMatrix()),
      3e-16);
  }
}

TEST(Rotation, QuaternionRoundTrip)
{
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Vector3d w = 3.0 * Vector3d(n(rng), n(rng), n(rng));
    const Matrix3d R = mf::rotationExp(w);
    const Eigen::Vector4d q = mf::quaternionFromRotation(R);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_GE(q[0], 0.0);
    EXPECT_LT(rotationDistance(mf::rotationFromQuaternion(q), R), 2e-15);
    // (w, x, y, z) = (cos(t/2), sin(t/2) axis): the vector part is along the rotation axis.
    const double t = w.norm();
    if (std::abs(std::fmod(t, 2 * M_PI) - M_PI) > 1e-3) {
      const Vector3d v = q.tail<3>();
      EXPECT_LT(v.cross(w).norm(), 1e-12 * w.norm());
    }
  }
}

TEST(Rotation, QuaternionHelpers)
{
  std::mt19937 rng(7);
  std::normal_distribution<double> N(0, 1);
  for (int t = 0; t < 100; ++t) {
    const Quaterniond q = Quaterniond(N(rng), N(rng), N(rng), N(rng)).normalized();
    const Quaterniond s = mf::quaternionSqrt(q);
    EXPECT_LT(mf::rotationAngle((s * s).conjugate() * q), 1e-12);
    EXPECT_NEAR(mf::rotationAngle(s), 0.5 * mf::rotationAngle(q), 1e-12);
    // The mean of q and -q (the same rotation) is q; of a rotation and its square, close to the
    // 1.5-power for small angles.
    const Quaterniond pair[2] = {q, Quaterniond(-q.coeffs())};
    EXPECT_LT(mf::rotationAngle(mf::quaternionMean(pair, 2).conjugate() * q), 1e-12);
  }
}
} // namespace
