// metricfields singularities: singular curves of a frame field (vtkMFSingularities).
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliSteps.h"
#include "mfcliSummary.h"

#include "vtkMFSingularities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

namespace mfcli {
Option alignmentOption()
{
  vtkNew<vtkMFSingularities> defaults;
  return {"--alignment",
          1,
          "A",
          "quarter turns with |cos(axis, edge)| < A are 'misaligned' (default " +
            number(defaults->GetAlignmentThreshold()) + ")"};
}

void configureSingularities(const Arguments& args, vtkMFSingularities* filter)
{
  const double alignment = args.real("--alignment", filter->GetAlignmentThreshold());
  if (!(alignment >= 0 && alignment <= 1)) {
    throw UsageError("--alignment must be in [0, 1]");
  }
  filter->SetAlignmentThreshold(alignment);
}
} // namespace mfcli

namespace {
int runSingularities(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.expectPositional(1, "a frames image (.vti, from `metricfields frames`)");
  const vtkSmartPointer<vtkImageData> image = mfcli::readImage(args.positional[0]);
  vtkNew<vtkMFSingularities> filter;
  mfcli::configureSingularities(args, filter);
  filter->SetInputData(image);
  vtkPolyData* curves = mfcli::runStep<vtkPolyData>(filter, "singularities", output);
  mfcli::info("singularities: " + mfcli::singularitySummary(curves) + " -> " + output);
  return mfcli::ExitOk;
}

mfcli::Registrar registrar({"singularities",
                            "singular curves of a frame field (polylines with Valence and Length)",
                            "  metricfields singularities FRAMES.vti [--alignment A] -o SING.vtp",
                            {mfcli::alignmentOption(), {"-o", 1, "SING.vtp", "output polylines"}},
                            runSingularities});
} // namespace
