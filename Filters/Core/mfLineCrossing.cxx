#include "mfLineCrossing.h"

#include "mfError.h"
#include "mfOrientationFilter.h"

#include <algorithm>
#include <cmath>

namespace mf {
using namespace expansion;

namespace {
// A certified enclosure [lo, hi] of the parameter from floating-point determinants and their
// error bounds (mfOrientationFilter.h), widened by a relative 1e-12 for the rounding of the few
// operations here. False when the sign of alpha - beta is not certain.
bool enclose(const ExactParameter& A, double& lo, double& hi)
{
  if (A.kind != ExactParameter::Plane) {
    lo = hi = A.kind == ExactParameter::One ? 1.0 : 0.0;
    return true;
  }
  double ea, eb;
  const double a = orient3dWithBound(*A.plane[0], *A.plane[1], *A.plane[2], *A.q, ea);
  const double b = orient3dWithBound(*A.plane[0], *A.plane[1], *A.plane[2], *A.p, eb);
  const double D = a - b;
  const double eD = (ea + eb) * (1.0 + 1e-12) + std::abs(D) * 4.5e-16 + 1e-300;
  if (!(std::abs(D) > eD)) {
    return false;
  }
  const double en = ea * (1.0 + 1e-12) + std::abs(a) * 4.5e-16 + 1e-300;
  const double r[4] = {
    (a - en) / (D - eD), (a - en) / (D + eD), (a + en) / (D - eD), (a + en) / (D + eD)};
  lo = std::min(std::min(r[0], r[1]), std::min(r[2], r[3]));
  hi = std::max(std::max(r[0], r[1]), std::max(r[2], r[3]));
  lo -= std::abs(lo) * 1e-12 + 1e-300;
  hi += std::abs(hi) * 1e-12 + 1e-300;
  return std::isfinite(lo) && std::isfinite(hi);
}
} // namespace

Expansion orient3dExact(const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d)
{
  Expansion u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = difference(b[i], a[i]);
    v[i] = difference(c[i], a[i]);
    w[i] = difference(d[i], a[i]);
  }
  Expansion det;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const int k = (i + 2) % 3;
    const Expansion cross = sum(product(u[j], v[k]), negate(product(u[k], v[j])));
    det = sum(det, product(cross, w[i]));
  }
  return det;
}

int compareParameters(const ExactParameter& A, const ExactParameter& B)
{
  using K = ExactParameter;
  {
    double la, ha, lb, hb;
    if (enclose(A, la, ha) && enclose(B, lb, hb)) {
      if (ha < lb) {
        return -1;
      }
      if (la > hb) {
        return 1;
      }
    }
  }
  if (A.kind != K::Plane && B.kind != K::Plane) {
    return (A.kind == K::One) - (B.kind == K::One);
  }
  if (B.kind != K::Plane) {
    // t - 0 = alpha / D;  t - 1 = beta / D
    A.ensure();
    const Expansion& num = B.kind == K::Zero ? A.alpha : A.beta;
    return sign(num) * sign(A.denominator);
  }
  if (A.kind != K::Plane) {
    return -compareParameters(B, A);
  }
  A.ensure();
  B.ensure();
  // tA - tB = (alphaB betaA - alphaA betaB) / (DA DB)
  const Expansion num = sum(product(B.alpha, A.beta), negate(product(A.alpha, B.beta)));
  return sign(num) * sign(A.denominator) * sign(B.denominator);
}

int compareLinePlaneCrossings(const Eigen::Vector3d& q,
                              const Eigen::Vector3d& p,
                              const Eigen::Vector3d* planeA,
                              const Eigen::Vector3d* planeB)
{
  const ExactParameter A = planeParameter(planeA[0], planeA[1], planeA[2], q, p);
  const ExactParameter B = planeParameter(planeB[0], planeB[1], planeB[2], q, p);
  A.ensure();
  B.ensure();
  if (sign(A.denominator) == 0 || sign(B.denominator) == 0) {
    throw InputError("compareLinePlaneCrossings: the line q -> p does not cross one of the planes "
                     "transversally (it is parallel to it, or q == p)");
  }
  return compareParameters(A, B);
}
} // namespace mf
