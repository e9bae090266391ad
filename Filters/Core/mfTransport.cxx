#include "mfTransport.h"

#include <Eigen/Geometry>

namespace mf {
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
} // namespace mf
