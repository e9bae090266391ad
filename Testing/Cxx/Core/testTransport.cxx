// Tests of mfTransport: the step rule, the adaptive subdivision and its composition order, checked
// against exact oracles (flat metrics, where R_qp = Q(p)^T Q(q) for every path, and the thesis's
// layered metric, whose transports are rotations about y with closed-form angles).
#include "mfConnection.h"
#include "mfError.h"
#include "mfMedit.h"
#include "mfSegmentWalk.h"
#include "mfTestMeshes.h"
#include "mfTetMesh.h"
#include "mfTransport.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

double rotationDistance(const Matrix3d& a, const Matrix3d& b)
{
  return (a - b).norm();
}

// ---- Flat metrics: A = sqrt(J^T J) of a smooth map phi, R = Q^T with J = Q S ------------------

/// A map phi with its Jacobian J and the derivatives dJ/dx_m.
struct MapJet
{
  Matrix3d J;
  std::array<Matrix3d, 3> dJ;
};

/// The flat metric of a map: S = sqrt(J^T J), its exact derivatives, the polar rotation Q, and W
/// from the 9x9 connection system with the analytic curl of S.
struct FlatMetric
{
  std::function<MapJet(const Vector3d&)> jet;

  /// S, dS/dx_m (exact: S dS + dS S = d(J^T J), solved in S's eigenbasis) and Q = J S^-1.
  void evaluate(const Vector3d& x, Matrix3d& S, std::array<Matrix3d, 3>& dS, Matrix3d& Q) const
  {
    const MapJet j = jet(x);
    const Matrix3d M = j.J.transpose() * j.J;
    const Eigen::SelfAdjointEigenSolver<Matrix3d> es(M);
    const Vector3d sq = es.eigenvalues().cwiseSqrt();
    const Matrix3d V = es.eigenvectors();
    S = V * sq.asDiagonal() * V.transpose();
    Q = j.J * V * sq.cwiseInverse().asDiagonal() * V.transpose();
    for (int m = 0; m < 3; ++m) {
      const Matrix3d dM = j.dJ[m].transpose() * j.J + j.J.transpose() * j.dJ[m];
      Matrix3d X = V.transpose() * dM * V;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          X(r, c) /= sq[r] + sq[c];
      dS[m] = V * X * V.transpose();
    }
  }
  Matrix3d W(const Vector3d& x) const
  {
    Matrix3d S, Q;
    std::array<Matrix3d, 3> dS;
    evaluate(x, S, dS, Q);
    return mf::solveConnection(S, mf::curlFromDerivatives(dS));
  }
  Matrix3d Q(const Vector3d& x) const
  {
    Matrix3d S, Q;
    std::array<Matrix3d, 3> dS;
    evaluate(x, S, dS, Q);
    return Q;
  }
  Matrix3d S(const Vector3d& x) const
  {
    Matrix3d S, Q;
    std::array<Matrix3d, 3> dS;
    evaluate(x, S, dS, Q);
    return S;
  }
  /// The exact transport of a flat metric: R_qp = Q(p)^T Q(q).
  Matrix3d exact(const Vector3d& q, const Vector3d& p) const { return Q(p).transpose() * Q(q); }
};

/// phi(x) = P (x - c) / |x - c|^2, an inversion composed with the reflection P = diag(-1, 1, 1):
/// conformal and orientation preserving, S = I / |x - c|^2, Q = P (I - 2 n n^T).
FlatMetric moebiusMetric()
{
  FlatMetric f;
  f.jet = [](const Vector3d& x) {
    const Vector3d c(-0.9, -0.6, -0.8);
    const Matrix3d P = Vector3d(-1.0, 1.0, 1.0).asDiagonal();
    const Vector3d y = x - c;
    const double r2 = y.squaredNorm();
    MapJet j;
    // d/dx_k (y_i / r2) = delta_ik / r2 - 2 y_i y_k / r2^2
    j.J = P * (Matrix3d::Identity() / r2 - 2.0 * y * y.transpose() / (r2 * r2));
    for (int m = 0; m < 3; ++m) {
      Matrix3d d;
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
          const double dik = i == k ? 1.0 : 0.0, dim = i == m ? 1.0 : 0.0, dkm = k == m ? 1.0 : 0.0;
          d(i, k) = -2.0 * dik * y[m] / (r2 * r2) - 2.0 * (dim * y[k] + y[i] * dkm) / (r2 * r2) +
                    8.0 * y[i] * y[k] * y[m] / (r2 * r2 * r2);
        }
      j.dJ[m] = P * d;
    }
    return j;
  };
  return f;
}

/// A non-conformal map with a genuinely varying polar rotation:
/// phi = (x + 0.3 sin 2y, y + 0.2 z^2 + 0.1 x, z + 0.25 x y + 0.2 sin x); det J > 0 on [0, 1]^3.
FlatMetric shearMetric()
{
  FlatMetric f;
  f.jet = [](const Vector3d& p) {
    const double x = p.x(), y = p.y(), z = p.z();
    MapJet j;
    j.J << 1.0, 0.6 * std::cos(2 * y), 0.0, //
      0.1, 1.0, 0.4 * z,                    //
      0.25 * y + 0.2 * std::cos(x), 0.25 * x, 1.0;
    j.dJ[0] << 0, 0, 0, 0, 0, 0, -0.2 * std::sin(x), 0.25, 0;
    j.dJ[1] << 0, -1.2 * std::sin(2 * y), 0, 0, 0, 0, 0.25, 0, 0;
    j.dJ[2] << 0, 0, 0, 0, 0, 0.4, 0, 0, 0;
    return j;
  };
  return f;
}

