// Options shared by several subcommands (mfcliOptions.h).
#include "mfcliOptions.h"

#include "mfBoundarySurface.h"
#include "mfError.h"
#include "mfTransport.h"

#include <cmath>
#include <sstream>

namespace mfcli {
std::string number(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}

Option withDefault(const std::string& name,
                   const std::string& metavar,
                   const std::string& help,
                   double value)
{
  return {name, 1, metavar, help + " (default " + number(value) + ")"};
}

std::vector<Option> join(std::initializer_list<std::vector<Option>> blocks)
{
  std::vector<Option> options;
  for (const std::vector<Option>& block : blocks) {
    options.insert(options.end(), block.begin(), block.end());
  }
  return options;
}

Option schemeOption(const std::string& scope)
{
  std::string help = scope.empty() ? "" : scope + ": ";
  help += "connection thesis, recovered, centroid or piecewise-constant (default ";
  help += mf::connectionSchemeName(mf::kDefaultConnectionScheme);
  help += "; constant = centroid, regge = piecewise-constant; docs/discretisation.md)";
  return {"--scheme", 1, "NAME", help};
}

mf::ConnectionScheme scheme(const Arguments& args)
{
  if (!args.has("--scheme")) {
    return mf::kDefaultConnectionScheme;
  }
  try {
    return mf::connectionSchemeFromName(args.string("--scheme"));
  } catch (const mf::InputError& e) {
    throw UsageError(e.what());
  }
}

Option cellMetricOption()
{
  return {"--cell-metric",
          1,
          "RULE",
          "piecewise-constant: each tet's metric from the point values, mean (default) or "
          "edge-lengths (neighbours agree on shared faces; docs/discretisation.md)"};
}

mf::CellMetric cellMetric(const Arguments& args)
{
  if (!args.has("--cell-metric")) {
    return mf::CellMetric::VertexMean;
  }
  mf::CellMetric rule;
  try {
    rule = mf::cellMetricFromName(args.string("--cell-metric"));
  } catch (const mf::InputError& e) {
    throw UsageError(std::string("--cell-metric: ") + e.what());
  }
  if (scheme(args) != mf::ConnectionScheme::PiecewiseConstant) {
    throw UsageError("--cell-metric applies to --scheme piecewise-constant only (the other schemes "
                     "interpolate the point metric)");
  }
  return rule;
}

std::vector<Option> presetOptions()
{
  return {
    {"--preset",
     1,
     "NAME",
     "thesis experiment: constant, layers2d, layers-iso or radial (unit cube = bounding box)"},
    withDefault("--k", "K", "contrast of the layered / radial presets", mf::kDefaultPresetK),
  };
}

mf::MetricPreset preset(const Arguments& args)
{
  try {
    return mf::metricPresetFromName(args.required("--preset"));
  } catch (const mf::InputError& e) {
    throw UsageError(e.what());
  }
}

int depth(const Arguments& args, int fallback)
{
  const long long d = args.integer("--depth", fallback);
  if (d < 0 || d > 10) {
    throw UsageError("--depth must be between 0 and 10 (2^(D+1) voxels along the longest side)");
  }
  return static_cast<int>(d);
}

GridChoice gridChoice(const Arguments& args, int fallback)
{
  GridChoice g;
  g.depth = depth(args, fallback);
  g.stretched = args.has("--stretched");
  if (args.has("--voxel-size")) {
    if (args.has("--depth") || g.stretched) {
      throw UsageError("--voxel-size gives cubic voxels of that size: it does not go with --depth "
                       "or --stretched");
    }
    g.voxelSize = args.real("--voxel-size", 0.0);
    if (!(g.voxelSize > 0.0) || !std::isfinite(g.voxelSize)) {
      throw UsageError("--voxel-size must be finite and > 0, got " + number(g.voxelSize));
    }
  }
  return g;
}

std::vector<Option> voxelLayoutOptions(const std::string& context)
{
  const std::string prefix = context.empty() ? "" : context + ": ";
  return {
    {"--voxel-size",
     1,
     "H",
     prefix + "cubic voxels of edge H (instead of --depth; the axes get the voxels they need)"},
    {"--stretched",
     0,
     "",
     prefix + "2^(D+1) voxels along every axis, stretched to the box (non-cubic on a non-cubic "
              "box)"},
  };
}

int steps(const Arguments& args, int fallback)
{
  const long long n = args.integer("--steps", fallback);
  if (n < 1 || n > 1000000)
    throw UsageError("--steps must be between 1 and 1000000");
  return static_cast<int>(n);
}

Option epsilonOption()
{
  return withDefault("--eps",
                     "E",
                     "transport subdivision tolerance, error ~ 0.1 sqrt(E) per unit length",
                     mf::kDefaultTransportEpsilon);
}

double positiveEpsilon(const Arguments& args)
{
  const double eps = args.real("--eps", mf::kDefaultTransportEpsilon);
  if (!(eps > 0.0) || !std::isfinite(eps)) {
    throw UsageError("--eps must be finite and > 0, got " + number(eps));
  }
  return eps;
}

double maxNormalBlend(const Arguments& args)
{
  const double blend = args.real("--max-normal-blend", mf::BoundaryVoxelOptions().maxBlend);
  if (!(blend >= 0 && blend <= 90))
    throw UsageError("--max-normal-blend must be in [0, 90] degrees, got " + number(blend));
  return blend;
}

double featureAngle(const Arguments& args, double fallback)
{
  const double angle = args.real("--feature-angle", fallback);
  if (!(angle >= 1 && angle <= 89))
    throw UsageError("--feature-angle must be in [1, 89] degrees, got " + number(angle));
  return angle;
}

double roundingWidth(const Arguments& args, double fallback)
{
  const double width = args.real("--rounding-width", fallback);
  if (!(width >= 0) || !std::isfinite(width))
    throw UsageError("--rounding-width must be a finite length >= 0, got " + number(width));
  return width;
}

double maximumMemory(const Arguments& args)
{
  const double memory = args.real("--max-memory", 0.0);
  // The filters clamp to 1e12 MiB: inf or 1e300 would be printed back as a limit never given.
  if (!(memory >= 0 && memory <= 1e12)) {
    throw UsageError(
      "--max-memory must be in [0, 1e12] (MiB; 0 = 3/4 of the physical memory), got " +
      number(memory));
  }
  return memory;
}
} // namespace mfcli
