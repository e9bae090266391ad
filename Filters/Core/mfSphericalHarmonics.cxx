#include "mfSphericalHarmonics.h"

#include "mfError.h"
#include "mfWignerFactors.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace mf {
namespace {
constexpr double Pi = 3.14159265358979323846;

void requireFinite(const SH9& q, const char* what)
{
  if (!q.allFinite()) {
    std::ostringstream msg;
    msg << what << ": the 9-vector has a non-finite component (" << q.transpose() << ")";
    throw InputError(msg.str());
  }
}

// ---- Euler phases ----------------------------------------------------------------------------
// The factors and phases of mfWignerFactors.h in double (the batched D(R) v of mfWignerBatch.cxx
// runs the same code in SIMD lanes).
using wigner::S14_4;
using wigner::S2_4;
using wigner::S35_8;
using wigner::S5_4;
using wigner::S7_4;
inline void powers(double c, double s, double* C, double* S)
{
  wigner::powers<double>(c, s, C, S);
}
inline void dz(const double* C, const double* S, const double* in, double* out)
{
  wigner::dz<double>(C, S, in, out);
}
inline void dzT(const double* C, const double* S, const double* in, double* out)
{
  wigner::dzT<double>(C, S, in, out);
}
inline void xMul(const double* v, double* o)
{
  wigner::xMul<double>(v, o);
}
inline void xTMul(const double* v, double* o)
{
  wigner::xTMul<double>(v, o);
}

// ZYZ angles of R(q) = R_z(alpha) R_y(beta) R_z(gamma) as unit complex numbers, trig-free
// (SH-FACTS s3): rho1 = |w + iz| = cos(beta/2), rho2 = |y - ix| = sin(beta/2),
// u = e^{i(alpha+gamma)/2}, v = e^{i(alpha-gamma)/2}. When rho1 or rho2 vanishes (beta = pi or 0)
// only alpha - gamma or alpha + gamma is determined and the missing phase is set to 1, which is
// exactly the gimbal-lock freedom, so D stays exact there.
inline void eulerPhases(const Eigen::Quaterniond& q, double C[3][4], double S[3][4])
{
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double r1sq = w * w + z * z;
  const double r2sq = x * x + y * y;
  const double nsq = r1sq + r2sq;
  if (!(nsq > 0 && nsq < std::numeric_limits<double>::infinity())) {
    std::ostringstream msg;
    msg << "Wigner matrix: the quaternion (" << w << ", " << x << ", " << y << ", " << z
        << ") is zero or not finite";
    throw InputError(msg.str());
  }
  const double inv = 1 / nsq;
  const double pp = r1sq * r2sq;
  if (pp > 1e-200) {
    // Generic case, one sqrt (mfWignerFactors.h).
    wigner::genericPhases<double>(w, x, y, z, r1sq, r2sq, inv, std::sqrt(pp), C, S);
    return;
  }
  // beta within ~1e-100 of 0 or pi (the product above would lose precision in the subnormal
  // range): u and v separately, with the missing one set to 1; hypot keeps rho exact even where
  // rho^2 is subnormal.
  const double r1 = std::hypot(w, z);
  const double r2 = std::hypot(x, y);
  double ur = 1, ui = 0, vr = 1, vi = 0;
  if (r1 > 0) {
    ur = w / r1;
    ui = z / r1;
  }
  if (r2 > 0) {
    vr = y / r2;
    vi = -x / r2;
  }
  powers(ur * vr - ui * vi, ur * vi + ui * vr, C[0], S[0]);
  powers((r1sq - r2sq) * inv, 2 * r1 * r2 * inv, C[1], S[1]);
  powers(ur * vr + ui * vi, ui * vr - ur * vi, C[2], S[2]);
}

constexpr double XrefA = 0.763762615825973334431341198954; // sqrt(7/12), coefficient of e_0
constexpr double XrefB = 0.645497224367902814196544233297; // sqrt(5/12), coefficient of e_+4

// D(R) x_ref from phases: Dz(gamma) x_ref = a e_0 + b (cos 4g e_+4 + sin 4g e_-4).
inline void frameFromPhases(const double C[3][4], const double S[3][4], double* out)
{
  double a[9] = {XrefB * S[2][3], 0, 0, 0, XrefA, 0, 0, 0, XrefB * C[2][3]};
  double b[9];
  xMul(a, b);
  dz(C[1], S[1], b, a);
  xTMul(a, b);
  dz(C[0], S[0], b, out);
}

// ---- generators ------------------------------------------------------------------------------
// (L v) for the antisymmetric pairs of SH-FACTS s2 (L[r][c] = value, L[c][r] = -value), written
// out so that they compile to straight-line code with no temporaries.
constexpr double R2 = 1.41421356237309504880168872421;   // sqrt(2)
constexpr double R72 = 1.87082869338697069279187436616;  // sqrt(7/2)
constexpr double R3_2 = 2.12132034355964257320253308631; // 3/sqrt(2)
constexpr double R10 = 3.16227766016837933199889354443;  // sqrt(10)

// L_x: [0,7] = -sqrt2, [1,6] = -sqrt(7/2), [1,8] = -sqrt2, [2,5] = -3/sqrt2, [2,7] = -sqrt(7/2),
// [3,4] = -sqrt10, [3,6] = -3/sqrt2.
inline void lxMul(const double* v, double* o)
{
  o[0] = -R2 * v[7];
  o[1] = -R72 * v[6] - R2 * v[8];
  o[2] = -R3_2 * v[5] - R72 * v[7];
  o[3] = -R10 * v[4] - R3_2 * v[6];
  o[4] = R10 * v[3];
  o[5] = R3_2 * v[2];
  o[6] = R72 * v[1] + R3_2 * v[3];
  o[7] = R2 * v[0] + R72 * v[2];
  o[8] = R2 * v[1];
}

// L_y: [0,1] = sqrt2, [1,2] = sqrt(7/2), [2,3] = 3/sqrt2, [4,5] = -sqrt10, [5,6] = -3/sqrt2,
// [6,7] = -sqrt(7/2), [7,8] = -sqrt2.
inline void lyMul(const double* v, double* o)
{
  o[0] = R2 * v[1];
  o[1] = R72 * v[2] - R2 * v[0];
  o[2] = R3_2 * v[3] - R72 * v[1];
  o[3] = -R3_2 * v[2];
  o[4] = -R10 * v[5];
  o[5] = -R3_2 * v[6] + R10 * v[4];
  o[6] = -R72 * v[7] + R3_2 * v[5];
  o[7] = -R2 * v[8] + R72 * v[6];
  o[8] = R2 * v[7];
}

// L_z: [-m, +m] = m.
inline void lzMul(const double* v, double* o)
{
  o[0] = 4 * v[8];
  o[1] = 3 * v[7];
  o[2] = 2 * v[6];
  o[3] = v[5];
  o[4] = 0;
  o[5] = -v[3];
  o[6] = -2 * v[2];
  o[7] = -3 * v[1];
  o[8] = -4 * v[0];
}

using Matrix93 = Eigen::Matrix<double, 9, 3>;

// Columns L_x v, L_y v, L_z v.
inline void generatorColumns(const double* v, Matrix93& out)
{
  lxMul(v, out.col(0).data());
  lyMul(v, out.col(1).data());
  lzMul(v, out.col(2).data());
}

// ---- seeds -----------------------------------------------------------------------------------
struct SeedTable
{
  std::array<Eigen::Quaterniond, 93> rotations;
  Eigen::Matrix<double, 9, 93> sh; // column k = D(seed k) x_ref
  SeedTable()
  {
    const double t = std::sqrt(2.0) - 1; // tan(pi/8): the O fundamental zone |r|_inf <= t ...
    int k = 0;
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j)
        for (int l = -2; l <= 2; ++l) {
          if (std::abs(i) + std::abs(j) + std::abs(l) > 4) // ... cut by |r|_1 <= 1
            continue;
          const Eigen::Vector3d r(i * t / 2, j * t / 2, l * t / 2);
          const double n = std::sqrt(1 + r.squaredNorm());
          rotations[k] = Eigen::Quaterniond(1 / n, r.x() / n, r.y() / n, r.z() / n);
          sh.col(k) = mf::frameSH(rotations[k]);
          ++k;
        }
  }
};

