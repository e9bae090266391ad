#ifndef mfSphericalHarmonics_h
#define mfSphericalHarmonics_h
// Degree-4 real spherical harmonics for octahedral frames (Huang et al. 2011), with the verified
// conventions of docs/SH-FACTS.md (read it before changing anything here):
//  * a frame is a rotation R (axes = columns, frame symmetry R ~ R G on the right, G in the
//    chiral octahedral group O); its 9-vector is SH(R) = D(R) x_ref;
//  * D(R) acts on functions by (D(R) f)(v) = f(R^T v), so D(R1 R2) = D(R1) D(R2), D(R^T) = D(R)^T;
//  * 9-vectors are indexed i = m + 4 (m = -4..4), real basis without the Condon-Shortley phase;
//  * quaternions are Eigen::Quaterniond, i.e. (w, x, y, z), Hamilton product, active rotation.
// Everything is VTK-free, allocation-free and thread-safe (the constant tables are function-local
// statics, initialised once). Cost figures are flop counts of the closed forms, see SH-FACTS s3.
#include "mfRotation.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mf {
using SH9 = Eigen::Matrix<double, 9, 1>;
using Matrix9d = Eigen::Matrix<double, 9, 9>;

// ---------------------------------------------------------------------------------------------
// Basis, reference vector, generators

/// Y_{4,m}(v / |v|), m = -4..4 at index m + 4 (SH-FACTS s1). Throws mf::InputError if v is zero
/// or not finite.
SH9 shBasis(const Eigen::Vector3d& v);
/// x_ref = sqrt(7/12) e_0 + sqrt(5/12) e_+4: the axis-aligned frame (x^4 + y^4 + z^4 = 3/5 +
/// shPolynomialScale() * x_ref . Y(v) on the unit sphere). Unit norm.
const SH9& referenceSH();
/// s = (8/5) sqrt(pi/21) of the identity above.
double shPolynomialScale();
/// Generators L_x, L_y, L_z (axis 0, 1, 2): antisymmetric, D(exp[w]_x) = expm(sum_i w_i L_i).
const Matrix9d& shGenerator(int axis);
/// out = L_axis v using the 7 (x, y) or 4 (z) nonzero antisymmetric pairs: 28 or 16 flops.
SH9 applyGenerator(int axis, const SH9& v);

// ---------------------------------------------------------------------------------------------
// Fast closed-form Wigner matrix D(R) = Dz(alpha) X^T Dz(beta) X Dz(gamma) (ZYZ Euler angles from
// the quaternion without trigonometric functions, gimbal-lock safe; SH-FACTS s3).

/// D(R) in factored form: cos(m a), sin(m a) for m = 1..4 of the three Euler angles (24 doubles,
/// 192 bytes). Constructing it costs 2 sqrt, 3 divisions and ~75 flops; apply() ~138 flops.
/// Cache one per neighbour pair when memory allows (9x9 matrices cost 648 bytes each instead);
/// otherwise store the quaternion and call applyWigner(), which rebuilds the phases each time.
class WignerD
{
public:
  /// Identity.
  WignerD();
  /// D(R(q)); q need not be normalised (only its direction matters, q and -q agree).
  explicit WignerD(const Eigen::Quaterniond& q);
  /// D(R) of a rotation matrix (through quaternionFromMatrix).
  explicit WignerD(const Eigen::Matrix3d& R);
  /// D(R_z(alpha) R_y(beta) R_z(gamma)) from ZYZ Euler angles (3 cos/sin pairs: the compact
  /// 3-angle storage of a transport, measured against the quaternion in benchPipeline).
  static WignerD fromEulerAngles(const Eigen::Vector3d& angles);
  /// The ZYZ Euler angles (alpha, beta, gamma) of this D(R), each in (-pi, pi].
  Eigen::Vector3d eulerAngles() const;

