// Tests of mfConnection: the 9x9 system, closed forms, flat metrics, and the convergence of the
// three discretisations on structured tet meshes (MATH.md sections 2 and 3).
#include "mfConnection.h"
#include "mfError.h"
#include "mfMetric.h"
#include "mfTestMeshes.h"
#include "mfTetMesh.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <string>

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Derivatives = std::array<Matrix3d, 3>; // d/dx, d/dy, d/dz of a matrix field

Matrix3d randomRotation(std::mt19937& rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// SPD with eigenvalues in [e^-lo, e^hi]: condition numbers up to e^(lo+hi).
Matrix3d randomSpd(std::mt19937& rng, double spread = 1.5)
{
  std::uniform_real_distribution<double> u(-spread, spread);
  const Matrix3d r = randomRotation(rng);
  return r * Vector3d(std::exp(u(rng)), std::exp(u(rng)), std::exp(u(rng))).asDiagonal() *
         r.transpose();
}

Matrix3d randomMatrix(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix3d m;
  for (int i = 0; i < 9; ++i) {
    m(i) = u(rng);
  }
  return m;
}

template<typename M>
double maxAbs(const M& m)
{
  return m.cwiseAbs().maxCoeff();
}

// ------------------------------------------------------------------------------------------
// The algebra of the system.

TEST(Connection, CrossMatrixAndAxialVector)
{
  const Vector3d v(0.3, -1.2, 2.5);
  const Vector3d u(-0.7, 0.4, 1.1);
  EXPECT_LT((mf::crossMatrix(v) * u - v.cross(u)).norm(), 1e-15);
  EXPECT_EQ(mf::axialVector(mf::crossMatrix(v)), v);
  EXPECT_EQ(Matrix3d(mf::crossMatrix(v) + mf::crossMatrix(v).transpose()), Matrix3d::Zero());
}

TEST(Connection, VecStacksColumns)
{
  Matrix3d m;
  m << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  const mf::Vector9d v = mf::vec(m);
  const double expected[9] = {1, 4, 7, 2, 5, 8, 3, 6, 9};
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(v[i], expected[i]);
  }
  EXPECT_EQ(mf::unvec(v), m);
}

TEST(Connection, DeterminantIsMinusTwoDetCubed)
{
  std::mt19937 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    // SPD matrices (the metric) and arbitrary ones (MATH.md: the identity holds for any A).
    const Matrix3d a = trial % 2 ? randomSpd(rng) : randomMatrix(rng);
    const double expected = -2.0 * std::pow(a.determinant(), 3);
    const double det9 =
      Eigen::PartialPivLU<mf::Matrix9d>(mf::connectionSystemMatrix(a)).determinant();
    // Scale of the terms of the 9x9 Leibniz sum, for a meaningful relative tolerance.
    const double scale = std::pow(a.norm(), 9);
    EXPECT_NEAR(det9, expected, 1e-12 * scale) << "trial " << trial;
  }
  // A hand value: A = diag(1, 2, 3), det(A_x) = -2 * 6^3 = -432.
  const double det9 =
    Eigen::PartialPivLU<mf::Matrix9d>(mf::connectionSystemMatrix(Vector3d(1, 2, 3).asDiagonal()))
      .determinant();
  EXPECT_NEAR(det9, -432.0, 1e-12);
}

TEST(Connection, SolveResidualAndStructuralEquation)
{
  std::mt19937 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix3d a = randomSpd(rng, 2.0);
    const Matrix3d c = randomMatrix(rng);
    const Matrix3d w = mf::solveConnection(a, c);
    const mf::Vector9d residual = mf::connectionSystemMatrix(a) * mf::vec(w) - mf::vec(c);
    EXPECT_LT(residual.norm(), 1e-13 * (a.norm() * w.norm() + c.norm())) << "trial " << trial;
    // The same equation written with cross products, independently of the block layout:
    // curl A^i = W^(i+1) x A^(i+2) - W^(i+2) x A^(i+1).
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      const Vector3d rhs =
        Vector3d(w.col(j)).cross(Vector3d(a.col(k))) - Vector3d(w.col(k)).cross(Vector3d(a.col(j)));
      EXPECT_LT((rhs - c.col(i)).norm(), 1e-12 * (a.norm() * w.norm() + c.norm()));
    }
  }
}

