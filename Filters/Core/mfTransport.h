#ifndef mfTransport_h
#define mfTransport_h
// Parallel transport of frames along straight segments (MATH.md section 3): the rotation
// coefficient R_qp with R(p) = R_qp R(q) for frames that are parallel along q -> p, where
// dR/dt = [W(x(t))^T x'(t)]_x R.
//
// Step rule (trapezoid + Rodrigues, second order in the step length):
//   R_ab = exp([ 1/2 (W_a + W_b)^T (b - a) ]_x).
// Recursive midpoint subdivision: with m = (a + b) / 2 the step is accepted when
//   ||R_ab - R_mb R_am||_F^2 < eps |b - a|^2
// and then the composite R_mb R_am is returned (it is the more accurate of the two). Otherwise
// both halves are refined and composed the same way. The LATER piece always multiplies on the
// LEFT (R_ab = R_mb R_am); the thesis's R_am R_mb is inconsistent (its error does not vanish under
// refinement). The error behaves like C sqrt(eps) (the test is on a squared norm).
//
// Units: W has units 1/length, so eps has units 1/length^2; it is not scale invariant. For a
// domain of unit size eps = 1e-6 gives errors of about 1e-4 per unit of path length on the
// thesis's metrics, below the O(h) discretisation error of any practical mesh.
//
// The core routine transportStraight() is generic over the W evaluator (any callable
// Eigen::Matrix3d(const Eigen::Vector3d&)), so that it can be tested with analytic connections;
// MeshTransporter applies it piecewise along the exact walk through a tet mesh.
#include "mfConnection.h"
#include "mfPiecewiseConstant.h"
#include "mfRotation.h"
#include "mfSegmentWalk.h"
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace mf {
/// One trapezoid step a -> b given W at both ends: exp([1/2 (Wa + Wb)^T (b - a)]_x).
inline Eigen::Matrix3d trapezoidStep(const Eigen::Matrix3d& Wa,
                                     const Eigen::Matrix3d& Wb,
                                     const Eigen::Vector3d& d)
{
  return rotationExp(0.5 * ((Wa + Wb).transpose() * d));
}

/// Default acceptance tolerance (see the units note above).
constexpr double kDefaultTransportEpsilon = 1e-6;
/// Default cap on the subdivision depth: 2^16 sub-steps of one straight piece. A smooth W on a
/// unit-size domain needs depth 5-10 even at eps = 1e-12; reaching the cap means W is rough or
/// eps is far too small for the scale, and is reported (TransportStats::depthCapHits).
constexpr int kDefaultTransportMaxDepth = 16;

struct TransportSettings
{
  double epsilon = kDefaultTransportEpsilon;
  int maxDepth = kDefaultTransportMaxDepth;
};

/// Counters of one or more transports (add them up with +=).
struct TransportStats
{
  long long evaluations = 0;  ///< W evaluations
  long long steps = 0;        ///< accepted sub-steps
  long long depthCapHits = 0; ///< sub-steps accepted at maxDepth without meeting eps
  long long nonFinite = 0;    ///< transports whose W or rotation was not finite
  int deepest = 0;            ///< deepest subdivision level reached

  TransportStats& operator+=(const TransportStats& o)
  {
    evaluations += o.evaluations;
    steps += o.steps;
    depthCapHits += o.depthCapHits;
    nonFinite += o.nonFinite;
    deepest = deepest > o.deepest ? deepest : o.deepest;
    return *this;
  }
};

namespace detail {
template<class WFunction>
Eigen::Matrix3d refineStep(const WFunction& W,
                           const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b,
                           const Eigen::Matrix3d& Wa,
                           const Eigen::Matrix3d& Wb,
                           const Eigen::Matrix3d& Rab,
                           double epsilon,
                           int depth,
                           int maxDepth,
                           TransportStats& stats)
{
  // 0.5 * (a + b) rather than a + 0.5 (b - a): symmetric in a and b, so that the reverse
  // transport evaluates W at bit-identical points and R_pq = R_qp^T holds to round-off.
  const Eigen::Vector3d m = 0.5 * (a + b);
  const Eigen::Matrix3d Wm = W(m);
  ++stats.evaluations;
  const Eigen::Matrix3d Ram = trapezoidStep(Wa, Wm, m - a);
  const Eigen::Matrix3d Rmb = trapezoidStep(Wm, Wb, b - m);
  const Eigen::Matrix3d composite = Rmb * Ram;
  const double err2 = (Rab - composite).squaredNorm();
  const int level = depth + 1;
  if (level > stats.deepest) {
    stats.deepest = level;
  }
  if (!std::isfinite(err2)) {
    // NaN never passes the test; refining it would only burn 2^maxDepth evaluations.
    ++stats.nonFinite;
    ++stats.steps;
    return composite;
  }
  if (err2 < epsilon * (b - a).squaredNorm()) {
    ++stats.steps;
    return composite;
  }
  if (level >= maxDepth) {
    ++stats.depthCapHits;
    ++stats.steps;
    return composite;
  }
  // Evaluate the earlier half first (only matters for the order of W calls), compose later on
  // the left.
  const Eigen::Matrix3d first = refineStep(W, a, m, Wa, Wm, Ram, epsilon, level, maxDepth, stats);
  const Eigen::Matrix3d second = refineStep(W, m, b, Wm, Wb, Rmb, epsilon, level, maxDepth, stats);
  return second * first;
}
} // namespace detail

/// R_ab along the straight segment a -> b with W given by the callable W(x) (adaptive trapezoid
/// with midpoint subdivision, see above). W must be defined on the closed segment. Returns the
/// identity for a = b. A non-finite W makes the result non-finite and counts in
/// stats->nonFinite; check it (or std::isfinite on the result) before using the result.
template<class WFunction>
Eigen::Matrix3d transportStraight(const WFunction& W,
                                  const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b,
                                  const TransportSettings& settings = TransportSettings(),
                                  TransportStats* stats = nullptr)
{
  TransportStats local;
  TransportStats& s = stats ? *stats : local;
  if (a == b) {
    return Eigen::Matrix3d::Identity();
  }
  const Eigen::Matrix3d Wa = W(a);
  const Eigen::Matrix3d Wb = W(b);
  s.evaluations += 2;
  return transportStraight(W, a, b, Wa, Wb, settings, &s);
}

/// The same with W already evaluated at both ends (lets callers reuse end values).
template<class WFunction>
Eigen::Matrix3d transportStraight(const WFunction& W,
                                  const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b,
                                  const Eigen::Matrix3d& Wa,
                                  const Eigen::Matrix3d& Wb,
                                  const TransportSettings& settings,
                                  TransportStats* stats)
{
  TransportStats local;
  TransportStats& s = stats ? *stats : local;
  if (a == b) {
    return Eigen::Matrix3d::Identity();
  }
  const Eigen::Matrix3d Rab = trapezoidStep(Wa, Wb, b - a);
  const int maxDepth = settings.maxDepth < 1 ? 1 : settings.maxDepth;
  return detail::refineStep(W, a, b, Wa, Wb, Rab, settings.epsilon, 0, maxDepth, s);
}

/// R along the polyline x[0] -> x[1] -> ... -> x[n-1]: the straight transports composed with the
/// later one on the left, R = R_(n-2,n-1) ... R_(0,1).
template<class WFunction, class PointList>
Eigen::Matrix3d transportPolyline(const WFunction& W,
                                  const PointList& x,
                                  const TransportSettings& settings = TransportSettings(),
                                  TransportStats* stats = nullptr)
{
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (std::size_t i = 1; i < x.size(); ++i) {
    R = transportStraight(W, x[i - 1], x[i], settings, stats) * R;
  }
  return R;
}

// ---- Transport through a tet mesh ---------------------------------------------------------

/// R_qp along the straight segment q -> p through a tet mesh.
struct SegmentTransport
{
  /// R_qp (R(p) = R_qp R(q)); the identity when !valid.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /// False when the closed segment is not entirely inside the domain (q or p outside, or the
  /// segment leaves a non-convex domain on the way; the transport is then undefined, MetricFields
  /// does not continue it through the void) or when W was not finite.
  bool valid = false;
  /// A tet whose closure contains p (from the walk), -1 if p is outside the domain. Pass it as the
  /// start hint of a segment that starts at p.
  int endTet = -1;
};

/// Transports frames along segments through a tet mesh with the W of a Connection. The segment
/// is cut into the exact walk's pieces (mfSegmentWalk.h); each piece is integrated with
/// transportStraight() using W of its own tet (W is smooth inside a tet but jumps across faces
/// for the thesis and constant-metric schemes, which is why pieces are never merged), and the
/// pieces are composed in order, the later on the left.
///
/// Tie rule for a piece that runs inside a face or along an edge shared by several tets: W is the
/// mean of W over all tets whose closure contains the piece (tetsContainingPiece()), summed in the
/// walk's geometric tet order (TetMesh::geometricallyPrecedes), so the result does not depend on
/// cell ids, bit for bit. For the recovered scheme W is continuous and the mean changes nothing;
/// for the others it is the symmetric choice between the one-sided limits.
///
/// The PiecewiseConstant scheme has no W to integrate: R is constant inside each tet, so the
/// transport is the ordered product of the rotations between consecutive tets of the walk
/// (mfPiecewiseConstant.h: across a face, or the path mean through an edge or vertex). The
/// sequence starts at findTet(q) and ends at findTet(p), the preferred tets of the end points,
/// because R(q) and R(p) are expressed in the metric of those tets (Connection::metricSqrt at the
/// voxel centre); a piece on a face or edge is in its walk tet (the preferred one, again by the
/// symbolic translation of mfTetMesh.h), which makes the result independent of cell ids and
/// R_pq = R_qp^T.
///
/// Holds a SegmentWalker and scratch buffers: use one object per thread. The mesh and the
/// connection must outlive it.
class MeshTransporter
{
public:
  MeshTransporter(const TetMesh& mesh,
                  const Connection& connection,
                  const TransportSettings& settings = TransportSettings());

  /// R_qp along q -> p. startHint: a tet whose closure probably contains q (see
  /// SegmentWalker::walk; it never changes the result). Adds to statistics(). Throws
  /// mf::InputError for non-finite q or p.
  SegmentTransport transport(const Eigen::Vector3d& q,
                             const Eigen::Vector3d& p,
                             int startHint = -1);

  /// The walk pieces of the last transport() call.
  const std::vector<WalkPiece>& lastPieces() const { return this->Pieces; }
  /// Accumulated counters of the subdivision (depthCapHits > 0 means eps was not met somewhere).
  const TransportStats& statistics() const { return this->Stats; }
  std::uint64_t tetsVisited() const { return this->Walker.tetsVisited(); }
  void resetStatistics()
  {
    this->Stats = TransportStats();
    this->Walker.resetStatistics();
  }
  const TransportSettings& settings() const { return this->Settings; }

private:
  const TetMesh* Mesh;
  const Connection* Conn;
  TransportSettings Settings;
  SegmentWalker Walker;
  std::vector<WalkPiece> Pieces;
  std::vector<int> PieceTets;
  TransportStats Stats;
  std::unique_ptr<PiecewiseConstantTransitions> Transitions; // PiecewiseConstant only

  void collectPieceTets(const WalkPiece& piece);
  SegmentTransport transportPiecewiseConstant(const Eigen::Vector3d& q, const Eigen::Vector3d& p);
};

/// Convenience for one segment (builds a transporter).
SegmentTransport transportSegment(const TetMesh& mesh,
                                  const Connection& connection,
                                  const Eigen::Vector3d& q,
                                  const Eigen::Vector3d& p,
                                  const TransportSettings& settings = TransportSettings());
} // namespace mf

#endif
