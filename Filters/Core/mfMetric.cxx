#include "mfMetric.h"

#include "mfError.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <sstream>

namespace mf {
std::string formatMatrix(const Eigen::Matrix3d& m)
{
  std::ostringstream out;
  out.precision(17);
  out << "[";
  for (int i = 0; i < 3; ++i) {
    out << (i ? ", [" : "[");
    for (int j = 0; j < 3; ++j) {
      out << (j ? ", " : "") << m(i, j);
    }
    out << "]";
  }
  out << "]";
  return out.str();
}

namespace {
[[noreturn]] void throwBadMatrix(const std::string& what,
                                 long long pointId,
                                 const Eigen::Matrix3d& m,
                                 const std::string& reason)
{
  std::ostringstream msg;
  if (pointId >= 0) {
    msg << "point " << pointId << ": ";
  }
  msg << what << " " << reason << ": " << formatMatrix(m);
  throw InputError(msg.str());
}
} // namespace

Eigen::Matrix3d checkSymmetricPositiveDefinite(const Eigen::Matrix3d& m,
                                               long long pointId,
                                               const std::string& what)
{
  if (!m.allFinite()) {
    throwBadMatrix(what, pointId, m, "has a non-finite entry");
  }
  const double scale = m.cwiseAbs().maxCoeff();
  const double asym = (m - m.transpose()).cwiseAbs().maxCoeff();
  if (asym > kSymmetryTolerance * scale) {
    std::ostringstream reason;
    reason.precision(3);
    reason << "is not symmetric (max |m_ij - m_ji| = " << asym << ", relative " << asym / scale
           << " > " << kSymmetryTolerance << ")";
    throwBadMatrix(what, pointId, m, reason.str());
  }
  const Eigen::Matrix3d s = 0.5 * (m + m.transpose());
  // The eigenvalues of a symmetric 3x3 matrix are computed with an absolute error of a small
  // multiple of eps * ||s||; an eigenvalue below that bound is indistinguishable from zero.
  const Eigen::Vector3d eig =
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s, Eigen::EigenvaluesOnly).eigenvalues();
  const double bound = 16.0 * std::numeric_limits<double>::epsilon() * eig.cwiseAbs().maxCoeff();
  if (!(eig[0] > bound)) {
    std::ostringstream reason;
    reason.precision(17);
    if (eig[0] > 0.0) {
      // Positive, but below what the solver resolves: "not positive definite" would mislead.
      reason.precision(3);
      reason << "is numerically singular (not positive definite in double precision): its "
                "eigenvalues range from "
             << eig[0] << " to " << eig[2] << ", a ratio beyond the "
             << 1.0 / (16.0 * std::numeric_limits<double>::epsilon())
             << " that double precision tells from singular";
    } else {
      reason << "is not positive definite (smallest eigenvalue " << eig[0] << ")";
    }
    throwBadMatrix(what, pointId, m, reason.str());
  }
  return s;
}

Eigen::Matrix3d userMetricSqrt(const Eigen::Matrix3d& m,
                               bool isMetric,
                               long long pointId,
                               const std::string& what)
{
  const std::string label = what + (isMetric ? " (metric g)" : " (A = g^(1/2))");
  const Eigen::Matrix3d s = checkSymmetricPositiveDefinite(m, pointId, label);
  const Eigen::Matrix3d a = isMetric ? metricSqrt(s) : s;
  const Eigen::Vector3d eig =
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(a, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(eig[0] >= kMinMetricScale) || !(eig[2] <= kMaxMetricScale)) {
    std::ostringstream reason;
    reason.precision(3);
    reason << "gives A eigenvalues from " << eig[0] << " to " << eig[2] << ", outside ["
           << kMinMetricScale << ", " << kMaxMetricScale
           << "] (g = A^2, A^-1 and the files' array norms must stay finite)";
    throwBadMatrix(label, pointId, m, reason.str());
  }
  return a;
}

Eigen::Matrix3d metricSqrt(const Eigen::Matrix3d& g)
{
  const Eigen::Matrix3d s = 0.5 * (g + g.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(s);
  const Eigen::Vector3d root = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  Eigen::Matrix3d a = es.eigenvectors() * root.asDiagonal() * es.eigenvectors().transpose();
  // V D V^T is symmetric only up to round-off; downstream code (column curl = row curl) relies on
  // exact symmetry, so symmetrise once more.
  return 0.5 * (a + a.transpose());
}

Eigen::Matrix3d metricSqrtChecked(const Eigen::Matrix3d& g, long long pointId)
{
  return metricSqrt(checkSymmetricPositiveDefinite(g, pointId, "metric g"));
}

Eigen::Matrix3d symmetricFromVtk6(const double c[6])
{
  Eigen::Matrix3d m;
  m << c[0], c[3], c[5], //
    c[3], c[1], c[4],    //
    c[5], c[4], c[2];
  return m;
}

Eigen::Matrix3d matrixFromRowMajor9(const double c[9])
{
  Eigen::Matrix3d m;
  m << c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8];
  return m;
}

void matrixToRowMajor9(const Eigen::Matrix3d& m, double c[9])
{
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      c[3 * i + j] = m(i, j);
    }
  }
}

Eigen::Matrix3d sizeFieldMetricSqrt(double h, long long pointId)
{
  if (!std::isfinite(h) || !(h > 0.0)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "point " << pointId << ": size field h = " << h
        << " is not a finite positive number (A = I / h needs h > 0)";
    throw InputError(msg.str());
  }
  if (!(1.0 / h >= kMinMetricScale) || !(1.0 / h <= kMaxMetricScale)) {
    std::ostringstream msg;
    msg << "point " << pointId << ": size field h = " << h << " gives A = I / h outside ["
        << kMinMetricScale << ", " << kMaxMetricScale << "] I";
    throw InputError(msg.str());
  }
  return Eigen::Matrix3d::Identity() / h;
}