TEST(Connection, ClosedFormEqualsLu)
{
  std::mt19937 rng(9);
  for (int trial = 0; trial < 400; ++trial) {
    // SPD metrics with condition numbers up to e^6, and arbitrary invertible matrices (the closed
    // form is derived for the general system, with A^T where the SPD case has A).
    const Matrix3d a = trial % 2 ? randomSpd(rng, 1.5) : randomMatrix(rng);
    if (std::abs(a.determinant()) < 1e-2) {
      continue;
    }
    const Matrix3d c = randomMatrix(rng);
    const Matrix3d lu = mf::solveConnection(a, c);
    const Matrix3d closed = mf::solveConnectionClosedForm(a, c);
    EXPECT_LT(maxAbs(closed - lu), 1e-12 * maxAbs(lu)) << "trial " << trial;
  }
}

TEST(Connection, CurlFromDerivativesByHand)
{
  // A = [[0, 0, 0], [x z, 0, 0], [0, 0, 0]] has column 0 = (0, x z, 0): curl = (-x, 0, z).
  // At (2, *, 3): dA/dx = z e_1 e_0^T = 3 e_1 e_0^T, dA/dz = x e_1 e_0^T = 2 e_1 e_0^T.
  Derivatives d = {Matrix3d::Zero(), Matrix3d::Zero(), Matrix3d::Zero()};
  d[0](1, 0) = 3.0;
  d[2](1, 0) = 2.0;
  const Matrix3d c = mf::curlFromDerivatives(d);
  EXPECT_EQ(Vector3d(c.col(0)), Vector3d(-2.0, 0.0, 3.0));
  EXPECT_EQ(maxAbs(c.rightCols<2>()), 0.0);
}

// ------------------------------------------------------------------------------------------
// Closed forms evaluated pointwise (analytic A and analytic curl, no mesh).

TEST(Connection, ConformalMetricGivesCrossOfGradient)
{
  // A = e^f I with f = 0.3 sin(x) + 0.2 y z + 0.1 z^2:  W = [grad f]_x exactly.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3d x(u(rng), u(rng), u(rng));
    const double f = 0.3 * std::sin(x.x()) + 0.2 * x.y() * x.z() + 0.1 * x.z() * x.z();
    const Vector3d grad(0.3 * std::cos(x.x()), 0.2 * x.z(), 0.2 * x.y() + 0.2 * x.z());
    const Matrix3d a = std::exp(f) * Matrix3d::Identity();
    Derivatives d;
    for (int m = 0; m < 3; ++m) {
      d[m] = std::exp(f) * grad[m] * Matrix3d::Identity();
    }
    const Matrix3d w = mf::solveConnection(a, mf::curlFromDerivatives(d));
    EXPECT_LT(maxAbs(w - mf::crossMatrix(grad)), 1e-14) << "at " << x.transpose();
    const Matrix3d wc = mf::solveConnectionClosedForm(a, mf::curlFromDerivatives(d));
    EXPECT_LT(maxAbs(wc - mf::crossMatrix(grad)), 1e-14) << "at " << x.transpose();
  }
}

