// The options of `run --adaptive` (the octree pipeline, vtkMFAdaptiveFrameField): the finest
// depth and the refinement criteria.
#include "mfcliOptions.h"
#include "mfcliSteps.h"

#include "vtkMFAdaptiveFrameField.h"

namespace mfcli {
std::vector<Option> adaptiveOptions()
{
  return {
    {"--adaptive", 0, "", "octree instead of the uniform grid: --depth is the finest depth"},
    withDefault("--interior-depth", "D", "every leaf at least this deep", 3),
    {"--boundary-depth",
     1,
     "D",
     "leaves meeting the boundary to depth D (default --depth; -1 off)"},
    withDefault(
      "--boundary-band", "B", "the boundary criterion's extra distance, in leaf sizes", 0),
    {"--metric-depth", 1, "D", "leaves where |grad A| h / |A| > T to depth D (default off)"},
    withDefault("--metric-threshold", "T", "the metric criterion's threshold", 0.1),
    {"--holonomy-depth",
     1,
     "D",
     "leaves where a face's loop holonomy turns by more than T to depth D (default off)"},
    withDefault("--holonomy-threshold", "T", "the holonomy criterion's threshold, radians", 0.1),
    {"--singular-depth",
     1,
     "D",
     "leaves near the singular curves of a first, coarser solve to depth D (default off)"},
    withDefault("--singular-band", "B", "the singular criterion's distance, in leaf sizes", 1),
    {"--resample-depth", 1, "D", "depth of frames.vti (default min(--depth, 6))"},
  };
}

void configureAdaptive(const Arguments& args, vtkMFAdaptiveFrameField* filter)
{
  const long long depth = args.integer("--depth", -1);
  if (depth < 0 || depth > 12)
    throw UsageError("--depth D is required with --adaptive, between 0 and 12 (the finest leaves)");
  filter->SetDepth(static_cast<int>(depth));
  auto level = [&](const char* name, long long fallback) {
    const long long d = args.integer(name, fallback);
    if (d < -1 || d > depth)
      throw UsageError(std::string(name) + " must be -1 (off) or between 0 and --depth " +
                       std::to_string(depth) + ", got " + std::to_string(d));
    return static_cast<int>(d);
  };
  auto band = [&](const char* name, double fallback) {
    const double b = args.real(name, fallback);
    if (!(b >= 0) || b > 100)
      throw UsageError(std::string(name) + " must be in [0, 100], got " + number(b));
    return b;
  };
  filter->SetInteriorDepth(level("--interior-depth", 3 < depth ? 3 : depth));
  filter->SetBoundaryDepth(level("--boundary-depth", depth));
  filter->SetMetricDepth(level("--metric-depth", -1));
  filter->SetHolonomyDepth(level("--holonomy-depth", -1));
  filter->SetSingularDepth(level("--singular-depth", -1));
  filter->SetBoundaryBand(band("--boundary-band", 0));
  filter->SetSingularBand(band("--singular-band", 1));
  filter->SetMetricThreshold(band("--metric-threshold", 0.1));
  const double holonomy = args.real("--holonomy-threshold", 0.1);
  if (!(holonomy >= 0) || holonomy > 3.2)
    throw UsageError("--holonomy-threshold must be in [0, 3.2] radians, got " + number(holonomy));
  filter->SetHolonomyThreshold(holonomy);
  const long long resample = args.integer("--resample-depth", depth < 6 ? depth : 6);
  if (resample < 0 || resample > 10)
    throw UsageError("--resample-depth must be between 0 and 10, got " + std::to_string(resample));
  filter->SetResampleDepth(static_cast<int>(resample));
  filter->SetScheme(static_cast<int>(scheme(args)));
  filter->SetCellMetric(static_cast<int>(cellMetric(args)));
  filter->SetEpsilon(positiveEpsilon(args));
  filter->SetMaximumNormalBlend(maxNormalBlend(args));
  filter->SetMaximumIterations(steps(args, filter->GetMaximumIterations()));
  filter->SetMaximumMemory(maximumMemory(args));
  applyThreads(filter);
}
} // namespace mfcli