mf::TransportSettings withEpsilon(double eps)
{
  mf::TransportSettings s;
  s.epsilon = eps;
  return s;
}

Vector3d randomPoint(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Vector3d(u(rng), u(rng), u(rng));
}

// ---- The step rule ----------------------------------------------------------------------------

TEST(Transport, ConstantWIsExactInOneStep)
{
  // With W constant, every w = W^T d points the same way: the step rule is exact, composites
  // agree with the single step and the first subdivision is accepted.
  Matrix3d W;
  W << 0.3, -1.2, 0.5, 2.0, 0.1, -0.7, -0.4, 0.9, 1.1;
  const Vector3d a(0.1, 0.2, 0.3), b(0.9, -0.4, 1.3);
  mf::TransportStats stats;
  const Matrix3d R =
    mf::transportStraight([&](const Vector3d&) { return W; }, a, b, withEpsilon(1e-14), &stats);
  EXPECT_LT(rotationDistance(R, mf::rotationExp(W.transpose() * (b - a))), 1e-14);
  EXPECT_EQ(stats.evaluations, 3);
  EXPECT_EQ(stats.steps, 1);
  EXPECT_EQ(stats.deepest, 1);
  EXPECT_EQ(stats.depthCapHits, 0);
  // a == b: identity, no evaluation.
  mf::TransportStats none;
  EXPECT_EQ(mf::transportStraight([&](const Vector3d&) { return W; }, a, a, {}, &none),
            Matrix3d::Identity());
  EXPECT_EQ(none.evaluations, 0);
}

TEST(Transport, AnalyticConnectionOfFlatMapsMatchesPolarRotation)
{
  // Sanity check of the oracle the later tests rely on: the W the 9x9 system gives for
  // A = sqrt(J^T J) is the connection of R = Q^T: dR R^T = [W^T dx]_x, i.e. for every direction
  // u, d_u(Q^T) Q = [W^T u]_x. Checked with a 4th-order central difference of Q.
  for (const FlatMetric& f : {moebiusMetric(), shearMetric()}) {
    std::mt19937 rng(3);
    for (int i = 0; i < 20; ++i) {
      const Vector3d x = randomPoint(rng);
      const Matrix3d W = f.W(x);
      for (int m = 0; m < 3; ++m) {
        const double h = 1e-3;
        const Vector3d e = Vector3d::Unit(m);
        const Matrix3d dQ =
          (-f.Q(x + 2 * h * e) + 8 * f.Q(x + h * e) - 8 * f.Q(x - h * e) + f.Q(x - 2 * h * e)) /
          (12 * h);
        const Matrix3d omega = dQ.transpose() * f.Q(x);
        EXPECT_LT((omega - mf::crossMatrix(W.row(m).transpose())).norm(), 1e-9);
      }
    }
  }
}

TEST(Transport, FlatMetricsMatchExactTransportWithinSqrtEps)
{
  // Error bound from the acceptance test: a step of length l is accepted when the difference
  // between one step and two half steps is below sqrt(eps) l; with a third-order local error the
  // composite's own error is a third of that difference, so the accumulated error over a path of
  // length L is about sqrt(eps) L / 3. The test allows sqrt(eps) L (threefold slack).
  for (const FlatMetric& f : {moebiusMetric(), shearMetric()}) {
    std::mt19937 rng(4);
    auto W = [&](const Vector3d& x) { return f.W(x); };
    for (double eps : {1e-4, 1e-6, 1e-8, 1e-10}) {
      for (int i = 0; i < 30; ++i) {
        const Vector3d q = randomPoint(rng), p = randomPoint(rng);
        mf::TransportStats stats;
        const Matrix3d R = mf::transportStraight(W, q, p, withEpsilon(eps), &stats);
        const double err = rotationDistance(R, f.exact(q, p));
        EXPECT_LT(err, std::sqrt(eps) * (p - q).norm()) << "eps " << eps;
        EXPECT_EQ(stats.depthCapHits, 0);
        EXPECT_LT((R.transpose() * R - Matrix3d::Identity()).norm(), 1e-13);
      }
    }
  }
}