TEST(Connection, LayeredMetricOnlyRotatesAboutY)
{
  // A = diag(h(z), 1, h(z)), h = 2 + sin(z): W = 0 except W[0][1] = -h'(z)/h(z).
  for (double z = -2.0; z <= 2.0; z += 0.25) {
    const double h = 2.0 + std::sin(z), dh = std::cos(z);
    const Matrix3d a = Vector3d(h, 1.0, h).asDiagonal();
    const Derivatives d = {
      Matrix3d::Zero(), Matrix3d::Zero(), Matrix3d(Vector3d(dh, 0.0, dh).asDiagonal())};
    const Matrix3d w = mf::solveConnection(a, mf::curlFromDerivatives(d));
    Matrix3d expected = Matrix3d::Zero();
    expected(0, 1) = -dh / h;
    EXPECT_LT(maxAbs(w - expected), 1e-15) << "z = " << z;
    EXPECT_LT(maxAbs(mf::solveConnectionClosedForm(a, mf::curlFromDerivatives(d)) - expected),
              1e-15)
      << "z = " << z;
  }
  // The thesis's own layer (h_k with k = 10, h' = 27 in the middle third): W[0][1] = -27 / h.
  const double h = mf::presetLayerProfile(10.0, 0.5);
  const Matrix3d w = mf::solveConnection(
    Vector3d(h, 1.0, h).asDiagonal(),
    mf::curlFromDerivatives(
      {Matrix3d::Zero(), Matrix3d::Zero(), Matrix3d(Vector3d(27.0, 0.0, 27.0).asDiagonal())}));
  EXPECT_NEAR(w(0, 1), -27.0 / 5.5, 1e-14);
  Matrix3d others = w;
  others(0, 1) = 0.0;
  EXPECT_LT(maxAbs(others), 1e-15);
}

// ------------------------------------------------------------------------------------------
// Flat metrics.
//
// Derivation of the reference. Let phi be a smooth map with Jacobian J = d phi (J_ij = d phi_i /
// d x_j, det J > 0) and polar decomposition J = Q S, Q in SO(3), S = sqrt(J^T J). Take the metric
// g = J^T J, so A = g^(1/2) = S, and the frame rotation R = Q^T. Then the inverse frame is
// F^(-1) = R^T A = Q S = J: the rows of R^T A are the gradients of phi_1, phi_2, phi_3, so the
// vector-valued 1-form R^T (A dx) = d phi is closed. Expanding d(R^T A dx) = 0 with
// omega = R dR^T gives d(A dx) = -omega ^ (A dx), whose components are exactly the block rows of
// the 9x9 system (curl A^i = W^(i+1) x A^(i+2) - W^(i+2) x A^(i+1), checked above), where
// dR R^T = -omega = [W^T dx]_x. Since the system is uniquely solvable (det = -2 det(A)^3 != 0),
// its solution must be the W of this R:
//     row k of W = axial vector of (d_k R) R^T = (d_k Q^T) Q.
// Everything is evaluated analytically:
//     d_k g = (d_k J)^T J + J^T d_k J;
//     d_k S solves the Sylvester equation S X + X S = d_k g; in the eigenbasis g = V diag(mu) V^T,
//       S = V diag(s) V^T, s = sqrt(mu): (V^T X V)_ij = (V^T d_k g V)_ij / (s_i + s_j);
//     Q = J S^(-1),  d_k Q = (d_k J) S^(-1) - Q (d_k S) S^(-1);
//     curl A from d_k S (curlFromDerivatives).
// The hand-coded derivatives of each map are themselves checked against finite differences.

struct SmoothMap
{
  std::string name;
  std::function<Vector3d(const Vector3d&)> phi;
  std::function<Matrix3d(const Vector3d&)> jacobian;
  std::function<Derivatives(const Vector3d&)> jacobianDerivatives; // [k] = d J / d x_k
};

