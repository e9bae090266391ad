#ifndef mfcliOptions_h
#define mfcliOptions_h
// Options that several subcommands take: one parser and one help text each, the help printing
// the default from the constant the parser uses, so that `run` and the stage commands cannot
// disagree about a default again.
#include "mfcli.h"

#include "mfCellMetric.h"
#include "mfConnection.h"
#include "mfMetric.h"

#include <initializer_list>
#include <string>
#include <vector>

namespace mfcli {
/// 2^(D+1) voxels along the longest side: the default --depth of `coefficients` and of `frames` on
/// a mesh
/// (`run` requires --depth).
constexpr int kDefaultDepth = 4;

/// A number as the help texts print it ("0.001", "1e-06").
std::string number(double value);

/// An option with one value whose help ends with "(default <value>)".
Option withDefault(const std::string& name,
                   const std::string& metavar,
                   const std::string& help,
                   double value);

/// The option blocks one after the other (blocks shared by several subcommands and their own).
std::vector<Option> join(std::initializer_list<std::vector<Option>> blocks);

/// --scheme NAME (default mf::kDefaultConnectionScheme); `scope` prefixes the help ("mesh input").
Option schemeOption(const std::string& scope = "");
/// The --scheme value, mf::kDefaultConnectionScheme without one; UsageError on an unknown name.
mf::ConnectionScheme scheme(const Arguments& args);
/// --cell-metric RULE: the piecewise-constant scheme's per-tet metric from the point values.
Option cellMetricOption();
/// The --cell-metric value (mean without one); UsageError on an unknown name or when the scheme
/// (--scheme) is not piecewise-constant, which has no per-tet metric to choose.
mf::CellMetric cellMetric(const Arguments& args);

/// --preset NAME and --k K (default mf::kDefaultPresetK).
std::vector<Option> presetOptions();
/// The --preset value (required); UsageError on an unknown name.
mf::MetricPreset preset(const Arguments& args);

/// --depth D between 0 and 10, `fallback` without one; UsageError otherwise.
int depth(const Arguments& args, int fallback);

/// How a grid is laid over a mesh (mfVoxelLayout.h): --depth, --voxel-size, --stretched.
struct GridChoice
{
  int depth = kDefaultDepth;
  double voxelSize = 0; ///< 0: from depth
  bool stretched = false;
};
/// --depth (`fallback` without one), --voxel-size H (finite, > 0) and --stretched; UsageError
/// for a bad value or --voxel-size with --depth or --stretched.
GridChoice gridChoice(const Arguments& args, int fallback);
/// --voxel-size and --stretched (`context`: "" or a prefix such as "mesh input").
std::vector<Option> voxelLayoutOptions(const std::string& context = "");

/// --steps N, the MBO iterations per level of `frames`, `run` and `run --adaptive`: between 1 and
/// 1000000, `fallback` (the filter's default) without one; UsageError otherwise.
int steps(const Arguments& args, int fallback);

/// --eps E, the transport subdivision tolerance (default mf::kDefaultTransportEpsilon).
Option epsilonOption();
/// The --eps value; UsageError unless finite and > 0 (an option value out of its range is a
/// usage error, exit 2, in every subcommand).
double positiveEpsilon(const Arguments& args);

/// The --max-normal-blend value of `frames` and `run` (uniform and --adaptive; default
/// mf::BoundaryVoxelOptions::maxBlend); UsageError unless in [0, 90] degrees.
double maxNormalBlend(const Arguments& args);

/// The --feature-angle value of `frames`, `run` and `export` (fallback: the default of
/// mf::FeatureEdgeOptions, or what the caller read from its input); UsageError unless in [1, 89]
/// degrees.
double featureAngle(const Arguments& args, double fallback);

/// The --rounding-width value of `frames`, `run` and `export` (fallback as for featureAngle);
/// UsageError unless finite and >= 0.
double roundingWidth(const Arguments& args, double fallback);

/// The --max-memory value in MiB (0 without one: 3/4 of the physical memory); UsageError
/// outside [0, 1e12].
double maximumMemory(const Arguments& args);

/// Maps the common option --threads onto a filter's thread properties (vtkMFThreads.h): 0 (the
/// default) is all cores, N > 0 is N threads.
template<typename Filter>
void applyThreads(Filter* filter)
{
  const int threads = settings().threads;
  filter->SetUseAllCores(threads == 0);
  if (threads > 0) {
    filter->SetThreadNumber(threads);
  }
}
} // namespace mfcli

#endif