TEST(Transport, ErrorScalesLikeSqrtEps)
{
  // Mean error over a fixed set of segments against eps over eight decades: the least-squares
  // slope of log(error) against log(eps) is 1/2 (MATH.md section 3).
  const FlatMetric f = moebiusMetric();
  auto W = [&](const Vector3d& x) { return f.W(x); };
  std::mt19937 rng(5);
  std::vector<std::pair<Vector3d, Vector3d>> segments;
  for (int i = 0; i < 40; ++i)
    segments.emplace_back(randomPoint(rng), randomPoint(rng));
  std::vector<double> le, lerr;
  for (int k = 0; k <= 16; ++k) {
    const double eps = std::pow(10.0, -4.0 - 0.5 * k);
    double sum = 0.0;
    for (const auto& s : segments)
      sum += rotationDistance(mf::transportStraight(W, s.first, s.second, withEpsilon(eps)),
                              f.exact(s.first, s.second));
    le.push_back(std::log(eps));
    lerr.push_back(std::log(sum / segments.size()));
  }
  const int n = static_cast<int>(le.size());
  double mx = 0, my = 0;
  for (int i = 0; i < n; ++i) {
    mx += le[i] / n;
    my += lerr[i] / n;
  }
  double sxy = 0, sxx = 0;
  for (int i = 0; i < n; ++i) {
    sxy += (le[i] - mx) * (lerr[i] - my);
    sxx += (le[i] - mx) * (le[i] - mx);
  }
  const double slope = sxy / sxx;
  EXPECT_NEAR(slope, 0.5, 0.1);
  // and the constant C in error ~ C sqrt(eps) stays within a narrow band (measured 0.107 to 0.130
  // for these segments; the bound above predicts at most 1/3 times the mean length, about 0.2)
  for (int i = 0; i < n; ++i) {
    const double C = std::exp(lerr[i] - 0.5 * le[i]);
    EXPECT_GT(C, 0.05);
    EXPECT_LT(C, 0.25);
  }
}

TEST(Transport, PathIndependenceAndHolonomyOfFlatMetrics)
{
  const double eps = 1e-10;
  for (const FlatMetric& f : {moebiusMetric(), shearMetric()}) {
    auto W = [&](const Vector3d& x) { return f.W(x); };
    std::mt19937 rng(6);
    for (int i = 0; i < 30; ++i) {
      const Vector3d q = randomPoint(rng), m = randomPoint(rng), p = randomPoint(rng);
      const Matrix3d direct = mf::transportStraight(W, q, p, withEpsilon(eps));
      const Matrix3d viaM =
        mf::transportPolyline(W, std::vector<Vector3d>{q, m, p}, withEpsilon(eps));
      const double length = (m - q).norm() + (p - m).norm() + (p - q).norm();
      EXPECT_LT(rotationDistance(direct, viaM), std::sqrt(eps) * length);
      // loop q -> m -> p -> q
      const Matrix3d loop =
        mf::transportPolyline(W, std::vector<Vector3d>{q, m, p, q}, withEpsilon(eps));
      EXPECT_LT(rotationDistance(loop, Matrix3d::Identity()), std::sqrt(eps) * length);
    }
  }
}

TEST(Transport, CompositionOrderMatters)
{
  // The same points, composed in the thesis's order R_01 R_12 (earlier on the left), do not
  // give the flat transport: a regression guard for the composition order itself.
  const FlatMetric f = shearMetric();
  auto W = [&](const Vector3d& x) { return f.W(x); };
  const Vector3d q(0.1, 0.1, 0.1), m(0.9, 0.2, 0.5), p(0.3, 0.9, 0.9);
  const Matrix3d Rqm = mf::transportStraight(W, q, m, withEpsilon(1e-12));
  const Matrix3d Rmp = mf::transportStraight(W, m, p, withEpsilon(1e-12));
  const Matrix3d exact = f.exact(q, p);
  EXPECT_LT(rotationDistance(Rmp * Rqm, exact), 1e-5);
  EXPECT_GT(rotationDistance(Rqm * Rmp, exact), 1e-2);
}

TEST(Transport, ReverseIsTranspose)
{
  const FlatMetric f = shearMetric();
  auto W = [&](const Vector3d& x) { return f.W(x); };
  std::mt19937 rng(7);
  for (double eps : {1e-4, 1e-8}) {
    for (int i = 0; i < 50; ++i) {
      const Vector3d q = randomPoint(rng), p = randomPoint(rng);
      mf::TransportStats sqp, spq;
      const Matrix3d Rqp = mf::transportStraight(W, q, p, withEpsilon(eps), &sqp);
      const Matrix3d Rpq = mf::transportStraight(W, p, q, withEpsilon(eps), &spq);
      EXPECT_LT(rotationDistance(Rpq, Rqp.transpose()), 1e-14);
      // the subdivision is mirror-symmetric: the same number of W evaluations either way
      EXPECT_EQ(sqp.evaluations, spq.evaluations);
    }
  }
}

// ---- The thesis's 2D-analogue metric (MATH.md sections 2, 3, 7) -------------------------------

struct Layers2D
{
  double k = 10.0;
  double h(double z) const
  {
    return z <= 1.0 / 3 ? 1.0 : z >= 2.0 / 3 ? k : 3 * z * (k - 1) - k + 2;
  }
  double dh(double z) const { return z <= 1.0 / 3 || z >= 2.0 / 3 ? 0.0 : 3 * (k - 1); }
  /// W from the 9x9 system with the analytic curl of A = diag(h, 1, h).
  Matrix3d W(const Vector3d& x) const
  {
    const Matrix3d A = Vector3d(h(x.z()), 1.0, h(x.z())).asDiagonal();
    std::array<Matrix3d, 3> dA = {Matrix3d::Zero(),
                                  Matrix3d::Zero(),
                                  Matrix3d(Vector3d(dh(x.z()), 0.0, dh(x.z())).asDiagonal())};
    return mf::solveConnection(A, mf::curlFromDerivatives(dA));
  }
};

Matrix3d rotationAboutY(double angle)
{
  return Eigen::AngleAxisd(angle, Vector3d::UnitY()).toRotationMatrix();
}