std::vector<SmoothMap> smoothMaps()
{
  std::vector<SmoothMap> maps;
  // A periodic shear in every axis: det J = 1 + 0.027 cos x cos y cos z > 0.
  const double a = 0.3;
  maps.push_back({"sine shear",
                  [a](const Vector3d& x) {
                    return Vector3d(x.x() + a * std::sin(x.y()),
                                    x.y() + a * std::sin(x.z()),
                                    x.z() + a * std::sin(x.x()));
                  },
                  [a](const Vector3d& x) {
                    Matrix3d j;
                    j << 1.0, a * std::cos(x.y()), 0.0, 0.0, 1.0, a * std::cos(x.z()),
                      a * std::cos(x.x()), 0.0, 1.0;
                    return j;
                  },
                  [a](const Vector3d& x) {
                    Derivatives d = {Matrix3d::Zero(), Matrix3d::Zero(), Matrix3d::Zero()};
                    d[0](2, 0) = -a * std::sin(x.x());
                    d[1](0, 1) = -a * std::sin(x.y());
                    d[2](1, 2) = -a * std::sin(x.z());
                    return d;
                  }});
  // Exponential polar-like map with a twist: (e^(x/2) cos y, e^(x/2) sin y, z + b x y),
  // det J = e^x / 2 > 0. Strongly non-uniform scaling and rotation.
  const double b = 0.2;
  maps.push_back(
    {"exp-polar twist",
     [b](const Vector3d& x) {
       const double e = std::exp(0.5 * x.x());
       return Vector3d(e * std::cos(x.y()), e * std::sin(x.y()), x.z() + b * x.x() * x.y());
     },
     [b](const Vector3d& x) {
       const double e = std::exp(0.5 * x.x()), c = std::cos(x.y()), s = std::sin(x.y());
       Matrix3d j;
       j << 0.5 * e * c, -e * s, 0.0, 0.5 * e * s, e * c, 0.0, b * x.y(), b * x.x(), 1.0;
       return j;
     },
     [b](const Vector3d& x) {
       const double e = std::exp(0.5 * x.x()), c = std::cos(x.y()), s = std::sin(x.y());
       Derivatives d;
       d[0] << 0.25 * e * c, -0.5 * e * s, 0.0, 0.25 * e * s, 0.5 * e * c, 0.0, 0.0, b, 0.0;
       d[1] << -0.5 * e * s, -e * c, 0.0, 0.5 * e * c, -e * s, 0.0, b, 0.0, 0.0;
       d[2].setZero();
       return d;
     }});
  // A polynomial map: (x + 0.2 x y, y + 0.1 z^2, z + 0.15 x^2 + 0.1 y z).
  maps.push_back({"quadratic",
                  [](const Vector3d& x) {
                    return Vector3d(x.x() + 0.2 * x.x() * x.y(),
                                    x.y() + 0.1 * x.z() * x.z(),
                                    x.z() + 0.15 * x.x() * x.x() + 0.1 * x.y() * x.z());
                  },
                  [](const Vector3d& x) {
                    Matrix3d j;
                    j << 1.0 + 0.2 * x.y(), 0.2 * x.x(), 0.0, 0.0, 1.0, 0.2 * x.z(), 0.3 * x.x(),
                      0.1 * x.z(), 1.0 + 0.1 * x.y();
                    return j;
                  },
                  [](const Vector3d&) {
                    Derivatives d = {Matrix3d::Zero(), Matrix3d::Zero(), Matrix3d::Zero()};
                    d[0](0, 1) = 0.2;
                    d[0](2, 0) = 0.3;
                    d[1](0, 0) = 0.2;
                    d[1](2, 2) = 0.1;
                    d[2](1, 2) = 0.2;
                    d[2](2, 1) = 0.1;
                    return d;
                  }});
  return maps;
}

struct FlatReference
{
  Matrix3d A;     // S = sqrt(J^T J)
  Matrix3d curlA; // from the analytic d_k S
  Matrix3d W;     // from R = Q^T
};