const SeedTable& seedTable()
{
  static const SeedTable table;
  return table;
}

// ---- Newton ----------------------------------------------------------------------------------
// Per-input constants: Lq = [L_x q, L_y q, L_z q]. By antisymmetry g_k = q.(L_k y) = -(L_k q).y,
// and H_kl = -1/2 [(L_k q).(L_l y) + (L_l q).(L_k y)] = -1/2 (M + M^T)_kl with M = Lq^T Ly.
struct ProjectionProblem
{
  SH9 q;
  double qnorm;
  Matrix93 Lq;

  explicit ProjectionProblem(const SH9& input) : q(input), qnorm(input.norm())
  {
    generatorColumns(q.data(), Lq);
  }
};

struct NewtonResult
{
  Eigen::Quaterniond rotation;
  SH9 y;
  double F;
  double gnorm;
  int iterations;
  bool startConcave; // the first Hessian was negative definite with margin
};

// LDL^T of a symmetric 3x3 matrix; false unless every pivot is positive (i.e. A is positive
// definite). Solves A x = b when it succeeds.
inline bool ldltSolve(const Eigen::Matrix3d& A, const Eigen::Vector3d& b, Eigen::Vector3d* x)
{
  const double d0 = A(0, 0);
  if (!(d0 > 0))
    return false;
  const double l10 = A(1, 0) / d0, l20 = A(2, 0) / d0;
  const double d1 = A(1, 1) - l10 * l10 * d0;
  if (!(d1 > 0))
    return false;
  const double l21 = (A(2, 1) - l20 * l10 * d0) / d1;
  const double d2 = A(2, 2) - l20 * l20 * d0 - l21 * l21 * d1;
  if (!(d2 > 0))
    return false;
  if (x) {
    const double z0 = b[0], z1 = b[1] - l10 * z0, z2 = b[2] - l20 * z0 - l21 * z1;
    const double y2 = z2 / d2, y1 = z1 / d1 - l21 * y2, y0 = z0 / d0 - l10 * y1 - l20 * y2;
    *x = Eigen::Vector3d(y0, y1, y2);
  }
  return true;
}