Eigen::Matrix3d metricSqrtFromTuple(const double* tuple,
                                    int components,
                                    bool isMetric,
                                    long long pointId,
                                    const std::string& label)
{
  if (components == 1) {
    return sizeFieldMetricSqrt(tuple[0], pointId);
  }
  if (components != 6 && components != 9) {
    std::ostringstream msg;
    msg << label << " has " << components
        << " components; a metric array needs 1 (a size field), 6 (XX, YY, ZZ, XY, YZ, XZ) or 9 "
           "(row-major)";
    throw InputError(msg.str());
  }
  for (int k = 0; k < components; ++k) {
    if (!std::isfinite(tuple[k])) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "point " << pointId << ": " << label << " has a non-finite value (";
      for (int j = 0; j < components; ++j) {
        msg << (j ? ", " : "") << tuple[j];
      }
      msg << ")";
      throw InputError(msg.str());
    }
  }
  const Eigen::Matrix3d m = components == 6 ? symmetricFromVtk6(tuple) : matrixFromRowMajor9(tuple);
  return userMetricSqrt(m, isMetric, pointId, label);
}

MetricPreset metricPresetFromName(const std::string& name)
{
  if (name == "constant") {
    return MetricPreset::Constant;
  }
  if (name == "layers2d") {
    return MetricPreset::Layers2D;
  }
  if (name == "layers-iso") {
    return MetricPreset::LayersIsotropic;
  }
  if (name == "radial") {
    return MetricPreset::Radial;
  }
  throw InputError("unknown metric preset '" + name +
                   "' (expected constant, layers2d, layers-iso or radial)");
}

const char* metricPresetName(MetricPreset preset)
{
  switch (preset) {
    case MetricPreset::Constant:
      return "constant";
    case MetricPreset::Layers2D:
      return "layers2d";
    case MetricPreset::LayersIsotropic:
      return "layers-iso";
    case MetricPreset::Radial:
      return "radial";
  }
  return "unknown";
}

double presetLayerProfile(double k, double t)
{
  // Written with the thresholds compared directly (not via min/max) so that the middle layer is
  // literally the thesis formula 3t(k-1) - k + 2, which is 1 at t = 1/3 and k at t = 2/3.
  if (t <= 1.0 / 3.0) {
    return 1.0;
  }
  if (t >= 2.0 / 3.0) {
    return k;
  }
  return 3.0 * t * (k - 1.0) - k + 2.0;
}

void checkPresetK(MetricPreset preset, double k)
{
  if (preset == MetricPreset::Constant) {
    return;
  }
  if (!std::isfinite(k) || !(k >= kMinMetricScale) || !(k <= kMaxMetricScale)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "metric preset " << metricPresetName(preset) << ": parameter k = " << k
        << " must be a finite positive number within [1e-30, 1e30] (A ranges from I to k I)";
    throw InputError(msg.str());
  }
}

namespace {
void checkPresetParameters(MetricPreset preset, double k, const Eigen::AlignedBox3d& box)
{
  if (preset == MetricPreset::Constant) {
    return;
  }
  checkPresetK(preset, k);
  const int firstAxis = preset == MetricPreset::Radial ? 0 : 2;
  for (int axis = firstAxis; axis < 3; ++axis) {
    const double extent = box.max()[axis] - box.min()[axis];
    if (!std::isfinite(extent) || !(extent > 0.0)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "metric preset " << metricPresetName(preset) << ": the domain bounds have extent "
          << extent << " along axis "
          << "xyz"[axis] << "; the preset needs a positive extent";
      throw InputError(msg.str());
    }
  }
}
} // namespace

Eigen::Matrix3d presetMetricSqrt(MetricPreset preset,
                                 double k,
                                 const Eigen::Vector3d& x,
                                 const Eigen::AlignedBox3d& domainBounds)
{
  checkPresetParameters(preset, k, domainBounds);
  const Eigen::Vector3d& lo = domainBounds.min();
  const Eigen::Vector3d& hi = domainBounds.max();
  switch (preset) {
    case MetricPreset::Constant:
      return Eigen::Matrix3d::Identity();
    case MetricPreset::Layers2D: {
      const double h = presetLayerProfile(k, (x.z() - lo.z()) / (hi.z() - lo.z()));
      return Eigen::Vector3d(h, 1.0, h).asDiagonal();
    }
    case MetricPreset::LayersIsotropic: {
      const double h = presetLayerProfile(k, (x.z() - lo.z()) / (hi.z() - lo.z()));
      return h * Eigen::Matrix3d::Identity();
    }
    case MetricPreset::Radial: {
      double r = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        r = std::max(r, std::abs((x[axis] - lo[axis]) / (hi[axis] - lo[axis]) - 0.5));
      }
      // r runs from 0 (centre) to 1/2 (faces); the thirds of that range are the thesis's inner,
      // middle and outer layers: 1 for r <= 1/6, k for r >= 1/3, 1 + 6(k-1)(r - 1/6) between.
      double h;
      if (r <= 1.0 / 6.0) {
        h = 1.0;
      } else if (r >= 1.0 / 3.0) {
        h = k;
      } else {
        h = 1.0 + 6.0 * (k - 1.0) * (r - 1.0 / 6.0);
      }
      return h * Eigen::Matrix3d::Identity();
    }
  }
  throw InputError("unknown metric preset");
}
} // namespace mf