FlatReference flatReference(const SmoothMap& map, const Vector3d& x)
{
  const Matrix3d j = map.jacobian(x);
  const Derivatives dj = map.jacobianDerivatives(x);
  const Matrix3d g = j.transpose() * j;
  const Eigen::SelfAdjointEigenSolver<Matrix3d> es(g);
  const Matrix3d v = es.eigenvectors();
  const Vector3d s = es.eigenvalues().cwiseSqrt();
  const Matrix3d sMat = v * s.asDiagonal() * v.transpose();
  const Matrix3d sInv = v * s.cwiseInverse().asDiagonal() * v.transpose();
  const Matrix3d q = j * sInv;
  FlatReference ref;
  ref.A = sMat;
  Derivatives dS;
  for (int k = 0; k < 3; ++k) {
    const Matrix3d dg = dj[k].transpose() * j + j.transpose() * dj[k];
    Matrix3d t = v.transpose() * dg * v;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        t(r, c) /= s[r] + s[c];
      }
    }
    dS[k] = v * t * v.transpose();
    const Matrix3d dq = dj[k] * sInv - q * dS[k] * sInv;
    ref.W.row(k) = mf::axialVector(dq.transpose() * q).transpose();
  }
  ref.curlA = mf::curlFromDerivatives(dS);
  return ref;
}

TEST(ConnectionFlat, HandDerivativesMatchFiniteDifferences)
{
  const double step = 1e-5;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const SmoothMap& map : smoothMaps()) {
    for (int trial = 0; trial < 10; ++trial) {
      const Vector3d x(u(rng), u(rng), u(rng));
      const Matrix3d j = map.jacobian(x);
      EXPECT_GT(j.determinant(), 0.0) << map.name;
      const Derivatives dj = map.jacobianDerivatives(x);
      for (int k = 0; k < 3; ++k) {
        const Vector3d e = step * Vector3d::Unit(k);
        const Vector3d dphi = (map.phi(x + e) - map.phi(x - e)) / (2.0 * step);
        EXPECT_LT((dphi - j.col(k)).norm(), 1e-9) << map.name << " J column " << k;
        const Matrix3d djFd = (map.jacobian(x + e) - map.jacobian(x - e)) / (2.0 * step);
        EXPECT_LT(maxAbs(djFd - dj[k]), 1e-9) << map.name << " dJ/dx_" << k;
      }
    }
  }
}

TEST(ConnectionFlat, SystemSolutionEqualsPolarRotationConnection)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const SmoothMap& map : smoothMaps()) {
    double worst = 0.0, largest = 0.0;
    for (int trial = 0; trial < 100; ++trial) {
      const Vector3d x(u(rng), u(rng), u(rng));
      const FlatReference ref = flatReference(map, x);
      const Matrix3d w = mf::solveConnection(ref.A, ref.curlA);
      worst = std::max(worst, maxAbs(w - ref.W));
      worst = std::max(worst, maxAbs(mf::solveConnectionClosedForm(ref.A, ref.curlA) - ref.W));
      largest = std::max(largest, maxAbs(ref.W));
    }
    EXPECT_LT(worst, 1e-12) << map.name;
    // The maps are not trivially flat: W is of order one.
    EXPECT_GT(largest, 0.1) << map.name;
    std::cout << map.name << ": max |W_system - W_polar| (LU and closed form) = " << worst
              << " (max |W| = " << largest << ")\n";
  }
}

// ------------------------------------------------------------------------------------------
// Structured tet meshes: mftest::kuhnCube, the unit cube cut into Kuhn tets. All cubes are split
// the same way, so the star of every interior vertex is point-symmetric, the setting in which the
// vertex average of the tet curls is a second-order gradient recovery.
using mftest::kuhnCube;

// The tet of kuhnCube(n) containing x (any one, if x is on a shared face).
int locate(const mf::TetMesh& mesh, int n, const Vector3d& x)
{
  int c[3];
  for (int a = 0; a < 3; ++a) {
    c[a] = std::min(n - 1, std::max(0, static_cast<int>(std::floor(x[a] * n))));
  }
  const int cube = (c[2] * n + c[1]) * n + c[0];
  int best = -1;
  double bestMin = -std::numeric_limits<double>::infinity();
  for (int t = 6 * cube; t < 6 * cube + 6; ++t) {
    const double m = mesh.barycentric(t, x).minCoeff();
    if (m > bestMin) {
      bestMin = m;
      best = t;
    }
  }
  EXPECT_GT(bestMin, -1e-12) << "point " << x.transpose() << " not located";
  return best;
}