NewtonResult newton(const ProjectionProblem& P,
                    const Eigen::Quaterniond& start,
                    int maxIterations,
                    double gradientTolerance)
{
  NewtonResult r;
  r.rotation = normalizedQuaternion(start);
  r.y = frameSH(r.rotation);
  r.F = P.q.dot(r.y);
  r.iterations = 0;
  r.startConcave = false;
  const double delta = 0.01 * P.qnorm;  // eigenvalue floor of SH-FACTS s4
  const double slack = 1e-14 * P.qnorm; // round-off slack of the Armijo test (pitfall 4)
  for (int it = 0;; ++it) {
    const Eigen::Vector3d g = -(P.Lq.transpose() * r.y);
    r.gnorm = g.norm();
    r.iterations = it;
    if (r.gnorm < gradientTolerance * P.qnorm || it >= maxIterations)
      break;
    Matrix93 Ly;
    generatorColumns(r.y.data(), Ly);
    const Eigen::Matrix3d M = P.Lq.transpose() * Ly;
    const Eigen::Matrix3d H = -0.5 * (M + M.transpose());
    // Ascent direction w = V diag(1 / max(|lambda|, delta)) V^T g. Near a maximum -H is positive
    // definite with every eigenvalue above delta; then the formula is exactly (-H)^-1 g, which a
    // 3x3 LDL^T gives without an eigen-decomposition.
    Eigen::Vector3d w;
    const Eigen::Matrix3d A = -H;
    const bool concave =
      ldltSolve(A - delta * Eigen::Matrix3d::Identity(), g, nullptr) && ldltSolve(A, g, &w);
    if (it == 0)
      r.startConcave = concave;
    if (!concave) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(H);
      const Eigen::Vector3d lambda = eig.eigenvalues();
      Eigen::Vector3d c = eig.eigenvectors().transpose() * g;
      for (int k = 0; k < 3; ++k)
        c[k] /= std::max(std::abs(lambda[k]), delta);
      w = eig.eigenvectors() * c;
    }
    const double wn = w.norm();
    if (wn > 0.5)
      w *= 0.5 / wn;
    const double slope = g.dot(w);
    // Armijo backtracking on F(exp[t w] R).
    double t = 1;
    bool accepted = false;
    for (int ls = 0; ls < 40; ++ls) {
      // No renormalisation per step: exp(tw) is unit to round-off, the drift over <= 15 steps
      // stays ~1e-15 and frameSH() only uses the direction of the quaternion.
      const Eigen::Quaterniond trial = quaternionExp(t * w) * r.rotation;
      const SH9 yt = frameSH(trial);
      const double Ft = P.q.dot(yt);
      if (Ft >= r.F + 1e-4 * t * slope - slack) {
        r.rotation = trial;
        r.y = yt;
        r.F = Ft;
        accepted = true;
        break;
      }
      t *= 0.5;
    }
    if (!accepted) {
      r.iterations = it + 1;
      break; // no ascent left at round-off level: r is as good as it gets
    }
  }
  r.rotation = normalizedQuaternion(r.rotation);
  return r;
}

