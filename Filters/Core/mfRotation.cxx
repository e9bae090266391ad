#include "mfRotation.h"

namespace mf {
Eigen::Quaterniond quaternionFromMatrix(const Eigen::Matrix3d& R)
{
  // Shepperd (1978): of 4w^2 = 1 + tr, 4x^2 = 1 + R00 - R11 - R22, ... take the largest, so the
  // divisor is at least 1/2 and no cancellation loses digits.
  const double tr = R(0, 0) + R(1, 1) + R(2, 2);
  double w, x, y, z;
  if (tr >= R(0, 0) && tr >= R(1, 1) && tr >= R(2, 2)) {
    w = 0.5 * std::sqrt(1 + tr);
    const double f = 0.25 / w;
    x = (R(2, 1) - R(1, 2)) * f;
    y = (R(0, 2) - R(2, 0)) * f;
    z = (R(1, 0) - R(0, 1)) * f;
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    x = 0.5 * std::sqrt(1 + R(0, 0) - R(1, 1) - R(2, 2));
    const double f = 0.25 / x;
    w = (R(2, 1) - R(1, 2)) * f;
    y = (R(0, 1) + R(1, 0)) * f;
    z = (R(0, 2) + R(2, 0)) * f;
  } else if (R(1, 1) >= R(2, 2)) {
    y = 0.5 * std::sqrt(1 - R(0, 0) + R(1, 1) - R(2, 2));
    const double f = 0.25 / y;
    w = (R(0, 2) - R(2, 0)) * f;
    x = (R(0, 1) + R(1, 0)) * f;
    z = (R(1, 2) + R(2, 1)) * f;
  } else {
    z = 0.5 * std::sqrt(1 - R(0, 0) - R(1, 1) + R(2, 2));
    const double f = 0.25 / z;
    w = (R(1, 0) - R(0, 1)) * f;
    x = (R(0, 2) + R(2, 0)) * f;
    y = (R(1, 2) + R(2, 1)) * f;
  }
  return canonicalQuaternion(normalizedQuaternion(Eigen::Quaterniond(w, x, y, z)));
}

Eigen::Matrix3d rotationExp(const Eigen::Vector3d& w)
{
  // exp([w]_x) = I + s [w]_x + c [w]_x^2 with s = sin(t)/t, c = (1 - cos(t))/t^2, t = |w|.
  // Below t = 1e-3 the truncated series is exact to ~t^6/5040 < 1e-21, while 1 - cos(t) would
  // already have lost six digits to cancellation.
  const double t2 = w.squaredNorm();
  double s, c;
  if (t2 < 1e-6) {
    s = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0);
    c = 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0);
  } else {
    const double t = std::sqrt(t2);
    s = std::sin(t) / t;
    c = (1.0 - std::cos(t)) / t2;
  }
  // [w]_x^2 = w w^T - |w|^2 I, written out to avoid forming the cross matrix twice.
  Eigen::Matrix3d R;
  const double x = w.x(), y = w.y(), z = w.z();
  R(0, 0) = 1.0 + c * (x * x - t2);
  R(1, 1) = 1.0 + c * (y * y - t2);
  R(2, 2) = 1.0 + c * (z * z - t2);
  R(0, 1) = c * x * y - s * z;
  R(1, 0) = c * x * y + s * z;
  R(0, 2) = c * x * z + s * y;
  R(2, 0) = c * x * z - s * y;
  R(1, 2) = c * y * z - s * x;
  R(2, 1) = c * y * z + s * x;
  return R;
}

Eigen::Vector4d quaternionFromRotation(const Eigen::Matrix3d& R)
{
  Eigen::Quaterniond q(R);
  q.normalize();
  Eigen::Vector4d v(q.w(), q.x(), q.y(), q.z());
  if (v[0] < 0.0) {
    v = -v;
  }
  return v;
}

Eigen::Matrix3d rotationFromQuaternion(const Eigen::Vector4d& v)
{
  return Eigen::Quaterniond(v[0], v[1], v[2], v[3]).normalized().toRotationMatrix();
}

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
} // namespace mf