TEST(ConnectionMesh, KuhnLatticeIsAValidPartition)
{
  const mf::TetMesh mesh = kuhnCube(3, true);
  EXPECT_EQ(mesh.numberOfTets(), 6 * 27);
  double volume = 0.0;
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    EXPECT_NEAR(mesh.volume(t), 1.0 / (6.0 * 27.0), 1e-15);
    volume += mesh.volume(t);
  }
  EXPECT_NEAR(volume, 1.0, 1e-13);
}

std::vector<Matrix3d> sampleMetric(const mf::TetMesh& mesh,
                                   const std::function<Matrix3d(const Vector3d&)>& a)
{
  std::vector<Matrix3d> values;
  for (const Vector3d& p : mesh.points) {
    values.push_back(a(p));
  }
  return values;
}

const mf::ConnectionScheme allSchemes[3] = {mf::ConnectionScheme::Thesis,
                                            mf::ConnectionScheme::Recovered,
                                            mf::ConnectionScheme::Centroid};

TEST(ConnectionMesh, ConstantMetricHasZeroConnection)
{
  std::mt19937 rng(6);
  const Matrix3d a = randomSpd(rng);
  const mf::TetMesh mesh = kuhnCube(3);
  for (auto scheme : allSchemes) {
    const mf::Connection conn(mesh, std::vector<Matrix3d>(mesh.numberOfPoints(), a), scheme);
    for (int t = 0; t < mesh.numberOfTets(); t += 7) {
      EXPECT_LT(maxAbs(conn.tetCurls()[t]), 1e-12);
      EXPECT_LT(maxAbs(conn.W(t, mesh.vertex(t, 0))), 1e-12);
      EXPECT_LT(maxAbs(conn.centroidW()[t]), 1e-12);
    }
  }
}

TEST(ConnectionMesh, LinearMetricIsReproducedExactlyByTheThesisScheme)
{
  // A(x) = A0 + sum_m x_m B_m is linear, so its interpolant is exact, curl A = curl(B) is constant
  // and the thesis scheme must give solve(A(x), curl) at every point of every tet.
  Matrix3d a0 = 3.0 * Matrix3d::Identity();
  a0(0, 1) = a0(1, 0) = 0.4;
  Derivatives b;
  b[0] << 0.5, 0.2, 0.0, 0.2, -0.3, 0.1, 0.0, 0.1, 0.7;
  b[1] << -0.4, 0.0, 0.3, 0.0, 0.6, -0.2, 0.3, -0.2, 0.1;
  b[2] << 0.2, -0.5, 0.1, -0.5, 0.3, 0.4, 0.1, 0.4, -0.6;
  const auto metric = [&](const Vector3d& x) {
    return Matrix3d(a0 + x.x() * b[0] + x.y() * b[1] + x.z() * b[2]);
  };
  const Matrix3d curl = mf::curlFromDerivatives(b);
  const mf::TetMesh mesh = kuhnCube(2, true);
  const mf::Connection thesis(mesh, sampleMetric(mesh, metric), mf::ConnectionScheme::Thesis);
  const mf::Connection constant(mesh, sampleMetric(mesh, metric), mf::ConnectionScheme::Centroid);
  const mf::Connection recovered(mesh, sampleMetric(mesh, metric), mf::ConnectionScheme::Recovered);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    EXPECT_LT(maxAbs(thesis.tetCurls()[t] - curl), 1e-13);
    Eigen::Vector4d l(u(rng), u(rng), u(rng), u(rng));
    l /= l.sum();
    Vector3d x = Vector3d::Zero();
    for (int k = 0; k < 4; ++k) {
      x += l[k] * mesh.vertex(t, k);
    }
    EXPECT_LT(maxAbs(thesis.W(t, x) - mf::solveConnection(metric(x), curl)), 1e-13);
    EXPECT_LT(maxAbs(thesis.metricSqrt(t, x) - metric(x)), 1e-14);
    // Centroid: one value per tet, the thesis W at the centroid.
    const Vector3d centroid =
      0.25 * (mesh.vertex(t, 0) + mesh.vertex(t, 1) + mesh.vertex(t, 2) + mesh.vertex(t, 3));
    EXPECT_LT(maxAbs(constant.W(t, x) - thesis.W(t, centroid)), 1e-13);
    EXPECT_EQ(constant.W(t, x), constant.centroidW()[t]);
    EXPECT_LT(maxAbs(thesis.centroidW()[t] - constant.centroidW()[t]), 1e-15);
    // Recovered: exact at the vertices (the averaged curl is the exact constant curl), linear in
    // between, so at x it is the interpolant of the exact vertex values.
    Matrix3d interp = Matrix3d::Zero();
    for (int k = 0; k < 4; ++k) {
      const Matrix3d wk = mf::solveConnection(metric(mesh.vertex(t, k)), curl);
      EXPECT_LT(maxAbs(recovered.recoveredVertexW()[mesh.tets[t][k]] - wk), 1e-13);
      interp += l[k] * wk;
    }
    EXPECT_LT(maxAbs(recovered.W(t, x) - interp), 1e-13);
  }
}