TEST(Transport, Layers2DRotatesAboutYByMinusHPrimeOverH)
{
  const Layers2D m;
  auto W = [&](const Vector3d& x) { return m.W(x); };
  const mf::TransportSettings s = withEpsilon(1e-10);
  for (double z : {0.2, 0.34, 0.5, 0.6, 0.66, 0.8}) {
    // along x: W^T e_x = (0, -h'/h, 0), constant along the line, so the step rule is exact
    const Vector3d a(0.1, 0.3, z), b(0.85, 0.3, z);
    const Matrix3d R = mf::transportStraight(W, a, b, s);
    const double angle = -m.dh(z) / m.h(z) * (b.x() - a.x());
    EXPECT_LT(rotationDistance(R, rotationAboutY(angle)), 1e-13) << "z " << z;
    // along y and along z (inside one layer or across all three): the identity
    EXPECT_LT(
      rotationDistance(mf::transportStraight(W, a, Vector3d(0.1, 0.9, z), s), Matrix3d::Identity()),
      1e-14);
  }
  EXPECT_LT(rotationDistance(
              mf::transportStraight(W, Vector3d(0.4, 0.5, 0.05), Vector3d(0.4, 0.5, 0.95), s),
              Matrix3d::Identity()),
            1e-14);
  // A 45-degree segment in the middle layer (x and z both advance): the rotation is still about y
  // (every w = W^T d is), with angle -int h'/h dx = -(dx/dz) ln(h(z1)/h(z0)).
  for (double eps : {1e-6, 1e-8, 1e-10}) {
    const Vector3d a(0.2, 0.5, 0.35), b(0.45, 0.7, 0.62);
    const Matrix3d R = mf::transportStraight(W, a, b, withEpsilon(eps));
    const double angle = -(b.x() - a.x()) / (b.z() - a.z()) * std::log(m.h(b.z()) / m.h(a.z()));
    EXPECT_LT(rotationDistance(R, rotationAboutY(angle)), std::sqrt(eps) * (b - a).norm());
    EXPECT_LT(std::abs(R(0, 1)) + std::abs(R(1, 0)) + std::abs(R(1, 2)) + std::abs(R(2, 1)), 1e-15);
  }
}

// ---- Robustness: discontinuous and non-finite W ----------------------------------------------

TEST(Transport, DiscontinuousWHitsTheDepthCapAndReportsIt)
{
  // Across z = 1/3 the analytic W of the layers jumps by 27: a step containing the jump has an
  // error proportional to its length, so the relative test never passes and subdivision stops
  // at the cap. That is why the mesh transport integrates each tet's piece separately (W is
  // smooth inside a tet). The result is still accurate: only the sub-step holding the jump
  // (length 2^-maxDepth of the segment) is off.
  const Layers2D m;
  auto W = [&](const Vector3d& x) { return m.W(x); };
  mf::TransportSettings s = withEpsilon(1e-8);
  s.maxDepth = 12;
  const Vector3d a(0.2, 0.5, 0.1), b(0.5, 0.5, 0.5);
  mf::TransportStats stats;
  const Matrix3d R = mf::transportStraight(W, a, b, s, &stats);
  EXPECT_GT(stats.depthCapHits, 0);
  EXPECT_EQ(stats.deepest, 12);
  EXPECT_EQ(stats.nonFinite, 0);
  const double angle = -(b.x() - a.x()) / (b.z() - a.z()) * std::log(m.h(b.z()) / m.h(1.0 / 3));
  EXPECT_LT(rotationDistance(R, rotationAboutY(angle)), 27.0 * (b - a).norm() / 4096);
}

TEST(Transport, NonFiniteWStopsImmediately)
{
  mf::TransportStats stats;
  const Matrix3d R = mf::transportStraight(
    [](const Vector3d& x) {
      return x.x() > 0.5 ? Matrix3d::Constant(std::nan("")) : Matrix3d::Zero();
    },
    Vector3d(0, 0, 0),
    Vector3d(1, 0, 0),
    {},
    &stats);
  EXPECT_FALSE(R.allFinite());
  EXPECT_EQ(stats.nonFinite, 1);
  EXPECT_LE(stats.evaluations, 3); // no refinement of NaN
}

// ---- Transport through tet meshes -------------------------------------------------------------

/// The unit cube cut into Kuhn tets (mftest::kuhnTets). With jitter > 0 the interior vertices
/// move by up to jitter * (1 / n) per axis, which removes the degeneracies (segments in faces and
/// along edges) of the exact lattice.
mf::TetMesh latticeMesh(int n, double jitter = 0.0, unsigned seed = 11)
{
  std::vector<Vector3d> points = mftest::latticePoints(n);
  if (jitter > 0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    mftest::moveInteriorPoints(
      points, n, [&] { return Vector3d(jitter / n * Vector3d(u(rng), u(rng), u(rng))); });
  }
  return mf::TetMesh::create(std::move(points), mftest::kuhnTets(n));
}

mf::TetMesh meditMesh(const std::string& name)
{
  const mf::MeditMesh m = mf::readMedit(std::string(METRICFIELDS_DATA_DIR) + "/" + name);
  return mf::TetMesh::create(m.vertices, m.tetrahedra);
}

