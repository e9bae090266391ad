// libFuzzer target: mf::metricSqrtFromTuple, the conversion of one tuple of a user metric array
// (1, 6 or 9 components; g or A) into A = g^(1/2). The first byte chooses the component count
// and the meaning, the next bytes are the doubles, as they would come from an array. Either it
// throws mf::InputError, or A and A^-1 (which the connection and the frames need) are finite, A
// is exactly symmetric and positive definite, and it is the input: I / h for a size field, the
// symmetrised matrix for A, and A A = g (to round-off, relative to |g|) for a metric.
#include "mfFuzzInput.h"

#include "mfError.h"
#include "mfMetric.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1) {
    return 0;
  }
  static const int kComponents[3] = {1, 6, 9};
  const int components = kComponents[data[0] % 3];
  const bool isMetric = (data[0] / 3) % 2 == 1;
  double tuple[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  std::memcpy(tuple, data + 1, std::min<std::size_t>(size - 1, sizeof(double) * components));

  Eigen::Matrix3d A;
  try {
    A = mf::metricSqrtFromTuple(tuple, components, isMetric, 0, "array 'fuzz'");
  } catch (const mf::InputError&) {
    return 0;
  }
  if (!A.allFinite()) {
    mffuzz::fail("non-finite A accepted");
  }
  if (!A.inverse().allFinite()) {
    mffuzz::fail("A accepted whose inverse is not finite");
  }
  if (A != A.transpose()) {
    mffuzz::fail("A is not exactly symmetric");
  }
  const Eigen::Vector3d eig =
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(A, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(eig[0] > 0.0)) {
    mffuzz::fail("A is not positive definite");
  }
  if (components == 1) {
    if (A != Eigen::Matrix3d::Identity() / tuple[0]) {
      mffuzz::fail("a size field h did not give I / h");
    }
    return 0;
  }
  const Eigen::Matrix3d m =
    components == 6 ? mf::symmetricFromVtk6(tuple) : mf::matrixFromRowMajor9(tuple);
  // Halves first: m + m^T can overflow where m does not.
  const Eigen::Matrix3d s = 0.5 * m + 0.5 * m.transpose();
  if (!isMetric) {
    if (!(A - s).isZero(0.0) && (A - s).cwiseAbs().maxCoeff() > 1e-15 * s.cwiseAbs().maxCoeff()) {
      mffuzz::fail("A given as A came back changed");
    }
    return 0;
  }
  // A A = g, compared after scaling both by |g| so that neither side overflows.
  const double scale = s.cwiseAbs().maxCoeff();
  const Eigen::Matrix3d B = A / std::sqrt(scale);
  const double error = (B * B - s / scale).cwiseAbs().maxCoeff();
  if (!(error <= 1e-9)) {
    std::fprintf(stderr, "|A A - g| / |g| = %g\n", error);
    mffuzz::fail("A A differs from g");
  }
  return 0;
}
