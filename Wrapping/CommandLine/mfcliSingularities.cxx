// metricfields singularities: singular curves of a frame field (vtkMFSingularities).
#include "mfcli.h"

#include "vtkMFSingularities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cmath>
#include <sstream>

namespace mfcli {
std::string singularitySummary(vtkPolyData* curves)
{
  vtkFieldData* fd = curves->GetFieldData();
  auto get = [fd](const char* name) { return fd->GetArray(name)->GetTuple1(0); };
  std::ostringstream s;
  s << get("NumberOfCurves") << " singular curves (" << get("Valence3Curves") << " valence 3, "
    << get("Valence5Curves") << " valence 5, " << get("OtherCurves") << " other), total length "
    << get("TotalLength") << ", largest matching residual "
    << std::lround(get("MaxResidualAngle") * 180.0 / 3.14159265358979323846) << " deg";
  return s.str();
}
} // namespace mfcli

namespace {
int runSingularities(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.expectPositional(1, "a frames image (.vti, from `metricfields frames`)");
  // Keep the reference: the reader's output dies with the last smart pointer.
  const vtkSmartPointer<vtkDataObject> data = mfcli::readXML(args.positional[0]);
  vtkImageData* image = vtkImageData::SafeDownCast(data);
  if (!image) {
    throw mfcli::Failure("'" + args.positional[0] + "' does not hold an image");
  }
  vtkNew<vtkMFSingularities> filter;
  const double alignment = args.real("--alignment", filter->GetAlignmentThreshold());
  if (!(alignment >= 0 && alignment <= 1)) {
    throw mfcli::UsageError("--alignment must be in [0, 1]");
  }
  filter->SetAlignmentThreshold(alignment);
  filter->SetInputData(image);
  mfcli::update(filter, "singularities");
  vtkPolyData* curves = filter->GetOutput();
  mfcli::write(curves, output);
  mfcli::info("singularities: " + mfcli::singularitySummary(curves) + " -> " + output);
  return mfcli::ExitOk;
}

mfcli::Registrar registrar(
  {"singularities",
   "singular curves of a frame field (polylines with Valence and Length)",
   "  metricfields singularities FRAMES.vti [--alignment A] -o SING.vtp",
   {
     {"--alignment", 1, "A", "quarter turns with |cos(axis, edge)| < A are 'misaligned' (0.5)"},
     {"-o", 1, "SING.vtp", "output polylines"},
   },
   runSingularities});
} // namespace