template<class AFunction>
std::vector<Matrix3d> sampleMetric(const mf::TetMesh& mesh, const AFunction& A)
{
  std::vector<Matrix3d> values;
  for (const Vector3d& x : mesh.points)
    values.push_back(A(x));
  return values;
}

const mf::ConnectionScheme kSchemes[] = {mf::ConnectionScheme::Thesis,
                                         mf::ConnectionScheme::Recovered,
                                         mf::ConnectionScheme::Centroid};

/// Generic segments well inside the unit cube (random directions and lengths).
std::vector<std::pair<Vector3d, Vector3d>> genericSegments(int count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  std::vector<std::pair<Vector3d, Vector3d>> s;
  for (int i = 0; i < count; ++i)
    s.emplace_back(Vector3d(u(rng), u(rng), u(rng)), Vector3d(u(rng), u(rng), u(rng)));
  return s;
}

/// Mean error of the mesh transport against the flat metric's exact R_qp over the segments.
double meanMeshError(const mf::TetMesh& mesh,
                     const FlatMetric& f,
                     mf::ConnectionScheme scheme,
                     const std::vector<std::pair<Vector3d, Vector3d>>& segments,
                     double eps)
{
  const mf::Connection conn(
    mesh, sampleMetric(mesh, [&](const Vector3d& x) { return f.S(x); }), scheme);
  mf::MeshTransporter transporter(mesh, conn, withEpsilon(eps));
  double sum = 0.0;
  for (const auto& s : segments) {
    const mf::SegmentTransport t = transporter.transport(s.first, s.second);
    EXPECT_TRUE(t.valid);
    sum += rotationDistance(t.rotation, f.exact(s.first, s.second));
  }
  EXPECT_EQ(transporter.statistics().depthCapHits, 0);
  return sum / segments.size();
}

TEST(MeshTransport, FlatMetricConvergesUnderRefinement)
{
  // The discretisation error of the piecewise-linear metric dominates the subdivision error
  // (eps = 1e-10, i.e. about 1e-5 per unit length), so refining the mesh must reduce the error at
  // the scheme's order. Jittered lattices avoid the degenerate face/edge pieces here (tested
  // separately) and make the tets irregular. Orders on generic directions (MATH.md 3): O(h^2)
  // for the thesis and the recovered scheme; the per-tet constant metric is first order.
  const FlatMetric f = shearMetric();
  const auto segments = genericSegments(40, 21);
  for (mf::ConnectionScheme scheme : kSchemes) {
    std::vector<double> err;
    for (int n : {4, 8, 16, 32})
      err.push_back(meanMeshError(latticeMesh(n, 0.15), f, scheme, segments, 1e-10));
    // measured (mean over the segments): thesis 6.6e-3 2.8e-3 9.6e-4 2.5e-4, recovered 1.1e-2
    // 3.0e-3 8.2e-4 1.7e-4, constant 6.9e-3 2.7e-3 9.3e-4 2.5e-4: the orders approach 2
    // (pre-asymptotic at n = 4, 8)
    for (int i = 0; i + 1 < 4; ++i)
      EXPECT_LT(err[i + 1], err[i]) << mf::connectionSchemeName(scheme);
    EXPECT_GT(std::log2(err[2] / err[3]), 1.7) << mf::connectionSchemeName(scheme);
    // the tolerance from eps and h: sqrt(eps) L (subdivision) + C h^2 L (discretisation), with
    // C = 0.5 for this map (the mean is 0.25 / unit length at n = 32)
    EXPECT_LT(err[3], std::sqrt(1e-10) + 0.5 / (32.0 * 32.0));
  }
}

/// Exact lattice with the layered metric (n a multiple of 3, so z = 1/3 and 2/3 are vertex planes).
struct LayersOnLattice
{
  Layers2D m;
  mf::TetMesh mesh;
  std::unique_ptr<mf::Connection> conn;
  LayersOnLattice(int n, mf::ConnectionScheme scheme, double jitter = 0.0)
    : mesh(latticeMesh(n, jitter))
  {
    conn.reset(new mf::Connection(
      mesh,
      sampleMetric(mesh,
                   [&](const Vector3d& x) {
                     return Matrix3d(Vector3d(m.h(x.z()), 1.0, m.h(x.z())).asDiagonal());
                   }),
      scheme));
  }
};