OctahedralProjection toProjection(const NewtonResult& r, int iterations)
{
  OctahedralProjection p;
  p.rotation = canonicalQuaternion(r.rotation);
  p.sh = r.y;
  p.value = r.F;
  p.gradientNorm = r.gnorm;
  p.iterations = iterations;
  return p;
}

OctahedralProjection identityProjection()
{
  OctahedralProjection p;
  p.sh = referenceSH();
  return p;
}

// Newton from the best `seeds` seeds and optionally one extra start; returns the best.
OctahedralProjection coldProjection(const ProjectionProblem& P,
                                    int seeds,
                                    const NewtonOptions& options,
                                    const Eigen::Quaterniond* extraStart,
                                    int extraIterations)
{
  const SeedTable& table = seedTable();
  const Eigen::Matrix<double, 93, 1> scores = table.sh.transpose() * P.q;
  // Indices of the `seeds` largest scores (insertion into a short sorted list).
  int best[93];
  int count = 0;
  for (int k = 0; k < 93; ++k) {
    int pos = count < seeds ? count++ : seeds;
    while (pos > 0 && scores[best[pos - 1]] < scores[k]) {
      if (pos < seeds)
        best[pos] = best[pos - 1];
      --pos;
    }
    if (pos < seeds)
      best[pos] = k;
  }
  NewtonResult bestResult;
  bestResult.F = -std::numeric_limits<double>::infinity();
  int total = 0;
  for (int s = 0; s < seeds; ++s) {
    const NewtonResult r =
      newton(P, table.rotations[best[s]], options.maxIterations, options.gradientTolerance);
    total += r.iterations;
    if (r.F > bestResult.F)
      bestResult = r;
  }
  if (extraStart) {
    const NewtonResult r = newton(P, *extraStart, extraIterations, options.gradientTolerance);
    total += r.iterations;
    if (r.F > bestResult.F)
      bestResult = r;
  }
  return toProjection(bestResult, total);
}

