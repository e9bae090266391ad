#ifndef mfOrientationFilter_h
#define mfOrientationFilter_h
// Kernel-internal: the exact orientation sign with an inline floating-point filter in front of
// mf::orient3dSign, for the hot loops of point location and the segment walk (where the call
// into TetGen, the argument copies and the one-time-initialisation check cost more than the
// arithmetic itself).
//
// The determinant is evaluated exactly as in Shewchuk's orient3d (differences to d, then the 2x2
// minors, then the sum), and its sign is accepted when |det| exceeds his a-priori bound on the
// error of that evaluation, errboundA * permanent with errboundA = (7 + 56 eps) eps, eps = 2^-53
// (J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
// Predicates", 1997, section 4.3). Otherwise the adaptive exact predicate decides. The bound
// assumes separately rounded operations: no contraction into fused multiply-adds (GCC does not
// contract in ISO C++ mode, the project's -std=c++17; clang honours the pragma below) and no
// underflow (coordinates far from the denormal range).
#include "mfExpansion.h"
#include "mfPredicates.h"

#include <Eigen/Core>

#include <cmath>

#ifdef __clang__
#pragma STDC FP_CONTRACT OFF
#endif

namespace mf {
namespace detail {
constexpr double kHalfUlp = 1.1102230246251565e-16; // 2^-53
constexpr double kOrientErrorBound = (7.0 + 56.0 * kHalfUlp) * kHalfUlp;

/// Floating-point determinant in Shewchuk's order and its absolute error bound. Shewchuk's sign
/// convention (positive when d lies below the plane of a, b, c) is the opposite of MetricFields'.
inline double shewchukDeterminant(const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c,
                                  const Eigen::Vector3d& d,
                                  double& errorBound)
{
  const double adx = a.x() - d.x(), bdx = b.x() - d.x(), cdx = c.x() - d.x();
  const double ady = a.y() - d.y(), bdy = b.y() - d.y(), cdy = c.y() - d.y();
  const double adz = a.z() - d.z(), bdz = b.z() - d.z(), cdz = c.z() - d.z();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                           (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                           (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  errorBound = kOrientErrorBound * permanent;
  return det;
}
} // namespace detail

namespace detail {
// x = a - b, a + b, a * b, and whether it is exact (the rounding error of Two-Diff, Two-Sum,
// Two-Product is zero).
inline double exactDiff(double a, double b, bool& exact)
{
  double x, e;
  expansion::twoDiff(a, b, x, e);
  exact = exact && e == 0.0;
  return x;
}
inline double exactSum(double a, double b, bool& exact)
{
  double x, e;
  expansion::twoSum(a, b, x, e);
  exact = exact && e == 0.0;
  return x;
}
inline double exactProduct(double a, double b, bool& exact)
{
  double x, e;
  expansion::twoProduct(a, b, x, e);
  exact = exact && e == 0.0;
  return x;
}

// The same determinant when every operation is exact (lattice-like coordinates: small integers,
// halves, quarters): then the computed value is the exact one, zero included. Returns false when
// some operation rounded.
inline bool determinantIfExact(const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c,
                               const Eigen::Vector3d& d,
                               double& det)
{
  bool ok = true;
  const double adx = exactDiff(a.x(), d.x(), ok), bdx = exactDiff(b.x(), d.x(), ok);
  const double cdx = exactDiff(c.x(), d.x(), ok), ady = exactDiff(a.y(), d.y(), ok);
  const double bdy = exactDiff(b.y(), d.y(), ok), cdy = exactDiff(c.y(), d.y(), ok);
  const double adz = exactDiff(a.z(), d.z(), ok), bdz = exactDiff(b.z(), d.z(), ok);
  const double cdz = exactDiff(c.z(), d.z(), ok);
  const double m1 = exactDiff(exactProduct(bdx, cdy, ok), exactProduct(cdx, bdy, ok), ok);
  const double m2 = exactDiff(exactProduct(cdx, ady, ok), exactProduct(adx, cdy, ok), ok);
  const double m3 = exactDiff(exactProduct(adx, bdy, ok), exactProduct(bdx, ady, ok), ok);
  det = exactSum(exactSum(exactProduct(adz, m1, ok), exactProduct(bdz, m2, ok), ok),
                 exactProduct(cdz, m3, ok),
                 ok);
  return ok;
}
} // namespace detail

/// Exactly mf::orient3dSign(a, b, c, d); fast when the sign is clear (the error bound) or when
/// all the arithmetic happens to be exact (lattice coordinates, where zeros are common and the
/// adaptive predicate would have to work hardest).
inline int orient3dSignFiltered(const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c,
                                const Eigen::Vector3d& d)
{
  double bound;
  const double det = detail::shewchukDeterminant(a, b, c, d, bound);
  if (det > bound) {
    return -1;
  }
  if (-det > bound) {
    return 1;
  }
  double exactDet;
  if (detail::determinantIfExact(a, b, c, d, exactDet)) {
    return (exactDet < 0.0) - (exactDet > 0.0); // Shewchuk's sign, negated
  }
  return orient3dSign(a, b, c, d);
}

/// mf::orient3d(a, b, c, d) (MetricFields' sign) approximately, with a bound on its error:
/// |value - exact| <= errorBound.
inline double orient3dWithBound(const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c,
                                const Eigen::Vector3d& d,
                                double& errorBound)
{
  return -detail::shewchukDeterminant(a, b, c, d, errorBound);
}
/// Exact sign of (bx - ax)(cy - ay) - (by - ay)(cx - ax), the 2D orientation of (a, b, c):
/// Shewchuk's orient2d filter bound (3 + 16 eps) eps (|left| + |right|) first, then exact
/// expansion arithmetic (mfExpansion.h) on a fixed-size array.
inline int orient2dSign(double ax, double ay, double bx, double by, double cx, double cy)
{
  const double left = (bx - ax) * (cy - ay);
  const double right = (by - ay) * (cx - ax);
  const double det = left - right;
  const double bound =
    (3.0 + 16.0 * detail::kHalfUlp) * detail::kHalfUlp * (std::abs(left) + std::abs(right));
  if (det > bound) {
    return 1;
  }
  if (-det > bound) {
    return -1;
  }
  // Exact: each difference is hi + lo exactly, each product of two such pairs is a sum of four
  // exact Two-Products; accumulate all 16 terms into one non-overlapping expansion.
  double u[2], v[2], w[2], x[2];
  expansion::twoDiff(bx, ax, u[0], u[1]);
  expansion::twoDiff(cy, ay, v[0], v[1]);
  expansion::twoDiff(by, ay, w[0], w[1]);
  expansion::twoDiff(cx, ax, x[0], x[1]);
  double e[33];
  int n = 0;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      double p1, e1, p2, e2;
      expansion::twoProduct(u[i], v[j], p1, e1);
      n = expansion::grow(e, n, e1);
      n = expansion::grow(e, n, p1);
      expansion::twoProduct(w[i], x[j], p2, e2);
      n = expansion::grow(e, n, -e2);
      n = expansion::grow(e, n, -p2);
    }
  }
  return expansion::sign(e, n);
}
} // namespace mf

#endif
