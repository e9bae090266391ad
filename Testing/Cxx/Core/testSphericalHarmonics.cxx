// Tests of mfSphericalHarmonics against independent references: exact quadrature of the basis,
// the matrix exponential of the generators (Eigen's MatrixFunctions, used only here), brute-force
// multi-start maximisation and dense sampling. The expected values are the verified facts of
// docs/SH-FACTS.md.
#include "mfError.h"
#include "mfSphericalHarmonics.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace {
using mf::Matrix9d;
using mf::SH9;
constexpr double kPi = 3.14159265358979323846;

// ---- references ------------------------------------------------------------------------------
// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n; textbook algorithm).
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w)
{
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      const double dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16)
        break;
    }
    double p0 = 1, p1 = z;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    const double dp = n * (z * p1 - p0) / (z * z - 1);
    x[i] = z;
    w[i] = 2 / ((1 - z * z) * dp * dp);
  }
}

// Sphere quadrature exact for polynomials of degree <= 19 in (x, y, z): 10 Gauss-Legendre nodes in
// z times 20 equispaced azimuths.
struct SphereQuadrature
{
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  SphereQuadrature()
  {
    std::vector<double> z, wz;
    gaussLegendre(10, z, wz);
    const int nphi = 20;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < nphi; ++j) {
        const double phi = 2 * kPi * j / nphi, r = std::sqrt(1 - z[i] * z[i]);
        points.emplace_back(r * std::cos(phi), r * std::sin(phi), z[i]);
        weights.push_back(wz[i] * 2 * kPi / nphi);
      }
  }
};

const SphereQuadrature& quadrature()
{
  static const SphereQuadrature q;
  return q;
}

// D_jk = integral of Y_j(v) Y_k(R^T v): the definition (D f)(v) = f(R^T v), by exact quadrature.
Matrix9d wignerByQuadrature(const Eigen::Matrix3d& R)
{
  const SphereQuadrature& Q = quadrature();
  Matrix9d D = Matrix9d::Zero();
  for (std::size_t i = 0; i < Q.points.size(); ++i)
    D += Q.weights[i] * mf::shBasis(Q.points[i]) *
         mf::shBasis(R.transpose() * Q.points[i]).transpose();
  return D;
}

Matrix9d expmOfGenerators(const Eigen::Vector3d& w)
{
  const Matrix9d A =
    w.x() * mf::shGenerator(0) + w.y() * mf::shGenerator(1) + w.z() * mf::shGenerator(2);
  return A.exp();
}

Eigen::Matrix3d rodrigues(const Eigen::Vector3d& w)
{
  const double t = w.norm();
  if (t == 0)
    return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(t, w / t).toRotationMatrix();
}

// The 24 signed permutation matrices of determinant +1, built here independently of the library.
std::vector<Eigen::Matrix3d> octahedralGroup()
{
  std::vector<Eigen::Matrix3d> G;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int s = 0; s < 8; ++s) {
      Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 3; ++i)
        M(p[i], i) = (s >> i) & 1 ? -1 : 1;
      if (M.determinant() > 0)
        G.push_back(M);
    }
  return G;
}

// Frobenius distance from R to the nearest R0 G.
double distanceModO(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R0)
{
  double best = 1e300;
  for (const auto& G : octahedralGroup())
    best = std::min(best, (R - R0 * G).norm());
  return best;
}

Eigen::Quaterniond randomQuaternion(std::mt19937& rng)
{
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q;
}

SH9 randomSH(std::mt19937& rng, double sigma)
{
  std::normal_distribution<double> n(0, sigma);
  SH9 v;
  for (int i = 0; i < 9; ++i)
    v[i] = n(rng);
  return v;
}