TEST(ConnectionMesh, NegativelyOrientedInputTetsGiveTheSameField)
{
  // Half the tets are given with two vertices swapped; after normalisation every quantity must be
  // identical to the consistently oriented mesh (the flat "quadratic" map as the metric).
  const SmoothMap map = smoothMaps()[2];
  const auto metric = [&](const Vector3d& x) { return flatReference(map, x).A; };
  const mf::TetMesh good = kuhnCube(3, false);
  const mf::TetMesh mixed = kuhnCube(3, true);
  int flipped = 0;
  for (auto o : mixed.inputOrientation) {
    flipped += o < 0;
  }
  EXPECT_GT(flipped, 0);
  EXPECT_LT(flipped, mixed.numberOfTets());
  for (auto scheme : allSchemes) {
    const mf::Connection c1(good, sampleMetric(good, metric), scheme);
    const mf::Connection c2(mixed, sampleMetric(mixed, metric), scheme);
    for (int t = 0; t < good.numberOfTets(); ++t) {
      const Vector3d x = 0.1 * good.vertex(t, 0) + 0.2 * good.vertex(t, 1) +
                         0.3 * good.vertex(t, 2) + 0.4 * good.vertex(t, 3);
      EXPECT_LT(maxAbs(c1.W(t, x) - c2.W(t, x)), 1e-13);
      EXPECT_LT(maxAbs(c1.tetCurls()[t] - c2.tetCurls()[t]), 1e-13);
    }
    for (int v = 0; v < good.numberOfPoints(); ++v) {
      EXPECT_LT(maxAbs(c1.recoveredVertexW()[v] - c2.recoveredVertexW()[v]), 1e-13);
    }
  }
}

TEST(ConnectionMesh, BadInputNamesThePoint)
{
  const mf::TetMesh mesh = kuhnCube(1);
  std::vector<Matrix3d> a(mesh.numberOfPoints(), Matrix3d::Identity());
  a[5](2, 2) = -1.0;
  try {
    mf::Connection conn(mesh, a, mf::ConnectionScheme::Thesis);
    ADD_FAILURE() << "no error";
  } catch (const mf::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("point 5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not positive definite"), std::string::npos) << msg;
  }
  a[5] = Matrix3d::Identity();
  a[3](0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(mf::Connection(mesh, a, mf::ConnectionScheme::Recovered), mf::InputError);
  a.pop_back();
  EXPECT_THROW(mf::Connection(mesh, a, mf::ConnectionScheme::Recovered), mf::InputError);
}