TEST(MeshTransport, Layers2DOnAlignedLatticeGivesTheClosedFormAngles)
{
  // The linear interpolant of diag(h, 1, h) is exact on this lattice and so is every tet's curl:
  // the thesis W equals the analytic W, and the closed forms of the analytic test hold on the
  // mesh, including segments crossing the layer planes (the walk splits them there, where W
  // jumps).
  LayersOnLattice L(6, mf::ConnectionScheme::Thesis);
  mf::MeshTransporter t(L.mesh, *L.conn, withEpsilon(1e-10));
  for (double z : {0.2, 0.4, 0.5, 0.6, 0.8}) {
    const Vector3d a(0.07, 0.31, z), b(0.93, 0.31, z);
    const mf::SegmentTransport r = t.transport(a, b);
    ASSERT_TRUE(r.valid);
    EXPECT_LT(rotationDistance(r.rotation, rotationAboutY(-L.m.dh(z) / L.m.h(z) * (b.x() - a.x()))),
              1e-12)
      << "z " << z;
    EXPECT_LT(
      rotationDistance(t.transport(a, Vector3d(0.07, 0.95, z)).rotation, Matrix3d::Identity()),
      1e-13);
  }
  EXPECT_LT(
    rotationDistance(t.transport(Vector3d(0.4, 0.45, 0.02), Vector3d(0.4, 0.45, 0.97)).rotation,
                     Matrix3d::Identity()),
    1e-13);
  // Oblique segments across all three layers: angle -(dx/dz) ln(h(z1')/h(z0')) with the ends
  // clamped to the middle layer, where h varies.
  for (double eps : {1e-6, 1e-10}) {
    const Vector3d a(0.1, 0.2, 0.1), b(0.6, 0.9, 0.9);
    const mf::SegmentTransport r = mf::transportSegment(L.mesh, *L.conn, a, b, withEpsilon(eps));
    const double angle =
      -(b.x() - a.x()) / (b.z() - a.z()) * std::log(L.m.h(2.0 / 3) / L.m.h(1.0 / 3));
    EXPECT_LT(rotationDistance(r.rotation, rotationAboutY(angle)), std::sqrt(eps) * (b - a).norm());
  }
}

TEST(MeshTransport, Layers2DOnTetGenMeshIsApproximatelyAboutY)
{
  // cubeM.mesh (TetGen, 21,877 tets) has no vertex planes at z = 1/3, 2/3. In the middle of the
  // middle layer (z = 0.5, tets of size ~0.05 lie inside the layer) the metric is linear, its
  // interpolant exact: the thesis scheme gives the closed form to round-off; the recovered W
  // (vertex curl averages) and the constant metric (h frozen at the centroid) are off by their
  // O(h) error (measured 1-2 % and 2-5 %). Next to z = 1/3 the tets straddle the kink of h and
  // the interpolated metric mixes x and y into W: the rotation is only approximately about y.
  const mf::TetMesh mesh = meditMesh("cubeM.mesh");
  const Layers2D m;
  for (mf::ConnectionScheme scheme : kSchemes) {
    const mf::Connection conn(mesh,
                              sampleMetric(mesh,
                                           [&](const Vector3d& x) {
                                             return Matrix3d(
                                               Vector3d(m.h(x.z()), 1.0, m.h(x.z())).asDiagonal());
                                           }),
                              scheme);
    mf::MeshTransporter t(mesh, conn);
    const double tolerance = scheme == mf::ConnectionScheme::Thesis      ? 1e-12
                             : scheme == mf::ConnectionScheme::Recovered ? 0.03
                                                                         : 0.08;
    for (double y : {0.3, 0.5, 0.7}) {
      const Vector3d a(0.2, y, 0.5), b(0.3, y, 0.5);
      const mf::SegmentTransport r = t.transport(a, b);
      ASSERT_TRUE(r.valid);
      const Eigen::AngleAxisd aa(r.rotation);
      const double angle = aa.angle() * (aa.axis().y() < 0 ? -1.0 : 1.0);
      const double expected = -m.dh(0.5) / m.h(0.5) * 0.1;
      EXPECT_NEAR(angle, expected, tolerance * std::abs(expected))
        << mf::connectionSchemeName(scheme);
      EXPECT_GT(std::abs(aa.axis().y()), 1 - 1e-6);
      // at the kink: still mostly about y
      const mf::SegmentTransport k = t.transport(Vector3d(0.2, y, 0.34), Vector3d(0.3, y, 0.34));
      ASSERT_TRUE(k.valid);
      const Eigen::AngleAxisd ak(k.rotation);
      EXPECT_GT(std::abs(ak.axis().y()), 0.9);
    }
  }
}

TEST(MeshTransport, ReverseIsTransposeOnMeshes)
{
  const FlatMetric f = shearMetric();
  const mf::TetMesh mesh = meditMesh("cubeS.mesh");
  for (mf::ConnectionScheme scheme : kSchemes) {
    const mf::Connection conn(
      mesh, sampleMetric(mesh, [&](const Vector3d& x) { return f.S(x); }), scheme);
    mf::MeshTransporter t(mesh, conn, withEpsilon(1e-8));
    for (const auto& s : genericSegments(40, 31)) {
      const mf::SegmentTransport fwd = t.transport(s.first, s.second);
      const mf::SegmentTransport rev = t.transport(s.second, s.first);
      ASSERT_TRUE(fwd.valid && rev.valid);
      // not bitwise: the walk computes the crossing parameters of the reverse segment itself
      EXPECT_LT(rotationDistance(rev.rotation, fwd.rotation.transpose()), 1e-12);
    }
  }
}