// ---- basis, reference vector -----------------------------------------------------------------
TEST(SphericalHarmonics, BasisIsOrthonormal)
{
  const SphereQuadrature& Q = quadrature();
  Matrix9d gram = Matrix9d::Zero();
  for (std::size_t i = 0; i < Q.points.size(); ++i) {
    const SH9 Y = mf::shBasis(Q.points[i]);
    gram += Q.weights[i] * Y * Y.transpose();
  }
  EXPECT_LT((gram - Matrix9d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  // Degree 4 only: orthogonal to the constant (l = 0) and to l = 2 (e.g. 3z^2 - 1).
  SH9 c0 = SH9::Zero(), c2 = SH9::Zero();
  for (std::size_t i = 0; i < Q.points.size(); ++i) {
    const double z = Q.points[i].z();
    c0 += Q.weights[i] * mf::shBasis(Q.points[i]);
    c2 += Q.weights[i] * (3 * z * z - 1) * mf::shBasis(Q.points[i]);
  }
  EXPECT_LT(c0.cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(c2.cwiseAbs().maxCoeff(), 1e-14);
  // Scale invariance (the direction is normalised) and a bad direction.
  const Eigen::Vector3d v(0.3, -0.4, 1.2);
  EXPECT_LT((mf::shBasis(5 * v) - mf::shBasis(v)).norm(), 4e-15);
  EXPECT_THROW(mf::shBasis(Eigen::Vector3d::Zero()), mf::InputError);
  EXPECT_THROW(mf::shBasis(Eigen::Vector3d(NAN, 0, 1)), mf::InputError);
}

TEST(SphericalHarmonics, ReferenceVectorIsTheCubicPolynomial)
{
  const SH9& xref = mf::referenceSH();
  EXPECT_NEAR(xref.norm(), 1, 1e-15);
  EXPECT_NEAR(xref[4], std::sqrt(7.0 / 12), 1e-16);
  EXPECT_NEAR(xref[8], std::sqrt(5.0 / 12), 1e-16);
  EXPECT_NEAR(mf::shPolynomialScale(), 0.618850, 1e-6);
  std::mt19937 rng(3);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d v = randomQuaternion(rng).vec().normalized();
    const double p = std::pow(v.x(), 4) + std::pow(v.y(), 4) + std::pow(v.z(), 4);
    EXPECT_NEAR(p, 0.6 + mf::shPolynomialScale() * xref.dot(mf::shBasis(v)), 2e-15);
  }
  // The raw coefficient of Y_4,0 by quadrature is (4/15) sqrt(pi).
  const SphereQuadrature& Q = quadrature();
  SH9 c = SH9::Zero();
  for (std::size_t i = 0; i < Q.points.size(); ++i)
    c += Q.weights[i] * Q.points[i].array().pow(4).sum() * mf::shBasis(Q.points[i]);
  EXPECT_NEAR(c[4], 4.0 / 15 * std::sqrt(kPi), 1e-14);
  EXPECT_NEAR(c[8], 4.0 / 15 * std::sqrt(5.0 / 7) * std::sqrt(kPi), 1e-14);
}

TEST(SphericalHarmonics, FramePolynomial)
{
  // sum_i (a_i . v)^4 = 3/5 + s (D(R) x_ref) . Y(v), a_i the columns of R.
  std::mt19937 rng(4);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Quaterniond q = randomQuaternion(rng);
    const Eigen::Matrix3d R = mf::rotationMatrix(q);
    const SH9 y = mf::frameSH(q);
    for (int j = 0; j < 10; ++j) {
      const Eigen::Vector3d v = randomQuaternion(rng).vec().normalized();
      const double p = (R.transpose() * v).array().pow(4).sum();
      EXPECT_NEAR(p, 0.6 + mf::shPolynomialScale() * y.dot(mf::shBasis(v)), 1e-14);
    }
  }
}

// ---- generators ------------------------------------------------------------------------------
TEST(SphericalHarmonics, GeneratorAlgebra)
{
  const Matrix9d& Lx = mf::shGenerator(0);
  const Matrix9d& Ly = mf::shGenerator(1);
  const Matrix9d& Lz = mf::shGenerator(2);
  for (int a = 0; a < 3; ++a) {
    const Matrix9d& L = mf::shGenerator(a);
    EXPECT_EQ((L + L.transpose()).cwiseAbs().maxCoeff(), 0);
    std::mt19937 rng(a);
    const SH9 v = randomSH(rng, 1);
    EXPECT_LT((mf::applyGenerator(a, v) - L * v).norm(), 1e-14);
  }
  EXPECT_LT((Lx * Ly - Ly * Lx - Lz).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((Ly * Lz - Lz * Ly - Lx).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((Lz * Lx - Lx * Lz - Ly).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((Lx * Lx + Ly * Ly + Lz * Lz + 20 * Matrix9d::Identity()).cwiseAbs().maxCoeff(), 1e-13);
  // Spot entries of SH-FACTS s2.
  EXPECT_EQ(Lz(0, 8), 4);
  EXPECT_EQ(Lz(3, 5), 1);
  EXPECT_NEAR(Lx(3, 4), -std::sqrt(10.0), 1e-15);
  EXPECT_NEAR(Ly(4, 5), -std::sqrt(10.0), 1e-15);
  // Tangent metric of the variety at x_ref: (L_i x_ref).(L_j x_ref) = (20/3) I.
  Eigen::Matrix<double, 9, 3> T;
  for (int a = 0; a < 3; ++a)
    T.col(a) = mf::shGenerator(a) * mf::referenceSH();
  EXPECT_LT((T.transpose() * T - 20.0 / 3 * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
            1e-13);
  EXPECT_THROW(mf::shGenerator(3), mf::InputError);
}

TEST(SphericalHarmonics, GeneratorsExponentiateToTheQuadratureWigner)
{
  // expm(w . L) = D(Rodrigues(w)) with D from the definition (quadrature): ties generators and
  // basis.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 30; ++i) {
    Eigen::Vector3d w(u(rng), u(rng), u(rng));
    w *= kPi * u(rng) / std::max(1.0, w.norm());
    const Matrix9d E = expmOfGenerators(w);
    EXPECT_LT((E - wignerByQuadrature(rodrigues(w))).cwiseAbs().maxCoeff(), 1e-13);
  }
}

// ---- fast Wigner D ---------------------------------------------------------------------------
std::vector<Eigen::Quaterniond> testRotations()
{
  std::mt19937 rng(6);
  std::vector<Eigen::Quaterniond> qs;
  for (int i = 0; i < 300; ++i)
    qs.push_back(randomQuaternion(rng));
  qs.emplace_back(1, 0, 0, 0);
  // 180-degree turns about coordinate and random axes.
  qs.emplace_back(0, 1, 0, 0);
  qs.emplace_back(0, 0, 1, 0);
  qs.emplace_back(0, 0, 0, 1);
  for (int i = 0; i < 10; ++i) {
    const Eigen::Vector3d a = randomQuaternion(rng).vec().normalized();
    qs.emplace_back(0, a.x(), a.y(), a.z());
  }
  // beta within 1e-20 of 0 (x, y tiny) and of pi (w, z tiny): gimbal lock.
  for (double eps : {1e-20, 1e-12, 1e-8, 1e-110, 1e-160, 0.0}) {
    for (int i = 0; i < 5; ++i) {
      const Eigen::Quaterniond r = randomQuaternion(rng);
      Eigen::Quaterniond a(r.w(), eps * r.x(), eps * r.y(), r.z());
      Eigen::Quaterniond b(eps * r.w(), r.x(), r.y(), eps * r.z());
      a.normalize();
      b.normalize();
      qs.push_back(a);
      qs.push_back(b);
    }
  }
  return qs;
}

Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q)
{
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis();
}

TEST(SphericalHarmonics, FastWignerEqualsMatrixExponential)
{
  double err = 0;
  for (const auto& q : testRotations()) {
    const Matrix9d D = mf::wignerMatrix(q);
    err = std::max(err, (D - expmOfGenerators(rotationVector(q))).cwiseAbs().maxCoeff());
    // Orthogonal, same for -q and for a non-unit multiple, same from the matrix.
    EXPECT_LT((D.transpose() * D - Matrix9d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((mf::wignerMatrix(Eigen::Quaterniond(-q.coeffs())) - D).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((mf::wignerMatrix(Eigen::Quaterniond(2.5 * q.coeffs())) - D).cwiseAbs().maxCoeff(),
              1e-14);
    EXPECT_LT((mf::wignerMatrix(mf::rotationMatrix(q)) - D).cwiseAbs().maxCoeff(), 1e-14);
  }
  EXPECT_LT(err, 1e-14);
  // A few against the quadrature definition directly.
  std::mt19937 rng(7);
  for (int i = 0; i < 5; ++i) {
    const Eigen::Quaterniond q = randomQuaternion(rng);
    EXPECT_LT(
      (mf::wignerMatrix(q) - wignerByQuadrature(mf::rotationMatrix(q))).cwiseAbs().maxCoeff(),
      1e-13);
  }
  EXPECT_LT(
    (mf::wignerMatrix(Eigen::Quaterniond(1, 0, 0, 0)) - Matrix9d::Identity()).cwiseAbs().maxCoeff(),
    1e-16);
  EXPECT_THROW(mf::WignerD(Eigen::Quaterniond(0, 0, 0, 0)), mf::InputError);
  EXPECT_THROW(mf::WignerD(Eigen::Quaterniond(NAN, 0, 0, 1)), mf::InputError);
}

TEST(SphericalHarmonics, WignerFromEulerAnglesEqualsTheQuaternionForm)
{
  double err = 0;
  for (const auto& q : testRotations()) {
    const mf::WignerD D(q);
    const Eigen::Vector3d angles = D.eulerAngles();
    // R(q) = R_z(alpha) R_y(beta) R_z(gamma), beta in [0, pi].
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(angles[0], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(angles[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(angles[2], Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
    EXPECT_LT((R - mf::rotationMatrix(q)).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_GE(angles[1], 0.0);
    err = std::max(
      err, (mf::WignerD::fromEulerAngles(angles).matrix() - D.matrix()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(err, 1e-14);
}

TEST(SphericalHarmonics, FactorsXAndDz)
{
  Matrix9d X, XT, Z;
  const double a = 0.7;
  for (int c = 0; c < 9; ++c) {
    SH9 e = SH9::Zero();
    e[c] = 1;
    X.col(c) = mf::applyX(e);
    XT.col(c) = mf::applyXTranspose(e);
    Z.col(c) = mf::applyWignerZ(a, e);
  }
  EXPECT_LT((X - expmOfGenerators(Eigen::Vector3d(kPi / 2, 0, 0))).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((XT - X.transpose()).cwiseAbs().maxCoeff(), 0.5e-16);
  EXPECT_LT((Z - expmOfGenerators(Eigen::Vector3d(0, 0, a))).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ((X.array() != 0).count(), 21);
  // D(R_y(b)) = X^T Dz(b) X.
  Matrix9d Y;
  for (int c = 0; c < 9; ++c) {
    SH9 e = SH9::Zero();
    e[c] = 1;
    Y.col(c) = mf::applyXTranspose(mf::applyWignerZ(a, mf::applyX(e)));
  }
  EXPECT_LT((Y - expmOfGenerators(Eigen::Vector3d(0, a, 0))).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(SphericalHarmonics, WignerIsAHomomorphism)
{
  std::mt19937 rng(8);
  const std::vector<Eigen::Quaterniond> qs = testRotations();
  for (int i = 0; i < 300; ++i) {
    const Eigen::Quaterniond q1 = qs[rng() % qs.size()], q2 = qs[rng() % qs.size()];
    const Matrix9d D12 = mf::wignerMatrix(q1 * q2);
    EXPECT_LT((D12 - mf::wignerMatrix(q1) * mf::wignerMatrix(q2)).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT(
      (mf::wignerMatrix(q1.conjugate()) - mf::wignerMatrix(q1).transpose()).cwiseAbs().maxCoeff(),
      1e-14);
    const SH9 v = randomSH(rng, 1);
    const mf::WignerD D(q1);
    EXPECT_LT((D.apply(v) - D.matrix() * v).norm(), 1e-14);
    EXPECT_LT((D.applyTranspose(v) - D.matrix().transpose() * v).norm(), 1e-14);
    EXPECT_LT((mf::applyWigner(q1, v) - D.apply(v)).norm(), 1e-15);
    EXPECT_LT((mf::applyWignerTranspose(q1, v) - D.applyTranspose(v)).norm(), 1e-15);
    EXPECT_LT((D.frameSH() - D.apply(mf::referenceSH())).norm(), 1e-15);
    EXPECT_LT((mf::frameSH(q1) - D.frameSH()).norm(), 1e-15);
  }
}

TEST(SphericalHarmonics, OctahedralStabiliser)
{
  const std::vector<Eigen::Matrix3d> G = octahedralGroup();
  ASSERT_EQ(G.size(), 24u);
  for (const auto& g : G)
    EXPECT_LT((mf::wignerMatrix(g) * mf::referenceSH() - mf::referenceSH()).norm(), 2e-15);
  // Rotation about a frame axis by t moves the frame by |.|^2 = (5/6)(1 - cos 4t), for any R.
  std::mt19937 rng(9);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Quaterniond q = randomQuaternion(rng);
    const double t = 0.05 * i;
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Vector3d w = Eigen::Vector3d::Zero();
      w[axis] = t;
      const SH9 d = mf::frameSH(q * mf::quaternionExp(w)) - mf::frameSH(q);
      EXPECT_NEAR(d.squaredNorm(), 5.0 / 6 * (1 - std::cos(4 * t)), 1e-14);
    }
    // and the distance depends on R1^T R2 only (left-invariance).
    const Eigen::Quaterniond a = randomQuaternion(rng), b = randomQuaternion(rng);
    EXPECT_NEAR((mf::frameSH(q * a) - mf::frameSH(q * b)).norm(),
                (mf::frameSH(a) - mf::frameSH(b)).norm(),
                1e-14);
  }
}

// ---- projection ------------------------------------------------------------------------------
TEST(SphericalHarmonics, SeedsCoverTheFundamentalZone)
{
  ASSERT_EQ(mf::octahedralSeedCount(), 93);
  const double t = std::tan(kPi / 8);
  for (int k = 0; k < 93; ++k) {
    const Eigen::Quaterniond& q = mf::octahedralSeed(k);
    EXPECT_NEAR(q.norm(), 1, 1e-15);
    const Eigen::Vector3d r = q.vec() / q.w(); // Rodrigues vector
    EXPECT_LE(r.lpNorm<1>(), 1 + 1e-12);
    EXPECT_LE(r.lpNorm<Eigen::Infinity>(), t + 1e-12);
  }
  EXPECT_THROW(mf::octahedralSeed(93), mf::InputError);
}

TEST(SphericalHarmonics, ProjectionOfAFrameReturnsItsRotation)
{
  std::mt19937 rng(10);
  double err = 0;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Quaterniond q = randomQuaternion(rng);
    const SH9 y = mf::frameSH(q);
    const mf::OctahedralProjection p = mf::projectOctahedral(y);
    err = std::max(err, distanceModO(mf::rotationMatrix(p.rotation), mf::rotationMatrix(q)));
    EXPECT_LT((p.sh - y).norm(), 1e-12);
    EXPECT_NEAR(p.value, 1, 1e-14);
    EXPECT_LT(p.gradientNorm, 1e-12);
    EXPECT_LT((mf::frameSH(p.rotation) - p.sh).norm(), 4e-15);
  }
  EXPECT_LT(err, 1e-10);
  // Scaling q by a positive factor does not change the frame.
  const SH9 y = mf::frameSH(randomQuaternion(rng));
  EXPECT_LT((mf::projectOctahedral(7.5 * y).sh - y).norm(), 1e-12);
}

// Brute-force reference: Newton from the 93 seeds and 100 random rotations, 20 iterations each.
double bruteForceValue(const SH9& q, std::mt19937& rng)
{
  mf::NewtonOptions opt;
  opt.maxIterations = 20;
  double best = -1e300;
  for (int k = 0; k < 93; ++k)
    best = std::max(best, mf::refineOctahedral(q, mf::octahedralSeed(k), opt).value);
  for (int k = 0; k < 100; ++k)
    best = std::max(best, mf::refineOctahedral(q, randomQuaternion(rng), opt).value);
  return best;
}

// Independent local optimality check with the expm-built D: F(exp[w] R) <= F(R) for small w
// and a vanishing first derivative.
void expectLocalMaximum(const SH9& q, const mf::OctahedralProjection& p)
{
  const Eigen::Matrix3d R = mf::rotationMatrix(p.rotation);
  const SH9 y = expmOfGenerators(rotationVector(p.rotation)) * mf::referenceSH();
  const double F = q.dot(y);
  EXPECT_NEAR(F, p.value, 1e-13 * q.norm());
  for (int a = 0; a < 3; ++a) {
    // dF/dw_a = q . L_a y at w = 0, with y from expm.
    EXPECT_LT(std::abs(q.dot(mf::shGenerator(a) * y)), 1e-11 * q.norm());
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    w[a] = 1e-3;
    const double Fp = q.dot(wignerByQuadrature(rodrigues(w) * R) * mf::referenceSH());
    const double Fm = q.dot(wignerByQuadrature(rodrigues(-w) * R) * mf::referenceSH());
    EXPECT_LT(Fp, F);
    EXPECT_LT(Fm, F);
  }
}

struct ProjectionStats
{
  int failures = 0;
  double worstLoss = 0;
};

ProjectionStats compareWithBruteForce(int count,
                                      double sigma,
                                      int seeds,
                                      unsigned seed,
                                      bool unitRandom)
{
  std::mt19937 rng(seed);
  ProjectionStats s;
  for (int i = 0; i < count; ++i) {
    SH9 q;
    if (unitRandom)
      q = randomSH(rng, 1).normalized();
    else
      q = mf::frameSH(randomQuaternion(rng)) + randomSH(rng, sigma);
    const mf::OctahedralProjection p = mf::projectOctahedral(q, seeds);
    EXPECT_LT(p.gradientNorm, 1e-11 * q.norm());
    EXPECT_NEAR((mf::frameSH(p.rotation) - p.sh).norm(), 0, 4e-15);
    const double ref = bruteForceValue(q, rng);
    EXPECT_LE(p.value, ref + 1e-12);
    if (p.value < ref - 1e-6) {
      ++s.failures;
      s.worstLoss = std::max(s.worstLoss, ref - p.value);
    }
    if (i < 3)
      expectLocalMaximum(q, p);
  }
  return s;
}

TEST(SphericalHarmonics, PerturbedFramesProjectToTheNearest)
{
  // SH-FACTS s4: 0 failures of the top-2 projection for sigma = 0.1 and 0.3.
  for (double sigma : {0.1, 0.3}) {
    const ProjectionStats s = compareWithBruteForce(400, sigma, 2, 11, false);
    EXPECT_EQ(s.failures, 0) << "sigma " << sigma << ", worst loss " << s.worstLoss;
  }
}

TEST(SphericalHarmonics, FarInputsProjectToTheNearestWithThreeSeeds)
{
  // Random unit q (far from the variety): SH-FACTS measured 0 % failures for top-3 (N = 4000)
  // and 0.07-0.15 % for top-2/top-1; here top-3 must not fail on 400 inputs.
  const ProjectionStats s = compareWithBruteForce(400, 0, 3, 12, true);
  EXPECT_EQ(s.failures, 0) << "worst loss " << s.worstLoss;
}

TEST(SphericalHarmonics, ProjectionTypicalIterationCount)
{
  // Quadratic convergence: 4-5 Newton iterations per seed on average (SH-FACTS s4).
  std::mt19937 rng(13);
  int total = 0;
  const int n = 500;
  for (int i = 0; i < n; ++i) {
    const SH9 q = mf::frameSH(randomQuaternion(rng)) + randomSH(rng, 0.3);
    total += mf::projectOctahedral(q, 1).iterations;
  }
  EXPECT_LT(double(total) / n, 7.0);
  EXPECT_GT(double(total) / n, 1.0);
}

TEST(SphericalHarmonics, ProjectionBadInput)
{
  SH9 q = SH9::Ones();
  q[3] = NAN;
  EXPECT_THROW(mf::projectOctahedral(q), mf::InputError);
  EXPECT_THROW(mf::projectOctahedral(SH9::Ones(), 0), mf::InputError);
  EXPECT_THROW(mf::projectOctahedral(SH9::Ones(), 94), mf::InputError);
  EXPECT_THROW(mf::projectOctahedralWarm(q, Eigen::Quaterniond::Identity()), mf::InputError);
  q[3] = INFINITY;
  EXPECT_THROW(mf::refineOctahedral(q, Eigen::Quaterniond::Identity()), mf::InputError);
  mf::WarmStartOptions bad;
  bad.maxSteps = -1;
  EXPECT_THROW(mf::projectOctahedralWarm(SH9::Ones(), Eigen::Quaterniond::Identity(), bad),
               mf::InputError);
  // q = 0: every frame is nearest; a valid frame comes back.
  const mf::OctahedralProjection p = mf::projectOctahedral(SH9::Zero());
  EXPECT_LT((p.sh - mf::referenceSH()).norm(), 1e-15);
}

// ---- warm start ------------------------------------------------------------------------------
TEST(SphericalHarmonics, WarmStartEqualsColdResult)
{
  std::mt19937 rng(14);
  const std::vector<Eigen::Matrix3d> G = octahedralGroup();
  mf::WarmStartOptions tight;
  tight.maxSteps = 4;
  tight.acceptGradient = 1e-12;
  int accepted = 0, quickAccepted = 0;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    const SH9 q = mf::frameSH(randomQuaternion(rng)) + randomSH(rng, 0.2);
    const mf::OctahedralProjection cold = mf::projectOctahedral(q);
    // Start: the cold answer moved by 0.02 rad, in an arbitrary representative R G.
    std::normal_distribution<double> n01(0, 1);
    const Eigen::Vector3d w = 0.02 * Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    const Eigen::Quaterniond start =
      mf::quaternionExp(w) * cold.rotation * mf::quaternionFromMatrix(G[rng() % 24]);
    const mf::OctahedralProjection warm = mf::projectOctahedralWarm(q, start, tight);
    accepted += warm.warmAccepted;
    EXPECT_LT((warm.sh - cold.sh).norm(), 1e-10);
    EXPECT_LT(distanceModO(mf::rotationMatrix(warm.rotation), mf::rotationMatrix(cold.rotation)),
              1e-10);
    EXPECT_NEAR(warm.value, cold.value, 1e-13);
    // Default options (two steps, |g| <= 1e-6 |q|): mostly accepted (an ill-conditioned maximum,
    // i.e. a small Hessian eigenvalue, converges slower and falls back), with a rotation error of
    // at most ~|g| / |lambda_min(H)| and a value error of ~|g|^2 / |lambda|.
    const mf::OctahedralProjection quick = mf::projectOctahedralWarm(q, start);
    quickAccepted += quick.warmAccepted;
    if (quick.warmAccepted) {
      EXPECT_LE(quick.iterations, 2);
      EXPECT_LE(quick.gradientNorm, 1e-6 * q.norm());
    }
    EXPECT_LT((quick.sh - cold.sh).norm(), 1e-6);
    EXPECT_NEAR(quick.value, cold.value, 1e-12);
  }
  EXPECT_GE(quickAccepted, n - 5);
  EXPECT_EQ(accepted, n);
}

TEST(SphericalHarmonics, WarmStartFollowsASlowlyChangingInput)
{
  // An MBO-like sequence: q drifts slowly; each projection warm-starts from the previous rotation.
  std::mt19937 rng(15);
  SH9 q = mf::frameSH(randomQuaternion(rng)) + randomSH(rng, 0.2);
  Eigen::Quaterniond previous = mf::projectOctahedral(q).rotation;
  int accepted = 0;
  for (int i = 0; i < 200; ++i) {
    q += randomSH(rng, 0.003);
    const mf::OctahedralProjection warm = mf::projectOctahedralWarm(q, previous);
    const mf::OctahedralProjection cold = mf::projectOctahedral(q, 3);
    accepted += warm.warmAccepted;
    EXPECT_NEAR(warm.value, cold.value, 1e-12);
    previous = warm.rotation;
  }
  EXPECT_GT(accepted, 190);
}

TEST(SphericalHarmonics, PoorWarmStartFallsBackToSeeds)
{
  std::mt19937 rng(16);
  int fallbacks = 0;
  for (int i = 0; i < 300; ++i) {
    const SH9 q = mf::frameSH(randomQuaternion(rng)) + randomSH(rng, 0.1);
    const mf::OctahedralProjection cold = mf::projectOctahedral(q);
    // An unrelated start: usually far from the maximum (poor), sometimes in its basin.
    const mf::OctahedralProjection warm = mf::projectOctahedralWarm(q, randomQuaternion(rng));
    fallbacks += !warm.warmAccepted;
    EXPECT_GE(warm.value, cold.value - 1e-13);
    EXPECT_LT((warm.sh - cold.sh).norm(), 1e-8);
  }
  EXPECT_GT(fallbacks, 150);
}

// ---- boundary-aligned frames -----------------------------------------------------------------
std::vector<Eigen::Vector3d> testNormals()
{
  std::vector<Eigen::Vector3d> ns = {{0, 0, 1},
                                     {0, 0, -1},
                                     {1, 0, 0},
                                     {-1, 0, 0},
                                     {0, 1, 0},
                                     {0, -1, 0},
                                     {1, 1, 1},
                                     {1e-17, 0, 1},
                                     {0, 1e-12, -1}};
  std::mt19937 rng(17);
  for (int i = 0; i < 40; ++i)
    ns.push_back(randomQuaternion(rng).vec());
  return ns;
}

TEST(SphericalHarmonics, AlignedFamilyHasTheNormalAsAxis)
{
  std::mt19937 rng(18);
  for (const auto& n0 : testNormals()) {
    const Eigen::Vector3d n = n0.normalized();
    const mf::AlignedProjector P(n0);
    EXPECT_LT((P.normal() - n).norm(), 1e-16);
    for (double t : {0.0, 0.3, -0.7, 1.9}) {
      const Eigen::Matrix3d R = mf::rotationMatrix(P.rotation(t));
      EXPECT_LT((R.col(2) - n).norm(), 4e-15);
      EXPECT_LT((P.frameSH(t) - mf::frameSH(P.rotation(t))).norm(), 4e-15);
      // B_n(t) = D(R_n)(sqrt(7/12) e0 + sqrt(5/12)(cos 4t e+4 + sin 4t e-4)).
      SH9 e = SH9::Zero();
      e[4] = std::sqrt(7.0 / 12);
      e[8] = std::sqrt(5.0 / 12) * std::cos(4 * t);
      e[0] = std::sqrt(5.0 / 12) * std::sin(4 * t);
      EXPECT_LT((P.wigner().apply(e) - P.frameSH(t)).norm(), 4e-15);
    }
    // Every frame having +-n as any axis is in the family: R = R_n R_z(t) G.
    for (const auto& g : octahedralGroup()) {
      const Eigen::Matrix3d R = mf::rotationMatrix(P.rotation(0.37)) * g;
      const mf::AlignedProjection p = P.project(mf::wignerMatrix(R) * mf::referenceSH());
      EXPECT_LT((p.sh - mf::wignerMatrix(R) * mf::referenceSH()).norm(), 1e-14);
      EXPECT_NEAR(p.value, 1, 1e-14);
    }
  }
  EXPECT_THROW(mf::AlignedProjector(Eigen::Vector3d::Zero()), mf::InputError);
  EXPECT_THROW(mf::AlignedProjector(Eigen::Vector3d(NAN, 0, 1)), mf::InputError);
}

TEST(SphericalHarmonics, AlignedProjectionIsTheNearestAlignedFrame)
{
  std::mt19937 rng(19);
  const std::vector<Eigen::Vector3d> ns = testNormals();
  for (int i = 0; i < 150; ++i) {
    const Eigen::Vector3d n = ns[i % ns.size()];
    const SH9 q = mf::frameSH(randomQuaternion(rng)) + randomSH(rng, 0.3);
    const mf::AlignedProjection p = mf::projectAligned(q, n);
    const mf::AlignedProjector P(n);
    EXPECT_NEAR(p.value, q.dot(p.sh), 1e-15);
    EXPECT_LT((p.sh - P.frameSH(p.angle)).norm(), 1e-15);
    EXPECT_NEAR(p.sh.norm(), 1, 4e-15);
    EXPECT_GT(p.angle, -kPi / 4 - 1e-15);
    EXPECT_LE(p.angle, kPi / 4 + 1e-15);
    // Stationary: dF/dt = q . D(R_n) L_z D(R_z(t)) x_ref = 0.
    const Matrix9d Dn = P.wigner().matrix();
    const SH9 dB = Dn * mf::shGenerator(2) * mf::applyWignerZ(p.angle, mf::referenceSH());
    EXPECT_LT(std::abs(q.dot(dB)), 1e-14);
    // Not beaten by a dense search over t (period pi/2).
    double best = -1e300;
    for (int k = 0; k < 20000; ++k)
      best = std::max(best, q.dot(P.frameSH(kPi / 2 * k / 20000.0)));
    EXPECT_GE(p.value, best - 1e-15);
    EXPECT_LT(p.value - best, 1e-6);
    // Idempotent.
    EXPECT_LT((P.project(p.sh).sh - p.sh).norm(), 1e-14);
  }
  // No aligned component (c = 0 up to round-off): every t is optimal with the same value
  // sqrt(7/12); some valid aligned frame comes back.
  const mf::AlignedProjector P(Eigen::Vector3d(0, 0, 1));
  SH9 q = SH9::Zero();
  q[4] = 1;
  const mf::AlignedProjection p = P.project(q);
  EXPECT_NEAR(p.value, std::sqrt(7.0 / 12), 1e-15);
  EXPECT_LT((p.sh - P.frameSH(p.angle)).norm(), 4e-15);
  EXPECT_LT((mf::rotationMatrix(p.rotation).col(2) - Eigen::Vector3d(0, 0, 1)).norm(), 4e-15);
  q[2] = NAN;
  EXPECT_THROW(P.project(q), mf::InputError);
}
} // namespace
