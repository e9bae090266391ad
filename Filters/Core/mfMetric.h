#ifndef mfMetric_h
#define mfMetric_h
// The metric field: at every vertex the symmetric positive definite square root A = g^(1/2) of the
// metric tensor g (MATH.md section 1). This file holds the checks every user-supplied matrix goes
// through, the square root, the size-field metric and the four presets of the thesis (MATH.md 7).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace mf {
/// Relative tolerance for "symmetric up to round-off": max |m_ij - m_ji| <= tol * max |m_ij|.
/// A symmetric matrix stays exactly symmetric when stored as float or printed as text (m_ij and
/// m_ji round alike); what differs is a matrix *computed* asymmetrically, e.g. R D R^T: in double
/// its asymmetry is a few ulps (1e-16..1e-13), far below 1e-10, while genuinely non-symmetric input
/// (a wrong component layout) is O(1). Note that R D R^T computed in single precision (asymmetry
/// ~1e-7) is rejected: symmetrise such input before handing it over.
constexpr double kSymmetryTolerance = 1e-10;

/// Checks that m is finite, symmetric up to kSymmetryTolerance and positive definite, and returns
/// its symmetrisation (m + m^T) / 2. Positive definite means the smallest eigenvalue exceeds the
/// eigen-solver's own error bound (16 eps times the largest magnitude): anything smaller cannot be
/// told apart from a singular matrix and would make the connection solve meaningless.
/// Throws mf::InputError naming `what` (for example "metric g" or "MetricSqrt"), the point id
/// (omitted when pointId < 0, for a single parameter matrix) and the full matrix value.
Eigen::Matrix3d checkSymmetricPositiveDefinite(const Eigen::Matrix3d& m,
                                               long long pointId,
                                               const std::string& what = "matrix");

/// Square root of a symmetric positive semi-definite matrix by eigen-decomposition of its
/// symmetrisation: V diag(sqrt(max(l_i, 0))) V^T. No validation; call the checker first for
/// user input (metricSqrtChecked does both).
Eigen::Matrix3d metricSqrt(const Eigen::Matrix3d& g);

/// checkSymmetricPositiveDefinite(g, pointId, "metric g") followed by metricSqrt.
Eigen::Matrix3d metricSqrtChecked(const Eigen::Matrix3d& g, long long pointId);

/// The scales A = g^(1/2) may have: its eigenvalues (and k of the presets, 1/h of a size field)
/// within [kMinMetricScale, kMaxMetricScale], so that g = A^2, A^-1, the connection and the
/// arrays' norms in the output files stay finite in double precision (k = 1e300 wrote a mesh whose
/// array ranges were infinite, which no later stage could read).
constexpr double kMinMetricScale = 1e-30;
constexpr double kMaxMetricScale = 1e30;

/// A from a user matrix m: g when isMetric (its square root is taken), else A itself; checked
/// (checkSymmetricPositiveDefinite, then A's eigenvalues against the scale range). Throws
/// mf::InputError naming `what` and the point (none when pointId < 0).
Eigen::Matrix3d userMetricSqrt(const Eigen::Matrix3d& m,
                               bool isMetric,
                               long long pointId,
                               const std::string& what);

/// Symmetric matrix from 6 components in VTK's tensor order XX, YY, ZZ, XY, YZ, XZ.
Eigen::Matrix3d symmetricFromVtk6(const double c[6]);
/// Matrix from 9 components, row-major (the layout of the `MetricSqrt` array).
Eigen::Matrix3d matrixFromRowMajor9(const double c[9]);
/// Writes m row-major into c[9].
void matrixToRowMajor9(const Eigen::Matrix3d& m, double c[9]);

/// A = I / h for a scalar target edge length h (unit edges in the metric are h long in space).
/// Throws mf::InputError naming the point if h is not finite or not > 0.
Eigen::Matrix3d sizeFieldMetricSqrt(double h, long long pointId);

/// A from one tuple of a user point array, the conversion every metric array goes through:
/// 1 component is a size field h (sizeFieldMetricSqrt); 6 (VTK's tensor order) or 9 (row-major)
/// go to userMetricSqrt. `label` names the array in messages ("array 'g'"). Throws
/// mf::InputError naming the point for another component count, a non-finite component and
/// every matrix userMetricSqrt refuses; what it returns is exactly symmetric and positive
/// definite, with eigenvalues within [kMinMetricScale, kMaxMetricScale].
Eigen::Matrix3d metricSqrtFromTuple(const double* tuple,
                                    int components,
                                    bool isMetric,
                                    long long pointId,
                                    const std::string& label);

/// The experiments of the thesis (MATH.md section 7). Constant is A = I (a general constant
/// matrix is simply a user matrix). Layers2D: A = I below z = 1/3, diag(h_k(z), 1, h_k(z)) with
/// h_k(z) = 3z(k-1) - k + 2 in between, diag(k, 1, k) above z = 2/3. LayersIsotropic: the same
/// with h_k(z) I. Radial: r = infinity-norm distance to the box centre; A = I for r < 1/6 (the
/// inner third of every axis), rising linearly to k I at r = 1/3, k I beyond.
enum class MetricPreset
{
  Constant,
  Layers2D,
  LayersIsotropic,
  Radial
};

/// The thesis's default layer contrast (k = 10 for the layers and the radial preset).
constexpr double kDefaultPresetK = 10.0;

/// Parses "constant", "layers2d", "layers-iso", "radial" (the CLI spelling); throws InputError.
MetricPreset metricPresetFromName(const std::string& name);
/// The CLI spelling of a preset.
const char* metricPresetName(MetricPreset preset);

/// Throws mf::InputError unless k suits the preset: finite, within the scale range (any k for
/// Constant, which ignores it).
void checkPresetK(MetricPreset preset, double k);

/// h_k(t) of the layered presets at the normalised coordinate t (1 for t <= 1/3, k for t >= 2/3,
/// linear in between, exactly 3t(k-1) - k + 2 there).
double presetLayerProfile(double k, double t);

/// A = g^(1/2) of a preset at point x. Coordinates are normalised per axis to the box,
/// u = (x - min) / (max - min), so the unit cube gives the thesis formulas exactly; on a non-cubic
/// box the layers stretch with it. Points outside the box continue the constant outer layers.
/// Throws InputError if k is not finite and > 0 (A must stay SPD) or if the box has an empty or
/// degenerate extent along an axis the preset uses (z for the layers, all axes for radial).
Eigen::Matrix3d presetMetricSqrt(MetricPreset preset,
                                 double k,
                                 const Eigen::Vector3d& x,
                                 const Eigen::AlignedBox3d& domainBounds);

/// Human-readable matrix, full double precision, for error messages: [[a, b, c], [d, e, f], ...].
std::string formatMatrix(const Eigen::Matrix3d& m);
} // namespace mf

#endif
