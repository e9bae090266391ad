#ifndef mfLineCrossing_h
#define mfLineCrossing_h
// The exact order of the points where the line of a segment q -> p crosses planes through mesh
// points: what the segment walk (mfSegmentWalk.h) must decide when it re-enters a non-convex
// domain. The crossing parameters are ratios of degree-3 polynomials of the coordinates, which no
// single orient3d compares; they are compared by certified floating-point enclosures first and by
// expansion arithmetic (mfExpansion.h) when those overlap.
#include "mfExpansion.h"

#include <Eigen/Core>

namespace mf {
/// Exact ((b - a) x (c - a)) . (d - a), the value whose sign mf::orient3d returns.
expansion::Expansion orient3dExact(const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& c,
                                   const Eigen::Vector3d& d);

/// A parameter value on the segment known exactly: 0, 1, or where the line crosses a plane
/// through three mesh points, t = alpha / (alpha - beta) with alpha = o(q), beta = o(p). The
/// expansions are computed on first use (most comparisons never need them). Holds pointers: the
/// points must outlive it.
struct ExactParameter
{
  enum Kind
  {
    Zero,
    One,
    Plane
  } kind = Zero;
  const Eigen::Vector3d* plane[3] = {nullptr, nullptr, nullptr};
  const Eigen::Vector3d* q = nullptr;
  const Eigen::Vector3d* p = nullptr;
  mutable bool computed = false;
  mutable expansion::Expansion alpha, beta, denominator; // denominator = alpha - beta, nonzero

  void ensure() const
  {
    if (computed) {
      return;
    }
    alpha = orient3dExact(*plane[0], *plane[1], *plane[2], *q);
    beta = orient3dExact(*plane[0], *plane[1], *plane[2], *p);
    denominator = expansion::sum(alpha, expansion::negate(beta));
    computed = true;
  }
};

inline ExactParameter planeParameter(const Eigen::Vector3d& a,
                                     const Eigen::Vector3d& b,
                                     const Eigen::Vector3d& c,
                                     const Eigen::Vector3d& q,
                                     const Eigen::Vector3d& p)
{
  ExactParameter r;
  r.kind = ExactParameter::Plane;
  r.plane[0] = &a;
  r.plane[1] = &b;
  r.plane[2] = &c;
  r.q = &q;
  r.p = &p;
  return r;
}

/// sign(tA - tB): the certified floating-point enclosures when they are disjoint, else exactly.
int compareParameters(const ExactParameter& A, const ExactParameter& B);

/// Exact sign of t_A - t_B where t_X is the parameter at which the line q + t (p - q) crosses the
/// plane through the points (X[0], X[1], X[2]). Both planes must be crossed transversally (not
/// parallel to the line); throws mf::InputError otherwise.
int compareLinePlaneCrossings(const Eigen::Vector3d& q,
                              const Eigen::Vector3d& p,
                              const Eigen::Vector3d* planeA,
                              const Eigen::Vector3d* planeB);
} // namespace mf

#endif