void checkNewtonOptions(const NewtonOptions& options)
{
  if (options.maxIterations < 0 || !(options.gradientTolerance >= 0)) {
    std::ostringstream msg;
    msg << "octahedral projection: maxIterations (" << options.maxIterations
        << ") and gradientTolerance (" << options.gradientTolerance << ") must be >= 0";
    throw InputError(msg.str());
  }
}
} // namespace

// ---------------------------------------------------------------------------------------------
SH9 shBasis(const Eigen::Vector3d& v)
{
  const double n = v.norm();
  if (!(n > 0 && n < std::numeric_limits<double>::infinity())) {
    std::ostringstream msg;
    msg << "shBasis: the direction (" << v.transpose() << ") is zero or not finite";
    throw InputError(msg.str());
  }
  const double x = v.x() / n, y = v.y() / n, z = v.z() / n;
  const double x2 = x * x, y2 = y * y, z2 = z * z;
  const double ip = 1 / Pi;
  SH9 Y;
  Y[0] = 0.75 * std::sqrt(35 * ip) * x * y * (x2 - y2);
  Y[1] = 0.75 * std::sqrt(17.5 * ip) * (3 * x2 - y2) * y * z;
  Y[2] = 0.75 * std::sqrt(5 * ip) * x * y * (7 * z2 - 1);
  Y[3] = 0.75 * std::sqrt(2.5 * ip) * y * z * (7 * z2 - 3);
  Y[4] = (3.0 / 16.0) * std::sqrt(ip) * (35 * z2 * z2 - 30 * z2 + 3);
  Y[5] = 0.75 * std::sqrt(2.5 * ip) * x * z * (7 * z2 - 3);
  Y[6] = 0.375 * std::sqrt(5 * ip) * (x2 - y2) * (7 * z2 - 1);
  Y[7] = 0.75 * std::sqrt(17.5 * ip) * (x2 - 3 * y2) * x * z;
  Y[8] = (3.0 / 16.0) * std::sqrt(35 * ip) * (x2 * x2 - 6 * x2 * y2 + y2 * y2);
  return Y;
}

const SH9& referenceSH()
{
  static const SH9 xref = [] {
    SH9 v = SH9::Zero();
    v[4] = XrefA;
    v[8] = XrefB;
    return v;
  }();
  return xref;
}

double shPolynomialScale()
{
  return 1.6 * std::sqrt(Pi / 21);
}

const Matrix9d& shGenerator(int axis)
{
  static const std::array<Matrix9d, 3> L = [] {
    std::array<Matrix9d, 3> m;
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 9; ++c) {
        SH9 e = SH9::Zero();
        e[c] = 1;
        m[a].col(c) = applyGenerator(a, e);
      }
    return m;
  }();
  if (axis < 0 || axis > 2)
    throw InputError("shGenerator: axis " + std::to_string(axis) + " is not 0, 1 or 2");
  return L[axis];
}

SH9 applyGenerator(int axis, const SH9& v)
{
  SH9 out;
  switch (axis) {
    case 0:
      lxMul(v.data(), out.data());
      return out;
    case 1:
      lyMul(v.data(), out.data());
      return out;
    case 2:
      lzMul(v.data(), out.data());
      return out;
    default:
      throw InputError("applyGenerator: axis " + std::to_string(axis) + " is not 0, 1 or 2");
  }
}

// ---------------------------------------------------------------------------------------------
WignerD::WignerD()
{
  for (int a = 0; a < 3; ++a)
    powers(1, 0, this->C[a], this->S[a]);
}

WignerD::WignerD(const Eigen::Quaterniond& q)
{
  eulerPhases(q, this->C, this->S);
}

WignerD::WignerD(const Eigen::Matrix3d& R)
{
  eulerPhases(quaternionFromMatrix(R), this->C, this->S);
}

WignerD WignerD::fromEulerAngles(const Eigen::Vector3d& angles)
{
  WignerD d;
  for (int a = 0; a < 3; ++a)
    powers(std::cos(angles[a]), std::sin(angles[a]), d.C[a], d.S[a]);
  return d;
}