  /// D(R) v.
  SH9 apply(const SH9& v) const;
  /// D(R)^T v = D(R^T) v.
  SH9 applyTranspose(const SH9& v) const;
  /// D(R) x_ref = SH of the frame R (~115 flops: Dz(gamma) x_ref is trivial).
  SH9 frameSH() const;
  /// The full 9x9 matrix (9 applications, ~1.3 kflop).
  Matrix9d matrix() const;

private:
  double C[3][4];
  double S[3][4];
};

/// D(R(q)) v without keeping the phases (~220 flops, 2 sqrt, 3 div).
SH9 applyWigner(const Eigen::Quaterniond& q, const SH9& v);
/// D(R(q))^T v.
SH9 applyWignerTranspose(const Eigen::Quaterniond& q, const SH9& v);
/// D(R(q)) x_ref: the 9-vector of the frame q.
SH9 frameSH(const Eigen::Quaterniond& q);
/// Full 9x9 D(R(q)) (for caching per neighbour pair).
Matrix9d wignerMatrix(const Eigen::Quaterniond& q);
Matrix9d wignerMatrix(const Eigen::Matrix3d& R);
/// Dz(a) v, the rotation about z by angle a (exact trigonometry; for tests and setup code).
SH9 applyWignerZ(double angle, const SH9& v);
/// X v and X^T v, X = D(R_x(+pi/2)) (21 nonzeros, 33 flops).
SH9 applyX(const SH9& v);
SH9 applyXTranspose(const SH9& v);

// ---------------------------------------------------------------------------------------------
// Projection onto the octahedral variety {D(R) x_ref}: maximise F(R) = <q, D(R) x_ref> (the
// nearest point, since |D(R) x_ref| = 1). Safeguarded Newton on left perturbations R <- exp[w] R
// with g_k = q . (L_k y), H_kl = -1/2 [(L_k q).(L_l y) + (L_l q).(L_k y)], y = D(R) x_ref
// (SH-FACTS s4).

struct OctahedralProjection
{
  Eigen::Quaterniond rotation{1, 0, 0, 0}; ///< unit, w >= 0; any representative R G of the frame
  SH9 sh = SH9::Zero();                    ///< D(R) x_ref, the projected 9-vector (unit norm)
  double value = 0;                        ///< F = <q, sh> at the result
  double gradientNorm = 0;                 ///< |g| at the result (converged: < 1e-12 |q|)
  int iterations = 0;                      ///< Newton iterations, summed over all starts
  bool warmAccepted = false;               ///< warm start: true if no seeds were needed
};

/// Options of the Newton refinement (defaults are the verified ones of SH-FACTS s4).
struct NewtonOptions
{
  int maxIterations = 15;
  double gradientTolerance = 1e-12; ///< stop when |g| < gradientTolerance * |q|
};

/// Cold projection: scores the 93 fundamental-zone seeds, runs Newton from the best `seeds`
/// (1..93; 2 is the verified default, use 3 for inputs far from the variety, e.g. near
/// singularities) and returns the best maximum. q = 0 returns the identity frame.
/// Throws mf::InputError if q is not finite or seeds is out of range.
OctahedralProjection projectOctahedral(const SH9& q,
                                       int seeds = 2,
                                       const NewtonOptions& options = NewtonOptions());

/// Newton from a given start rotation only (a local maximum near `start`; no seeds).
OctahedralProjection refineOctahedral(const SH9& q,
                                      const Eigen::Quaterniond& start,
                                      const NewtonOptions& options = NewtonOptions());

