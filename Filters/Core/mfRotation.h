#ifndef mfRotation_h
#define mfRotation_h
// Rotations as quaternions and matrices: the one set of conversions, exponentials, means and
// random draws that the transport, the SH frames, the optimiser and the singularity extraction
// share, so that they agree on one convention.
//
// Quaternions are Eigen::Quaterniond, i.e. (w, x, y, z), Hamilton product, active rotation
// (R01 = 2(xy - wz), ...); q and -q are the same rotation. The small ones are inline: they sit in
// the projection's Newton loop and the singularity loops.
#include "mfRandom.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace mf {
/// q / |q| (no test for zero: callers pass nonzero quaternions).
inline Eigen::Quaterniond normalizedQuaternion(const Eigen::Quaterniond& q)
{
  const double n = std::sqrt(q.coeffs().squaredNorm());
  return Eigen::Quaterniond(q.coeffs() / n);
}

/// q with w >= 0 (q and -q are the same rotation and give the same D).
inline Eigen::Quaterniond canonicalQuaternion(const Eigen::Quaterniond& q)
{
  return q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q;
}

/// Rotation matrix of a quaternion; q need not be normalised (the factor 2/|q|^2 absorbs it).
inline Eigen::Matrix3d rotationMatrix(const Eigen::Quaterniond& q)
{
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double s = 2 / (w * w + x * x + y * y + z * z);
  Eigen::Matrix3d R;
  R(0, 0) = 1 - s * (y * y + z * z);
  R(0, 1) = s * (x * y - w * z);
  R(0, 2) = s * (x * z + w * y);
  R(1, 0) = s * (x * y + w * z);
  R(1, 1) = 1 - s * (x * x + z * z);
  R(1, 2) = s * (y * z - w * x);
  R(2, 0) = s * (x * z - w * y);
  R(2, 1) = s * (y * z + w * x);
  R(2, 2) = 1 - s * (x * x + y * y);
  return R;
}

/// Shepperd's method: branches on the largest of trace, R00, R11, R22, so it keeps full accuracy
/// for every rotation (including 180-degree turns). Returns a unit quaternion with w >= 0.
/// R should be a rotation; for a slightly non-orthogonal input the result is normalised.
Eigen::Quaterniond quaternionFromMatrix(const Eigen::Matrix3d& R);

/// exp of a rotation vector: rotation by |w| radians about w / |w| (identity for w = 0).
inline Eigen::Quaterniond quaternionExp(const Eigen::Vector3d& w)
{
  const double theta2 = w.squaredNorm();
  double c, k; // q = (cos(theta/2), k w) with k = sin(theta/2)/theta
  if (theta2 < 0.01) {
    // Taylor series in x = theta^2/4 up to x^4: for theta < 0.1 the truncation error
    // (x^5/10! resp. x^5/11!) is below 1e-19, and Newton's late steps are all this small, so
    // most steps need no sin/cos.
    const double x = 0.25 * theta2;
    c = 1 - x / 2 * (1 - x / 12 * (1 - x / 30 * (1 - x / 56)));
    k = 0.5 * (1 - x / 6 * (1 - x / 20 * (1 - x / 42 * (1 - x / 72))));
  } else {
    const double theta = std::sqrt(theta2);
    c = std::cos(0.5 * theta);
    k = std::sin(0.5 * theta) / theta;
  }
  return Eigen::Quaterniond(c, k * w.x(), k * w.y(), k * w.z());
}

/// exp([w]_x) as a matrix: the rotation by the angle |w| about w / |w| (Rodrigues' formula; a
/// Taylor series below |w| = 1e-3 where the closed form loses digits to cancellation).
Eigen::Matrix3d rotationExp(const Eigen::Vector3d& w);

/// Rotation angle in [0, pi] of a (not necessarily unit) quaternion, accurate for small angles.
inline double rotationAngle(const Eigen::Quaterniond& q)
{
  // atan2 of |vector| and |w| instead of acos(w): accurate near 0 and pi.
  return 2 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

/// The storage encoding of rotation coefficients: unit quaternion (w, x, y, z) of a rotation
/// matrix with w >= 0 (unique up to the w = 0 half-turns), and its inverse; the round trip is
/// exact to a few ulps. It is Eigen's conversion (Shoemake), not quaternionFromMatrix(): the two
/// give the same rotation to 4.4e-16 but differ in the last bit for about a quarter of all
/// rotations (trace summation order, branch ties), and the stored coefficients must not change.
Eigen::Vector4d quaternionFromRotation(const Eigen::Matrix3d& R);
Eigen::Matrix3d rotationFromQuaternion(const Eigen::Vector4d& q);

/// The chordal mean of unit quaternions (signs aligned to the first, normalised sum).
Eigen::Quaterniond quaternionMean(const Eigen::Quaterniond* q, int n);
/// The half rotation sqrt(R(q)) (same axis, half the angle in [0, pi]).
Eigen::Quaterniond quaternionSqrt(const Eigen::Quaterniond& q);

/// A uniformly random rotation (Shoemake's subgroup algorithm; three draws of rng), w >= 0.
Eigen::Quaterniond randomRotation(SplitMix& rng);
} // namespace mf

#endif