Eigen::Vector3d WignerD::eulerAngles() const
{
  return Eigen::Vector3d(std::atan2(this->S[0][0], this->C[0][0]),
                         std::atan2(this->S[1][0], this->C[1][0]),
                         std::atan2(this->S[2][0], this->C[2][0]));
}

SH9 WignerD::apply(const SH9& v) const
{
  SH9 out;
  wigner::apply<double>(this->C, this->S, v.data(), out.data());
  return out;
}

SH9 WignerD::applyTranspose(const SH9& v) const
{
  SH9 out;
  wigner::applyTranspose<double>(this->C, this->S, v.data(), out.data());
  return out;
}

SH9 WignerD::frameSH() const
{
  SH9 out;
  frameFromPhases(this->C, this->S, out.data());
  return out;
}

Matrix9d WignerD::matrix() const
{
  // The factors applied to all 9 columns at once: every stage is a combination of rows, done on
  // contiguous row-major rows (vectorised) instead of 9 separate applications.
  using Rows = Eigen::Matrix<double, 9, 9, Eigen::RowMajor>;
  Rows a = Rows::Identity(), b;
  const auto dzRows = [](const double* C, const double* S, const Rows& in, Rows& out) {
    out.row(4) = in.row(4);
    for (int m = 1; m <= 4; ++m) {
      out.row(4 + m) = C[m - 1] * in.row(4 + m) - S[m - 1] * in.row(4 - m);
      out.row(4 - m) = S[m - 1] * in.row(4 + m) + C[m - 1] * in.row(4 - m);
    }
  };
  dzRows(this->C[2], this->S[2], a, b);
  a.row(0) = S14_4 * b.row(5) - S2_4 * b.row(7);
  a.row(2) = S2_4 * b.row(5) + S14_4 * b.row(7);
  a.row(5) = -S14_4 * b.row(0) - S2_4 * b.row(2);
  a.row(7) = S2_4 * b.row(0) - S14_4 * b.row(2);
  a.row(1) = -0.75 * b.row(1) + S7_4 * b.row(3);
  a.row(3) = S7_4 * b.row(1) + 0.75 * b.row(3);
  a.row(4) = 0.375 * b.row(4) + S5_4 * b.row(6) + S35_8 * b.row(8);
  a.row(6) = S5_4 * b.row(4) + 0.5 * b.row(6) - S7_4 * b.row(8);
  a.row(8) = S35_8 * b.row(4) - S7_4 * b.row(6) + 0.125 * b.row(8);
  dzRows(this->C[1], this->S[1], a, b);
  a.row(5) = S14_4 * b.row(0) + S2_4 * b.row(2);
  a.row(7) = -S2_4 * b.row(0) + S14_4 * b.row(2);
  a.row(0) = -S14_4 * b.row(5) + S2_4 * b.row(7);
  a.row(2) = -S2_4 * b.row(5) - S14_4 * b.row(7);
  a.row(1) = -0.75 * b.row(1) + S7_4 * b.row(3);
  a.row(3) = S7_4 * b.row(1) + 0.75 * b.row(3);
  a.row(4) = 0.375 * b.row(4) + S5_4 * b.row(6) + S35_8 * b.row(8);
  a.row(6) = S5_4 * b.row(4) + 0.5 * b.row(6) - S7_4 * b.row(8);
  a.row(8) = S35_8 * b.row(4) - S7_4 * b.row(6) + 0.125 * b.row(8);
  dzRows(this->C[0], this->S[0], a, b);
  return b;
}

SH9 applyWigner(const Eigen::Quaterniond& q, const SH9& v)
{
  return WignerD(q).apply(v);
}

SH9 applyWignerTranspose(const Eigen::Quaterniond& q, const SH9& v)
{
  return WignerD(q).applyTranspose(v);
}

