// metricfields coefficients: rotation coefficients between neighbouring voxels
// (vtkMFRotationCoefficients).
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliProvenance.h"
#include "mfcliSteps.h"
#include "mfcliSummary.h"

#include "vtkMFRotationCoefficients.h"

#include "mfConnection.h"
#include "mfError.h"
#include "mfVoxelLayout.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <sstream>

namespace mfcli {
void configureCoefficients(const Arguments& args, vtkMFRotationCoefficients* filter)
{
  if (args.has("--depth") && args.has("--dimensions")) {
    throw UsageError("give either --depth or --dimensions, not both");
  }
  if (args.has("--dimensions") && (args.has("--voxel-size") || args.has("--stretched"))) {
    throw UsageError("--dimensions gives the voxel counts: it does not go with --voxel-size or "
                     "--stretched");
  }
  const mf::ConnectionScheme connection = scheme(args);
  const GridChoice grid = gridChoice(args, kDefaultDepth);
  filter->SetDepth(grid.depth);
  filter->SetVoxelSize(grid.voxelSize);
  filter->SetStretchedVoxels(grid.stretched);
  if (args.has("--dimensions")) {
    const std::vector<double> d = args.reals("--dimensions");
    for (double v : d) {
      if (!(v >= 1.0 && v <= 1e5) || v != static_cast<int>(v)) {
        throw UsageError("--dimensions expects three positive integers");
      }
    }
    filter->SetDimensions(static_cast<int>(d[0]), static_cast<int>(d[1]), static_cast<int>(d[2]));
  }
  if (args.has("--bounds")) {
    const std::vector<double> b = args.reals("--bounds");
    // A bad box is a bad option value (before: exit 1 from the filter, or minutes of subnormal
    // arithmetic for a 1e-200 box).
    for (int a = 0; a < 3; ++a) {
      if (!(b[a] < b[a + 3])) {
        throw UsageError("--bounds: axis " + std::to_string(a) + " has [" + number(b[a]) + ", " +
                         number(b[a + 3]) + "]; every axis needs min < max");
      }
    }
    try {
      mf::checkVoxelBox({{b[0], b[3], b[1], b[4], b[2], b[5]}});
    } catch (const mf::InputError& e) {
      throw UsageError(std::string("--bounds: ") + e.what());
    }
    filter->SetUseCustomBounds(true);
    filter->SetBounds(b[0], b[3], b[1], b[4], b[2], b[5]);
  }
  filter->SetEpsilon(positiveEpsilon(args));
  filter->SetScheme(static_cast<int>(connection));
  filter->SetCellMetric(static_cast<int>(cellMetric(args)));
  applyThreads(filter);
}
} // namespace mfcli

namespace {
// ", cell metric edge-lengths" for the piecewise-constant scheme (the field array CellMetric).
std::string cellMetricNote(vtkImageData* image)
{
  vtkStringArray* rule =
    vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("CellMetric"));
  return rule && rule->GetNumberOfValues() ? ", cell metric " + rule->GetValue(0) : "";
}

std::string runCoefficients(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.expectPositional(1, "an input mesh with the point array MetricSqrt");
  vtkNew<vtkMFRotationCoefficients> filter;
  mfcli::configureCoefficients(args, filter);
  const vtkSmartPointer<vtkUnstructuredGrid> mesh = mfcli::readMesh(args.positional[0]);
  filter->SetInputData(mesh);
  vtkImageData* image =
    mfcli::runStep<vtkImageData>(filter, "coefficients", output, mfcli::stampOf(mesh));
  std::ostringstream summary;
  summary << "coefficients: " << mfcli::gridSize(image) << " voxels, " << mfcli::insideVoxels(image)
          << " inside, " << image->GetFieldData()->GetArray("InvalidPairs")->GetTuple1(0)
          << " invalid neighbour pairs; scheme "
          << mf::connectionSchemeName(static_cast<mf::ConnectionScheme>(filter->GetScheme()))
          << cellMetricNote(image) << ", eps " << filter->GetEpsilon() << " -> " << output;
  return summary.str();
}

std::vector<mfcli::Option> options()
{
  return {
    mfcli::withDefault("--depth",
                       "D",
                       "cubic voxels, 2^(D+1) along the longest side of the mesh's bounding box",
                       mfcli::kDefaultDepth),
    mfcli::voxelLayoutOptions()[0],
    mfcli::voxelLayoutOptions()[1],
    {"--dimensions", 3, "NX NY NZ", "explicit voxel counts instead of --depth (stretched)"},
    {"--bounds", 6, "X0 Y0 Z0 X1 Y1 Z1", "voxel box corners (default: the mesh's bounding box)"},
    mfcli::epsilonOption(),
    mfcli::schemeOption(),
    mfcli::cellMetricOption(),
    {"-o", 1, "OUT", "output image (.vti)"},
  };
}

mfcli::Registrar registrar(
  {"coefficients",
   "rotation coefficients to the +x/+y/+z neighbour of every voxel (image point data)",
   "  metricfields coefficients MESH.vtu [--depth D [--stretched] | --voxel-size H |\n"
   "                            --dimensions NX NY NZ]\n"
   "                            [--bounds X0 Y0 Z0 X1 Y1 Z1] [--eps E]\n"
   "                            [--scheme NAME [--cell-metric RULE]] -o COEFFS.vti",
   options(),
   runCoefficients});
} // namespace
