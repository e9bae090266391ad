// metricfields metric: assigns the metric square root A = g^(1/2) to a mesh (vtkMFMetricField).
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliSteps.h"

#include "vtkMFMetricCurvature.h"
#include "vtkMFMetricDesign.h"
#include "vtkMFMetricField.h"

#include "mfError.h"
#include "mfMetric.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <sstream>

namespace mfcli {
std::string configureMetric(const Arguments& args, vtkMFMetricField* filter)
{
  const int sources = int(args.has("--preset")) + int(args.has("--from-array")) +
                      int(args.has("--matrix")) + int(args.has("--size-field"));
  if (sources != 1) {
    throw UsageError("give exactly one of --preset, --from-array, --matrix or --size-field");
  }
  if (args.has("--k") && !args.has("--preset")) {
    throw UsageError("--k only applies to --preset");
  }
  if (args.has("--is-metric") && !(args.has("--from-array") || args.has("--matrix"))) {
    throw UsageError("--is-metric only applies to --from-array and --matrix");
  }
  std::ostringstream what;
  if (args.has("--preset")) {
    const mf::MetricPreset preset = mfcli::preset(args);
    // The constant preset (A = I) has no parameter: a given --k would change nothing.
    if (preset == mf::MetricPreset::Constant && args.has("--k"))
      throw UsageError("--k applies to the presets layers2d, layers-iso and radial; --preset "
                       "constant (A = I) has no parameter");
    filter->SetSourceToPreset();
    filter->SetPreset(static_cast<int>(preset));
    // Option values are checked here, so that a bad one is a usage error (exit 2).
    const double k = args.real("--k", mf::kDefaultPresetK);
    try {
      mf::checkPresetK(preset, k);
    } catch (const mf::InputError& e) {
      throw UsageError("--k: " + std::string(e.what()));
    }
    filter->SetK(k);
    what << "preset " << mf::metricPresetName(preset);
    if (preset != mf::MetricPreset::Constant) {
      what << " (k = " << filter->GetK() << ")";
    }
  } else if (args.has("--matrix")) {
    const std::vector<double> m = args.reals("--matrix");
    try {
      mf::userMetricSqrt(
        mf::matrixFromRowMajor9(m.data()), args.has("--is-metric"), -1, "--matrix");
    } catch (const mf::InputError& e) {
      throw UsageError(e.what());
    }
    filter->SetSourceToConstant();
    filter->SetConstantMatrix(m.data());
    what << "constant " << (args.has("--is-metric") ? "g" : "A");
  } else {
    const bool size = args.has("--size-field");
    const std::string name = args.string(size ? "--size-field" : "--from-array");
    if (size) {
      filter->SetSourceToSizeField();
    } else {
      filter->SetSourceToArray();
    }
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name.c_str());
    what << (size ? "size field '" : "array '") << name << "'";
    if (!size) {
      what << (args.has("--is-metric") ? " (g)" : " (A = g^(1/2))");
    }
  }
  filter->SetIsMetric(args.has("--is-metric"));
  return what.str();
}
} // namespace mfcli

namespace {
std::string runMetric(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.expectPositional(1, "an input mesh");
  const std::string input = args.positional[0];
  vtkNew<vtkMFMetricField> assign;
  vtkNew<vtkMFMetricDesign> design;
  vtkAlgorithm* filter = assign;
  std::string what;
  if (mfcli::wantsMetricDesign(args)) {
    what = mfcli::configureMetricDesign(args, input, design);
    filter = design;
  } else {
    what = mfcli::configureMetric(args, assign);
  }
  filter->SetInputDataObject(0, mfcli::readMesh(input));
  vtkNew<vtkMFMetricCurvature> curvature;
  vtkUnstructuredGrid* result = nullptr;
  if (args.has("--curvature")) {
    mfcli::update(filter, "metric");
    curvature->SetInputConnection(filter->GetOutputPort());
    mfcli::applyThreads(curvature.Get());
    result = mfcli::runStep<vtkUnstructuredGrid>(curvature, "curvature", output);
  } else {
    result = mfcli::runStep<vtkUnstructuredGrid>(filter, "metric", output);
  }

  // Summary: the range of the eigenvalues of A (the local scale factors of the metric).
  vtkDataArray* a = result->GetPointData()->GetArray("MetricSqrt");
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  double tuple[9];
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) {
    a->GetTuple(i, tuple);
    const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(
                                  mf::matrixFromRowMajor9(tuple), Eigen::EigenvaluesOnly)
                                  .eigenvalues();
    lo = std::min(lo, eig[0]);
    hi = std::max(hi, eig[2]);
  }
  std::ostringstream summary;
  summary << "metric: " << what << " on " << result->GetNumberOfPoints()
          << " points; eigenvalues of A in [" << lo << ", " << hi << "]";
  vtkFieldData* fd = result->GetFieldData();
  if (vtkDataArray* constrained = fd->GetArray("ConstrainedVertices")) {
    summary << "; " << constrained->GetTuple1(0) << " constrained vertices";
    if (fd->GetArray("GradedVertices")->GetTuple1(0) > 0) {
      summary << ", " << fd->GetArray("GradedVertices")->GetTuple1(0) << " made finer by grading";
    }
  }
  if (vtkDataArray* integrated = fd->GetArray("IntegratedCurvature")) {
    summary << "; integrated curvature " << integrated->GetTuple1(0);
  }
  summary << " -> " << output;
  return summary.str();
}

std::vector<mfcli::Option> options()
{
  return mfcli::join(
    {mfcli::presetOptions(),
     mfcli::metricDesignOptions(),
     {
       {"--from-array",
        1,
        "NAME",
        "point array with A (or g with --is-metric): 6 comps XX YY ZZ XY YZ XZ, or 9 row-major"},
       {"--matrix", 9, "M11 .. M33", "constant matrix A (or g with --is-metric), row-major"},
       {"--is-metric", 0, "", "the array or matrix holds g; its square root is taken"},
       {"--size-field", 1, "NAME", "point array with a target edge length h; A = I / h"},
       {"-o", 1, "OUT", "output mesh (.vtu or .vtk)"},
     }});
}

mfcli::Registrar registrar(
  {"metric",
   "assign the metric square root A = g^(1/2) to every point (point array MetricSqrt)",
   "  metricfields metric IN.(vtu|vtk|mesh) --preset constant|layers2d|layers-iso|radial [--k K] "
   "-o OUT.vtu\n"
   "  metricfields metric IN.vtu --from-array NAME [--is-metric] -o OUT.vtu\n"
   "  metricfields metric IN.vtu --matrix M11 M12 M13 M21 M22 M23 M31 M32 M33 [--is-metric] "
   "-o OUT.vtu\n"
   "  metricfields metric IN.vtu --size-field NAME -o OUT.vtu\n"
   "  metricfields metric IN.(vtu|mesh) [--design harmonic|low-curvature] [--constraints FILE] "
   "[--boundary-size H] [--interior-size H] [--region-size REF H] [--grading G] -o OUT.vtu\n"
   "  (any form) [--curvature]: add the curvature map",
   options(),
   runMetric});
} // namespace