SH9 frameSH(const Eigen::Quaterniond& q)
{
  double C[3][4], S[3][4];
  eulerPhases(q, C, S);
  SH9 out;
  frameFromPhases(C, S, out.data());
  return out;
}

Matrix9d wignerMatrix(const Eigen::Quaterniond& q)
{
  return WignerD(q).matrix();
}

Matrix9d wignerMatrix(const Eigen::Matrix3d& R)
{
  return WignerD(R).matrix();
}

SH9 applyWignerZ(double angle, const SH9& v)
{
  double C[4], S[4];
  powers(std::cos(angle), std::sin(angle), C, S);
  SH9 out;
  dz(C, S, v.data(), out.data());
  return out;
}

SH9 applyX(const SH9& v)
{
  SH9 out;
  xMul(v.data(), out.data());
  return out;
}

SH9 applyXTranspose(const SH9& v)
{
  SH9 out;
  xTMul(v.data(), out.data());
  return out;
}

// ---------------------------------------------------------------------------------------------
int octahedralSeedCount()
{
  return 93;
}

const Eigen::Quaterniond& octahedralSeed(int k)
{
  if (k < 0 || k >= 93)
    throw InputError("octahedralSeed: index " + std::to_string(k) + " is outside [0, 93)");
  return seedTable().rotations[k];
}

OctahedralProjection projectOctahedral(const SH9& q, int seeds, const NewtonOptions& options)
{
  requireFinite(q, "projectOctahedral");
  checkNewtonOptions(options);
  if (seeds < 1 || seeds > 93)
    throw InputError("projectOctahedral: seeds = " + std::to_string(seeds) + " is outside [1, 93]");
  const ProjectionProblem P(q);
  if (P.qnorm == 0)
    return identityProjection(); // every frame is equally near
  return coldProjection(P, seeds, options, nullptr, 0);
}

OctahedralProjection refineOctahedral(const SH9& q,
                                      const Eigen::Quaterniond& start,
                                      const NewtonOptions& options)
{
  requireFinite(q, "refineOctahedral");
  checkNewtonOptions(options);
  const ProjectionProblem P(q);
  const NewtonResult r = newton(P, start, options.maxIterations, options.gradientTolerance);
  return toProjection(r, r.iterations);
}

OctahedralProjection projectOctahedralWarm(const SH9& q,
                                           const Eigen::Quaterniond& previous,
                                           const WarmStartOptions& options)
{
  requireFinite(q, "projectOctahedralWarm");
  checkNewtonOptions(options.fallbackNewton);
  if (options.maxSteps < 0 || options.fallbackSeeds < 1 || options.fallbackSeeds > 93 ||
      !(options.acceptGradient >= 0) || !(options.maxRotation >= 0)) {
    std::ostringstream msg;
    msg << "projectOctahedralWarm: invalid options (maxSteps " << options.maxSteps
        << ", fallbackSeeds " << options.fallbackSeeds << ", acceptGradient "
        << options.acceptGradient << ", maxRotation " << options.maxRotation << ")";
    throw InputError(msg.str());
  }
  const ProjectionProblem P(q);
  if (P.qnorm == 0) {
    OctahedralProjection p;
    p.rotation = canonicalQuaternion(normalizedQuaternion(previous));
    p.sh = frameSH(p.rotation);
    p.warmAccepted = true;
    return p;
  }
  const NewtonResult warm =
    newton(P, previous, options.maxSteps, options.fallbackNewton.gradientTolerance);
  // Rotation angle between start and result <= maxRotation iff |<q_start, q_result>| >=
  // cos(maxRotation / 2) (both unit); the cos is kept per thread, as MBO projects every voxel
  // with the same options.
  thread_local double lastMaxRotation = 0, lastCos = 1;
  if (options.maxRotation != lastMaxRotation) {
    lastCos = std::cos(0.5 * std::min(options.maxRotation, Pi));
    lastMaxRotation = options.maxRotation;
  }
  const double overlap =
    std::abs(warm.rotation.coeffs().dot(previous.coeffs())) / previous.coeffs().norm();
  if (warm.startConcave && warm.gnorm <= options.acceptGradient * P.qnorm && overlap >= lastCos) {
    OctahedralProjection p = toProjection(warm, warm.iterations);
    p.warmAccepted = true;
    return p;
  }
  // Poor start: seeds, plus the warm point continued to convergence (never worse than either).
  OctahedralProjection p = coldProjection(P,
                                          options.fallbackSeeds,
                                          options.fallbackNewton,
                                          &warm.rotation,
                                          options.fallbackNewton.maxIterations);
  p.iterations += warm.iterations;
  return p;
}

