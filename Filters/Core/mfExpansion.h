#ifndef mfExpansion_h
#define mfExpansion_h
// Exact floating-point expansion arithmetic (J. R. Shewchuk, "Adaptive Precision Floating-Point
// Arithmetic and Fast Robust Geometric Predicates", 1997): the exact fallback of the predicates
// that a floating-point filter cannot decide (mfOrientationFilter.h's orient2d, the segment walk's
// comparison of line-plane crossings). Kernel-internal.
//
// An expansion is a sum of doubles stored in increasing magnitude, non-overlapping, without
// zeros; its value is exact and its sign is the sign of its last (largest) component. All of it
// relies on every + - * being rounded separately (no contraction into fused multiply-adds: GCC
// does not contract in ISO C++ mode, the project's -std=c++17; clang honours the pragma below) and
// on no overflow or underflow.
#include <cmath>
#include <vector>

#ifdef __clang__
#pragma STDC FP_CONTRACT OFF
#endif

namespace mf {
namespace expansion {
/// s + e = a + b exactly (Two-Sum; e is the rounding error of s).
inline void twoSum(double a, double b, double& s, double& e)
{
  s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  e = (a - av) + (b - bv);
}

/// d + e = a - b exactly (Two-Diff).
inline void twoDiff(double a, double b, double& d, double& e)
{
  d = a - b;
  const double bv = a - d;
  const double av = d + bv;
  e = (a - av) + (bv - b);
}

/// p + e = a * b exactly (Two-Product through a fused multiply-add).
inline void twoProduct(double a, double b, double& p, double& e)
{
  p = a * b;
  e = std::fma(a, b, -p);
}

/// Grow-Expansion with zero elimination, in place: e[0 .. n) + b. Returns the new length, at most
/// n + 1 (e must have room for it).
inline int grow(double* e, int n, double b)
{
  double q = b;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    double s, err;
    twoSum(q, e[i], s, err);
    if (err != 0.0) {
      e[m++] = err;
    }
    q = s;
  }
  if (q != 0.0) {
    e[m++] = q;
  }
  return m;
}

/// Sign of the expansion e[0 .. n): of its largest component, 0 for the empty one.
inline int sign(const double* e, int n)
{
  return n == 0 ? 0 : (e[n - 1] > 0.0 ? 1 : -1);
}

// ---- expansions of any length (products of several differences) ------------------------------
using Expansion = std::vector<double>;

/// e += b.
inline void grow(Expansion& e, double b)
{
  if (b == 0.0) {
    return;
  }
  const int n = static_cast<int>(e.size());
  e.push_back(0.0);
  e.resize(static_cast<std::size_t>(grow(e.data(), n, b)));
}

inline Expansion sum(const Expansion& a, const Expansion& b)
{
  Expansion r = a;
  for (double c : b) {
    grow(r, c);
  }
  return r;
}

inline Expansion negate(Expansion a)
{
  for (double& c : a) {
    c = -c;
  }
  return a;
}

inline Expansion product(const Expansion& a, const Expansion& b)
{
  Expansion r;
  for (double x : a) {
    for (double y : b) {
      double hi, lo;
      twoProduct(x, y, hi, lo);
      grow(r, lo);
      grow(r, hi);
    }
  }
  return r;
}

/// a - b exactly.
inline Expansion difference(double a, double b)
{
  Expansion r;
  grow(r, a);
  grow(r, -b);
  return r;
}

inline int sign(const Expansion& e)
{
  return sign(e.data(), static_cast<int>(e.size()));
}
} // namespace expansion
} // namespace mf

#endif