TEST(MeshTransport, PathsAgreeAndHolonomyVanishesUnderRefinement)
{
  // Flat metric: two paths between the same points give the same rotation and a closed loop
  // gives the identity, up to the discretisation error, which falls with h.
  const FlatMetric f = shearMetric();
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  std::vector<std::array<Vector3d, 3>> triangles;
  for (int i = 0; i < 20; ++i)
    triangles.push_back({Vector3d(u(rng), u(rng), u(rng)),
                         Vector3d(u(rng), u(rng), u(rng)),
                         Vector3d(u(rng), u(rng), u(rng))});
  std::vector<double> pathGap, holonomy;
  for (int n : {6, 12, 24}) {
    const mf::TetMesh mesh = latticeMesh(n, 0.15);
    const mf::Connection conn(mesh,
                              sampleMetric(mesh, [&](const Vector3d& x) { return f.S(x); }),
                              mf::ConnectionScheme::Thesis);
    mf::MeshTransporter t(mesh, conn, withEpsilon(1e-10));
    double gap = 0, hol = 0;
    for (const auto& tri : triangles) {
      const Matrix3d Rqm = t.transport(tri[0], tri[1]).rotation;
      const Matrix3d Rmp = t.transport(tri[1], tri[2]).rotation;
      const Matrix3d Rqp = t.transport(tri[0], tri[2]).rotation;
      gap += rotationDistance(Rmp * Rqm, Rqp) / triangles.size();
      // a loop through a fourth point r, q -> m -> p -> r -> q (its own segments, so not the
      // path gap again: with R_pq = R_qp^T that would be the same number)
      const Vector3d r = Vector3d::Constant(1.0) - tri[1];
      const Matrix3d Rpr = t.transport(tri[2], r).rotation;
      const Matrix3d Rrq = t.transport(r, tri[0]).rotation;
      hol += rotationDistance(Rrq * Rpr * Rmp * Rqm, Matrix3d::Identity()) / triangles.size();
    }
    pathGap.push_back(gap);
    holonomy.push_back(hol);
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(pathGap[i + 1], 0.6 * pathGap[i]);
    EXPECT_LT(holonomy[i + 1], 0.6 * holonomy[i]);
  }
  EXPECT_LT(holonomy[2], 2e-3);
}