TEST(ConnectionMesh, SchemeNames)
{
  for (auto s : allSchemes) {
    EXPECT_EQ(mf::connectionSchemeFromName(mf::connectionSchemeName(s)), s);
  }
  // the old name of the centroid scheme stays accepted (scripts, stored ConnectionScheme arrays)
  EXPECT_EQ(std::string(mf::connectionSchemeName(mf::ConnectionScheme::Centroid)), "centroid");
  EXPECT_EQ(mf::connectionSchemeFromName("constant"), mf::ConnectionScheme::Centroid);
  EXPECT_THROW(mf::connectionSchemeFromName("fang"), mf::InputError);
}

// Convergence under refinement. The metric is sampled at the vertices of kuhnCube(n) from a flat
// map; the error is the largest entry of W_scheme - W_exact over fixed sample points in the inner
// region [0.3, 0.7]^3 (away from the boundary, whose one-sided vertex stars make the recovered
// scheme first order there). Expected pointwise orders: thesis and per-tet constant metric O(h)
// (curl_T is the gradient of a linear interpolant, first-order accurate at a generic point);
// vertex-recovered O(h^2). (The thesis scheme's O(h^2) for transport along generic directions
// (MATH.md 3) comes from cancellation along segments, not pointwise.)
TEST(ConnectionMesh, SchemesConvergeAtTheExpectedOrders)
{
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.3, 0.7);
  std::vector<Vector3d> samples(300);
  for (Vector3d& x : samples) {
    x = Vector3d(u(rng), u(rng), u(rng));
  }
  const int levels[4] = {4, 8, 16, 32};
  for (const SmoothMap& map : smoothMaps()) {
    std::vector<FlatReference> exact;
    for (const Vector3d& x : samples) {
      exact.push_back(flatReference(map, x));
    }
    double error[3][4];
    for (int l = 0; l < 4; ++l) {
      const int n = levels[l];
      const mf::TetMesh mesh = kuhnCube(n);
      const std::vector<Matrix3d> a =
        sampleMetric(mesh, [&](const Vector3d& x) { return flatReference(map, x).A; });
      for (int s = 0; s < 3; ++s) {
        const mf::Connection conn(mesh, a, allSchemes[s]);
        double e = 0.0;
        for (std::size_t i = 0; i < samples.size(); ++i) {
          const int t = locate(mesh, n, samples[i]);
          e = std::max(e, maxAbs(conn.W(t, samples[i]) - exact[i].W));
        }
        error[s][l] = e;
      }
    }
    for (int s = 0; s < 3; ++s) {
      std::cout << map.name << " " << mf::connectionSchemeName(allSchemes[s]) << ": errors";
      for (int l = 0; l < 4; ++l) {
        std::cout << " " << error[s][l];
      }
      std::cout << "  orders";
      for (int l = 0; l + 1 < 4; ++l) {
        std::cout << " " << std::log2(error[s][l] / error[s][l + 1]);
      }
      std::cout << "\n";
      // The asymptotic order from the two finest levels, and no stalling on the way there.
      const double order = std::log2(error[s][2] / error[s][3]);
      const double expected = allSchemes[s] == mf::ConnectionScheme::Recovered ? 2.0 : 1.0;
      EXPECT_GT(order, expected - 0.25)
        << map.name << " " << mf::connectionSchemeName(allSchemes[s]);
      EXPECT_LT(order, expected + 0.35)
        << map.name << " " << mf::connectionSchemeName(allSchemes[s]);
      for (int l = 0; l + 1 < 4; ++l) {
        EXPECT_LT(error[s][l + 1], error[s][l]);
      }
    }
  }
}
} // namespace
