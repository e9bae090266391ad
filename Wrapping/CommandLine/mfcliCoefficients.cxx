// metricfields coefficients: rotation coefficients between neighbouring voxels
// (vtkMFRotationCoefficients).
#include "mfcli.h"

#include "vtkMFRotationCoefficients.h"

#include "mfConnection.h"
#include "mfError.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <sstream>

namespace {
int runCoefficients(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.expectPositional(1, "an input mesh with the point array MetricSqrt");
  if (args.has("--depth") && args.has("--dimensions")) {
    throw mfcli::UsageError("give either --depth or --dimensions, not both");
  }
  mf::ConnectionScheme scheme;
  try {
    scheme = mf::connectionSchemeFromName(args.string("--scheme", "thesis"));
  } catch (const mf::InputError& e) {
    throw mfcli::UsageError(e.what());
  }
  vtkNew<vtkMFRotationCoefficients> filter;
  const long long depth = args.integer("--depth", filter->GetDepth());
  if (depth < 0 || depth > 10) {
    throw mfcli::UsageError("--depth must be between 0 and 10 (2^(D+1) voxels per axis)");
  }
  filter->SetDepth(static_cast<int>(depth));
  if (args.has("--dimensions")) {
    const std::vector<double> d = args.reals("--dimensions");
    for (double v : d) {
      if (!(v >= 1.0 && v <= 1e5) || v != static_cast<int>(v)) {
        throw mfcli::UsageError("--dimensions expects three positive integers");
      }
    }
    filter->SetDimensions(static_cast<int>(d[0]), static_cast<int>(d[1]), static_cast<int>(d[2]));
  }
  if (args.has("--bounds")) {
    const std::vector<double> b = args.reals("--bounds");
    filter->SetUseCustomBounds(true);
    filter->SetBounds(b[0], b[3], b[1], b[4], b[2], b[5]);
  }
  filter->SetEpsilon(args.real("--eps", filter->GetEpsilon()));
  filter->SetScheme(static_cast<int>(scheme));
  filter->SetInputData(mfcli::readMesh(args.positional[0]));
  mfcli::update(filter, "coefficients");

  vtkImageData* image = filter->GetOutput();
  mfcli::write(image, output);
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* mask = image->GetPointData()->GetArray("Mask");
  long long inside = 0;
  for (vtkIdType i = 0; i < mask->GetNumberOfTuples(); ++i) {
    inside += mask->GetTuple1(i) != 0.0 ? 1 : 0;
  }
  std::ostringstream summary;
  summary << "coefficients: " << dims[0] << " x " << dims[1] << " x " << dims[2] << " voxels, "
          << inside << " inside, " << image->GetFieldData()->GetArray("InvalidPairs")->GetTuple1(0)
          << " invalid neighbour pairs; scheme " << mf::connectionSchemeName(scheme) << ", eps "
          << filter->GetEpsilon() << " -> " << output;
  mfcli::info(summary.str());
  return mfcli::ExitOk;
}

mfcli::Registrar registrar(
  {"coefficients",
   "rotation coefficients to the +x/+y/+z neighbour of every voxel (image point data)",
   "  metricfields coefficients MESH.vtu [--depth D | --dimensions NX NY NZ]\n"
   "                            [--bounds X0 Y0 Z0 X1 Y1 Z1] [--eps E]\n"
   "                            [--scheme thesis|recovered|constant] -o COEFFS.vti",
   {
     {"--depth", 1, "D", "2^(D+1) voxels per axis over the mesh's bounding box (default 4)"},
     {"--dimensions", 3, "NX NY NZ", "explicit voxel counts instead of --depth"},
     {"--bounds", 6, "X0 Y0 Z0 X1 Y1 Z1", "voxel box corners (default: the mesh's bounding box)"},
     {"--eps", 1, "E", "subdivision tolerance (default 1e-6)"},
     {"--scheme",
      1,
      "NAME",
      "connection: thesis (default), recovered (vertex-recovered W) or constant (per-tet metric)"},
     {"-o", 1, "OUT", "output image (.vti)"},
   },
   runCoefficients});
} // namespace