TEST(MeshTransport, TieRuleAveragesWOverTheTetsContainingThePiece)
{
  // On the exact lattice a segment along a lattice line runs along edges (shared by 4 or 6 tets)
  // and one at a face-diagonal offset runs inside faces. The transport must equal an independent
  // computation: pieces found by brute force (every tet whose closure contains the piece's
  // midpoint, by barycentric coordinates), W averaged over them, composed in order; and it must
  // not change, bit for bit, when the cells are renumbered. A single-tet choice would differ
  // (checked, so the test can fail), because the thesis W jumps between tets for this metric.
  const FlatMetric f = shearMetric();
  const int n = 4;
  const mf::TetMesh mesh = latticeMesh(n);
  const auto metric = sampleMetric(mesh, [&](const Vector3d& x) { return f.S(x); });
  const mf::Connection conn(mesh, metric, mf::ConnectionScheme::Thesis);

  std::vector<std::array<int, 4>> permuted = mesh.tets;
  std::vector<int> order(permuted.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = static_cast<int>(i);
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  for (std::size_t i = 0; i < order.size(); ++i)
    permuted[i] = mesh.tets[order[i]];
  const mf::TetMesh shuffled = mf::TetMesh::create(mesh.points, permuted);
  const mf::Connection shuffledConn(shuffled, metric, mf::ConnectionScheme::Thesis);

  const std::vector<std::pair<Vector3d, Vector3d>> segments = {
    {Vector3d(0.0, 0.5, 0.5), Vector3d(1.0, 0.5, 0.5)},     // along lattice edges, x
    {Vector3d(0.25, 0.0, 0.75), Vector3d(0.25, 1.0, 0.75)}, // along lattice edges, y
    {Vector3d(0.1, 0.25, 0.25), Vector3d(0.9, 0.25, 0.25)}, // starting inside an edge
    {Vector3d(0.0, 0.0, 0.0), Vector3d(1.0, 1.0, 1.0)},     // the Kuhn main diagonals
    {Vector3d(0.1, 0.3, 0.3), Vector3d(0.9, 0.3, 0.3)},     // inside the faces y_l = z_l
  };
  const mf::TransportSettings settings = withEpsilon(1e-8);
  for (const auto& s : segments) {
    const Vector3d q = s.first, p = s.second;
    mf::MeshTransporter t(mesh, conn, settings);
    const mf::SegmentTransport r = t.transport(q, p);
    ASSERT_TRUE(r.valid);
    bool degenerate = false;
    Matrix3d reference = Matrix3d::Identity(), singleTet = Matrix3d::Identity();
    for (const mf::WalkPiece& piece : t.lastPieces()) {
      const Vector3d a = (1 - piece.tIn) * q + piece.tIn * p,
                     b = (1 - piece.tOut) * q + piece.tOut * p;
      const Vector3d mid = 0.5 * (a + b);
      std::vector<int> around;
      for (int tet = 0; tet < mesh.numberOfTets(); ++tet)
        if (mesh.barycentric(tet, mid).minCoeff() > -1e-12)
          around.push_back(tet);
      ASSERT_FALSE(around.empty());
      degenerate = degenerate || around.size() > 1;
      // the brute-force set is the walk's set
      std::vector<int> walkSet;
      mf::tetsContainingPiece(mesh, piece, walkSet);
      std::sort(walkSet.begin(), walkSet.end());
      EXPECT_EQ(walkSet, around);
      auto mean = [&](const Vector3d& x) {
        Matrix3d sum = Matrix3d::Zero();
        for (int tet : around)
          sum += conn.W(tet, x);
        return Matrix3d(sum / double(around.size()));
      };
      reference = mf::transportStraight(mean, a, b, settings) * reference;
      auto single = [&](const Vector3d& x) { return conn.W(around.back(), x); };
      singleTet = mf::transportStraight(single, a, b, settings) * singleTet;
    }
    EXPECT_TRUE(degenerate);
    EXPECT_LT(rotationDistance(r.rotation, reference), 1e-13);
    EXPECT_GT(rotationDistance(singleTet, reference), 1e-6);
    // renumbered cells: identical bits
    const mf::SegmentTransport rs = mf::transportSegment(shuffled, shuffledConn, q, p, settings);
    ASSERT_TRUE(rs.valid);
    EXPECT_TRUE(rs.rotation == r.rotation)
      << "cell order changed the result by " << rotationDistance(rs.rotation, r.rotation);
  }
}

TEST(MeshTransport, SegmentsLeavingANonConvexDomainAreInvalid)
{
  // An L-shaped domain: the lattice n = 4 without the cubes with i >= 2 and j >= 2.
  const int n = 4;
  const mf::TetMesh full = latticeMesh(n);
  std::vector<std::array<int, 4>> tets;
  for (int c = 0; c < full.numberOfTets(); ++c) {
    const int cube = c / 6, i = cube % n, j = (cube / n) % n;
    if (!(i >= 2 && j >= 2))
      tets.push_back(full.tets[c]);
  }
  const mf::TetMesh mesh = mf::TetMesh::create(full.points, tets);
  const mf::Connection conn(
    mesh,
    sampleMetric(mesh,
                 [](const Vector3d& x) {
                   return Matrix3d(Vector3d(1 + x.y(), 1 + x.z(), 1 + x.x()).asDiagonal());
                 }),
    mf::ConnectionScheme::Thesis);
  mf::MeshTransporter t(mesh, conn);
  // inside the L, around the corner the straight way: leaves through the notch
  const mf::SegmentTransport across = t.transport(Vector3d(0.9, 0.3, 0.5), Vector3d(0.3, 0.9, 0.5));
  EXPECT_FALSE(across.valid);
  EXPECT_GE(across.endTet, 0); // p itself is inside
  EXPECT_EQ(across.rotation, Matrix3d::Identity());
  // staying inside (along the notch's edge, in the boundary face x = 0.5 of the L)
  const mf::SegmentTransport along = t.transport(Vector3d(0.5, 0.9, 0.5), Vector3d(0.2, 0.9, 0.5));
  EXPECT_TRUE(along.valid);
  EXPECT_GT(rotationDistance(along.rotation, Matrix3d::Identity()), 1e-3);
  const mf::SegmentTransport inside = t.transport(Vector3d(0.9, 0.3, 0.5), Vector3d(0.1, 0.3, 0.5));
  EXPECT_TRUE(inside.valid);
  // ending or starting in the notch
  const mf::SegmentTransport intoNotch =
    t.transport(Vector3d(0.9, 0.3, 0.5), Vector3d(0.9, 0.8, 0.5));
  EXPECT_FALSE(intoNotch.valid);
  EXPECT_EQ(intoNotch.endTet, -1);
  EXPECT_FALSE(t.transport(Vector3d(0.9, 0.8, 0.5), Vector3d(0.9, 0.3, 0.5)).valid);
  EXPECT_FALSE(t.transport(Vector3d(2.0, 0.3, 0.5), Vector3d(0.9, 0.3, 0.5)).valid);
  // a zero-length segment: the identity where defined
  EXPECT_TRUE(t.transport(Vector3d(0.2, 0.2, 0.2), Vector3d(0.2, 0.2, 0.2)).valid);
  EXPECT_FALSE(t.transport(Vector3d(0.8, 0.8, 0.2), Vector3d(0.8, 0.8, 0.2)).valid);
}

TEST(MeshTransport, DepthCapAndBadInputAreReported)
{
  LayersOnLattice L(3, mf::ConnectionScheme::Thesis, 0.2);
  mf::TransportSettings s = withEpsilon(1e-30); // unreachable: every step hits the cap
  s.maxDepth = 3;
  mf::MeshTransporter t(L.mesh, *L.conn, s);
  EXPECT_TRUE(t.transport(Vector3d(0.1, 0.5, 0.4), Vector3d(0.9, 0.6, 0.6)).valid);
  EXPECT_GT(t.statistics().depthCapHits, 0);
  EXPECT_EQ(t.statistics().deepest, 3);
  t.resetStatistics();
  EXPECT_EQ(t.statistics().depthCapHits, 0);

  EXPECT_THROW(mf::MeshTransporter(L.mesh, *L.conn, withEpsilon(0.0)), mf::InputError);
  EXPECT_THROW(mf::MeshTransporter(L.mesh, *L.conn, withEpsilon(std::nan(""))), mf::InputError);
  mf::TransportSettings deep;
  deep.maxDepth = 100;
  EXPECT_THROW(mf::MeshTransporter(L.mesh, *L.conn, deep), mf::InputError);
  const mf::TetMesh other = latticeMesh(2);
  EXPECT_THROW(mf::MeshTransporter(other, *L.conn), mf::InputError);
  EXPECT_THROW(t.transport(Vector3d(std::nan(""), 0, 0), Vector3d(0.5, 0.5, 0.5)), mf::InputError);
}
} // namespace