// ---------------------------------------------------------------------------------------------
AlignedProjector::AlignedProjector(const Eigen::Vector3d& n)
{
  const double len = n.norm();
  if (!(len > 0 && len < std::numeric_limits<double>::infinity())) {
    std::ostringstream msg;
    msg << "aligned projection: the normal (" << n.transpose() << ") is zero or not finite";
    throw InputError(msg.str());
  }
  this->N = n / len;
  // R_n = R_z(phi) R_y(theta), trig-free: e^{i phi} = (n_x + i n_y)/rho (1 if rho = 0),
  // e^{i theta} = n_z + i rho. Its columns are (R_z(phi) e_x cos theta - e_z sin theta,
  // R_z(phi) e_y, n).
  const double rho = std::sqrt(this->N.x() * this->N.x() + this->N.y() * this->N.y());
  double cp = 1, sp = 0;
  if (rho > 0) {
    cp = this->N.x() / rho;
    sp = this->N.y() / rho;
  }
  const double ct = this->N.z(), st = rho;
  Eigen::Matrix3d R;
  R << cp * ct, -sp, cp * st, sp * ct, cp, sp * st, -st, 0, ct;
  R.col(2) = this->N; // exactly n (the product above equals it up to round-off)
  this->Qn = quaternionFromMatrix(R);
  const WignerD DRn(this->Qn);
  SH9 e = SH9::Zero();
  e[4] = XrefA;
  this->Offset = DRn.apply(e);
  e.setZero();
  e[8] = 1;
  this->Basis[0] = DRn.apply(e);
  e.setZero();
  e[0] = 1;
  this->Basis[1] = DRn.apply(e);
}

AlignedProjection AlignedProjector::project(const SH9& q) const
{
  requireFinite(q, "aligned projection");
  // q' = D(R_n)^T q; the aligned family is offset + sqrt(5/12)(c+ b0 + c- b1) on the unit circle
  // |c| = 1, whose nearest point to (q'_+4, q'_-4) is the normalised pair.
  const SH9 qp = WignerD(this->Qn).applyTranspose(q);
  const double cp = qp[8], cm = qp[0];
  const double cn = std::sqrt(cp * cp + cm * cm);
  AlignedProjection p;
  double c = 1, s = 0;
  if (cn > 0) {
    c = cp / cn;
    s = cm / cn;
    p.angle = std::atan2(cm, cp) / 4;
  }
  p.sh = this->Offset + XrefB * (c * this->Basis[0] + s * this->Basis[1]);
  p.rotation = this->rotation(p.angle);
  p.value = q.dot(p.sh);
  return p;
}

SH9 AlignedProjector::frameSH(double t) const
{
  return this->Offset +
         XrefB * (std::cos(4 * t) * this->Basis[0] + std::sin(4 * t) * this->Basis[1]);
}

Eigen::Quaterniond AlignedProjector::rotation(double t) const
{
  const Eigen::Quaterniond qz(std::cos(0.5 * t), 0, 0, std::sin(0.5 * t));
  return canonicalQuaternion(normalizedQuaternion(this->Qn * qz));
}

AlignedProjection projectAligned(const SH9& q, const Eigen::Vector3d& n)
{
  return AlignedProjector(n).project(q);
}
} // namespace mf