/// Options of the warm-started projection. Newton converges quadratically near the maximum
/// (measured: from 0.02 rad away |g|/|q| goes 0.1 -> 5e-4 -> 1e-8 -> 1e-15), so two steps suffice
/// for the per-iteration changes of MBO. An accepted result has |g| <= acceptGradient |q|, i.e. a
/// rotation error of about |g| / (6 |q|) (~2e-7 rad at the default) and a relative value error of
/// about (|g|/|q|)^2 (~1e-12); it does not accumulate over iterations, as each projection
/// starts afresh. Use acceptGradient = 1e-12 and maxSteps >= 4 for a final, fully converged pass.
struct WarmStartOptions
{
  int maxSteps = 2;             ///< Newton steps from the previous rotation
  double acceptGradient = 1e-6; ///< accept without seeds when |g| <= acceptGradient * |q| ...
  double maxRotation = 0.35;    ///< ... and the result is within this angle (rad) of the start
  int fallbackSeeds = 2;        ///< seeds of the cold projection used when the start is poor
  NewtonOptions fallbackNewton; ///< full Newton settings of the fallback (and the stop test)
};

/// Warm-started projection for iterative solvers (MBO): Newton from `previous` (the voxel's
/// rotation of the last iteration; any representative R G). The start is poor, and the cold
/// projection is run (with the warm point as one more start, so the result is never worse than
/// either) when
///  * the Hessian at the start is not negative definite (the start is not in a concave basin), or
///  * after maxSteps steps |g| > acceptGradient |q| (not converged quadratically), or
///  * the result rotated by more than maxRotation from the start (the maximum jumped basins).
/// warmAccepted tells which happened. Throws like projectOctahedral.
OctahedralProjection projectOctahedralWarm(const SH9& q,
                                           const Eigen::Quaterniond& previous,
                                           const WarmStartOptions& options = WarmStartOptions());

/// The 93 seed rotations (Rodrigues vectors r in {-t,-t/2,0,t/2,t}^3, t = tan(pi/8), |r|_1 <= 1).
int octahedralSeedCount();
const Eigen::Quaterniond& octahedralSeed(int k);

// ---------------------------------------------------------------------------------------------
// Boundary-aligned frames: frames with one axis along the unit normal n (SH-FACTS s5).
// R_n = R_z(phi) R_y(theta) maps e_z to n; the aligned family is R_n R_z(t), i.e.
// B_n(t) = D(R_n)(sqrt(7/12) e_0 + sqrt(5/12)(cos 4t e_+4 + sin 4t e_-4)).

struct AlignedProjection
{
  Eigen::Quaterniond rotation{1, 0, 0, 0}; ///< R_n R_z(t), unit; its third column is n
  SH9 sh = SH9::Zero();                    ///< B_n(t)
  double angle = 0;                        ///< t in (-pi/4, pi/4] (0 if q has no aligned part)
  double value = 0;                        ///< <q, sh>
};

/// Closed-form projection onto the frames aligned with a boundary normal (D(R_n)^T q from R_n's
/// quaternion: not cached, 192 bytes less per boundary voxel of the optimiser, for one phase
/// computation per projection). Also exposes the affine form
/// x = offset() + [basis(0), basis(1)] c used by Palmer et al.'s constrained diffusion.
class AlignedProjector
{
public:
  /// n: nonzero finite normal (normalised here). Throws mf::InputError otherwise.
  explicit AlignedProjector(const Eigen::Vector3d& n);
  AlignedProjection project(const SH9& q) const;
  /// B_n(t) and its rotation R_n R_z(t).
  SH9 frameSH(double t) const;
  Eigen::Quaterniond rotation(double t) const;
  /// D(R_n) sqrt(7/12) e_0.
  const SH9& offset() const { return this->Offset; }
  /// i = 0: D(R_n) e_+4, i = 1: D(R_n) e_-4 (so B_n(t) = offset + sqrt(5/12)(cos 4t b0 + sin 4t
  /// b1)).
  const SH9& basis(int i) const { return this->Basis[i]; }
  const Eigen::Vector3d& normal() const { return this->N; }
  WignerD wigner() const { return WignerD(this->Qn); }

private:
  Eigen::Vector3d N;
  Eigen::Quaterniond Qn; // R_n
  SH9 Offset;
  SH9 Basis[2];
};

/// One-shot version of AlignedProjector(n).project(q).
AlignedProjection projectAligned(const SH9& q, const Eigen::Vector3d& n);
} // namespace mf

#endif
