// metricfields singularities: the singular graph of a frame field (vtkMFSingularities).
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliProvenance.h"
#include "mfcliSteps.h"
#include "mfcliSummary.h"

#include "vtkMFSingularities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

namespace mfcli {
std::vector<Option> singularityOptions()
{
  vtkNew<vtkMFSingularities> defaults;
  return {
    withDefault("--alignment",
                "A",
                "curves whose quarter turns have |cos(axis, tangent)| < A are 'other'",
                defaults->GetAlignmentThreshold()),
    withDefault("--smoothing",
                "N",
                "smoothing passes for the curves' geometry, 0 = the voxel staircase",
                defaults->GetSmoothingIterations()),
    withDefault("--junction-core",
                "V",
                "contract 'other' links of at most V voxels between two junctions",
                defaults->GetJunctionCoreLength()),
    {"--raw-edges", 0, "", "write the singular dual edges instead of the curves (debugging)"},
  };
}

void configureSingularities(const Arguments& args, vtkMFSingularities* filter)
{
  const double alignment = args.real("--alignment", filter->GetAlignmentThreshold());
  if (!(alignment >= 0 && alignment <= 1)) {
    throw UsageError("--alignment must be in [0, 1]");
  }
  const long long smoothing = args.integer("--smoothing", filter->GetSmoothingIterations());
  if (smoothing < 0 || smoothing > 10000) {
    throw UsageError("--smoothing must be in [0, 10000]");
  }
  const double core = args.real("--junction-core", filter->GetJunctionCoreLength());
  if (!(core >= 0 && core <= 1000)) {
    throw UsageError("--junction-core must be in [0, 1000]");
  }
  filter->SetAlignmentThreshold(alignment);
  filter->SetSmoothingIterations(static_cast<int>(smoothing));
  filter->SetJunctionCoreLength(core);
  filter->SetOutputRawEdges(args.has("--raw-edges"));
}
} // namespace mfcli

namespace {
std::string runSingularities(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.expectPositional(1, "a frames image (.vti, from `metricfields frames`)");
  const vtkSmartPointer<vtkImageData> image = mfcli::readImage(args.positional[0]);
  vtkNew<vtkMFSingularities> filter;
  mfcli::configureSingularities(args, filter);
  filter->SetInputData(image);
  vtkPolyData* curves =
    mfcli::runStep<vtkPolyData>(filter, "singularities", output, mfcli::stampIn(image));
  return "singularities: " + mfcli::singularitySummary(curves) + " -> " + output;
}

mfcli::Registrar registrar(
  {"singularities",
   "the singular graph of a frame field (junctions, ends, whole curves)",
   "  metricfields singularities FRAMES.vti [--alignment A] [--smoothing N] "
   "-o SING.vtp",
   mfcli::join({mfcli::singularityOptions(),
                {{"-o", 1, "SING.vtp", "output: node vertices and one polyline per curve"}}}),
   runSingularities});
} // namespace
