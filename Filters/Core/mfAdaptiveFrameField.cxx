#include "mfAdaptiveFrameField.h"

#include "mfError.h"
#include "mfRotationCoefficients.h"
#include "mfVoxelLayout.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace mf {
namespace {
// The memory model of a run (docs/adaptive.md): the process with its libraries and the mesh,
// bytes per leaf of the largest tree (the tree, its faces and coefficients, the leaves output),
// more per inside leaf (the unknowns: frames, work vectors), and per voxel of the resampled image
// (its arrays and the copy written to frames.vti). Fitted to the peaks of the ball (half of its
// leaves inside) and the 2D analogue (all inside); docs/adaptive.md has the comparison.
constexpr double kAdaptiveProcessBytes = 64.0 * 1024 * 1024;
constexpr double kAdaptiveBytesPerLeaf = 200.0;
constexpr double kAdaptiveBytesPerInsideLeaf = 730.0;
constexpr double kAdaptiveBytesPerResampledVoxel = 330.0;
// The counted trees of the estimate keep at most about this many nodes (8 MiB; about a second
// of counting on the ball).
constexpr long long kEstimateNodes = 1LL << 18;

double secondsSince(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

int capped(int level, int finest)
{
  return level < 0 ? -1 : std::min(level, finest);
}

// The refinement of each pass: with the singular-curve criterion a first pass without it on a
// coarser tree, then the final one; else the final one only.
struct PassPlan
{
  bool twoPasses = false;
  int first = 0;
  OctreeRefinementOptions firstRefinement;
  int finest = 0;
  OctreeRefinementOptions refinement;
};

PassPlan planPasses(const AdaptiveFrameFieldOptions& options)
{
  if (options.finestLevel < 1 || options.finestLevel > 15)
    throw InputError("adaptive frame field: the finest level must be in [1, 15] (depth 0 .. 14), "
                     "got " +
                     std::to_string(options.finestLevel));
  options.refinement.validate();
  options.coefficients.validate();
  options.frames.validate();
  BoundaryVoxelOptions blend;
  blend.maxBlend = options.maxNormalBlend;
  blend.validate();
  if (!(options.memoryLimit >= 0) || options.resampleLevel < -1 || options.resampleLevel > 15)
    throw InputError("adaptive frame field: the memory limit must be >= 0 and the resampling "
                     "level in [-1, 15]");
  PassPlan plan;
  const int finest = plan.finest = options.finestLevel;
  OctreeRefinementOptions& r = plan.refinement;
  r = options.refinement;
  r.minimumLevel = std::min(r.minimumLevel, finest);
  r.boundaryLevel = capped(r.boundaryLevel, finest);
  r.metricLevel = capped(r.metricLevel, finest);
  r.holonomyLevel = capped(r.holonomyLevel, finest);
  r.singularLevel = capped(r.singularLevel, finest);
  r.singularPoints.clear();
  plan.twoPasses = r.singularLevel >= 0;
  if (!plan.twoPasses)
    return plan;
  const int first = plan.first =
    std::max(std::min(finest, r.minimumLevel),
             options.firstPassLevel >= 0 ? std::min(options.firstPassLevel, finest) : finest - 2);
  OctreeRefinementOptions& r1 = plan.firstRefinement;
  r1 = r;
  r1.singularLevel = -1;
  r1.boundaryLevel = capped(r1.boundaryLevel, first);
  r1.metricLevel = capped(r1.metricLevel, first);
  r1.holonomyLevel = capped(r1.holonomyLevel, first);
  return plan;
}

OctreeRefinementInput refinementInput(const TetMesh& mesh,
                                      const Connection& connection,
                                      const BoundarySurface& surface,
                                      const AdaptiveFrameFieldOptions& options)
{
  OctreeRefinementInput in;
  in.surface = &surface;
  in.mesh = &mesh;
  in.connection = &connection;
  in.transport.epsilon = options.coefficients.epsilon;
  in.transport.maxDepth = options.coefficients.maximumSubdivisionDepth;
  return in;
}

ParallelFor parallelForOf(const AdaptiveFrameFieldOptions& options)
{
  return options.frames.parallelFor ? options.frames.parallelFor
                                    : threadParallelFor(options.frames.threads);
}

// The octree's root: the cube around the mesh, so that every leaf is a cube, as the uniform grid's
// voxels are (docs/adaptive.md, "Cubic leaves").
std::array<double, 6> rootBox(const TetMesh& mesh)
{
  return cubeAroundBox(meshBounds(mesh));
}

double resampledVoxels(const AdaptiveFrameFieldOptions& options)
{
  return options.resampleLevel < 0 ? 0.0 : std::pow(8.0, options.resampleLevel);
}

// One pass: tree, solve, curves.
void runPass(const TetMesh& mesh,
             const Connection& connection,
             const BoundarySurface& surface,
             const AdaptiveFrameFieldOptions& options,
             int finestLevel,
             const OctreeRefinementOptions& refinement,
             AdaptiveFrameField& out)
{
  AdaptivePass pass;
  pass.finestLevel = finestLevel;
  auto t0 = std::chrono::steady_clock::now();
  out.tree.reset(new Octree(rootBox(mesh), finestLevel));
  const ParallelFor pf = parallelForOf(options);
  refineOctree(*out.tree, refinement, refinementInput(mesh, connection, surface, options), pf);
  pass.refineSeconds = secondsSince(t0);
  t0 = std::chrono::steady_clock::now();
  out.solve = solveOctreeFrameField(mesh,
                                    connection,
                                    *out.tree,
                                    &surface,
                                    options.coefficients,
                                    options.frames,
                                    options.coarsestLevel,
                                    options.maxNormalBlend);
  pass.leaves = out.solve.leaves.size();
  pass.solveSeconds = secondsSince(t0);
  t0 = std::chrono::steady_clock::now();
  out.network = octreeSingularNetwork(*out.tree,
                                      out.solve.leaves,
                                      out.solve.coefficients,
                                      out.solve.field.rotation,
                                      options.alignmentThreshold,
                                      &out.counts,
                                      pf);
  out.graph = buildSingularGraph(out.network, options.graph);
  pass.singularSeconds = secondsSince(t0);
  pass.curves = static_cast<int>(out.graph.curves.size());
  out.passes.push_back(pass);
}

void checkMemory(const AdaptiveSizeEstimate& e, const AdaptiveFrameFieldOptions& options)
{
  if (e.bytes <= options.memoryLimit)
    return;
  const double MiB = 1024.0 * 1024.0;
  std::ostringstream msg;
  msg << "adaptive frame field: the octree of depth " << options.finestLevel - 1
      << " needs an estimated " << std::llround(e.leaves()) << " leaves";
  if (e.resampledVoxels > 0)
    msg << " and " << std::llround(e.resampledVoxels) << " resampled voxels";
  msg << ", about " << std::llround(e.bytes / MiB) << " MiB, more than the limit of "
      << std::llround(options.memoryLimit / MiB)
      << " MiB; refused before allocating. Use a smaller depth, fewer or shallower criteria, or "
         "a smaller resampling depth";
  throw InputError(msg.str());
}
} // namespace

double AdaptiveSizeEstimate::leaves() const
{
  double most = 0;
  for (const OctreeLeafEstimate& p : this->passes)
    most = std::max(most, p.leaves);
  return most;
}

double adaptiveFrameFieldBytes(double leaves, double insideLeaves, double resampledVoxels)
{
  return kAdaptiveProcessBytes + kAdaptiveBytesPerLeaf * leaves +
         kAdaptiveBytesPerInsideLeaf * insideLeaves +
         kAdaptiveBytesPerResampledVoxel * resampledVoxels;
}

AdaptiveSizeEstimate estimateAdaptiveFrameField(const TetMesh& mesh,
                                                const Connection& connection,
                                                const BoundarySurface& surface,
                                                const AdaptiveFrameFieldOptions& options)
{
  const PassPlan plan = planPasses(options);
  const OctreeRefinementInput in = refinementInput(mesh, connection, surface, options);
  const ParallelFor pf = parallelForOf(options);
  AdaptiveSizeEstimate e;
  if (plan.twoPasses)
    e.passes.push_back(estimateOctreeLeaves(
      rootBox(mesh), plan.first, plan.firstRefinement, in, kEstimateNodes, pf));
  OctreeRefinementOptions r = plan.refinement;
  r.singularPoints = options.refinement.singularPoints;
  e.singularBandMissing = plan.twoPasses && r.singularPoints.empty();
  e.passes.push_back(estimateOctreeLeaves(rootBox(mesh), plan.finest, r, in, kEstimateNodes, pf));
  e.resampledVoxels = resampledVoxels(options);
  for (const OctreeLeafEstimate& p : e.passes)
    e.bytes = std::max(
      e.bytes, adaptiveFrameFieldBytes(p.leaves, p.insideShare * p.leaves, e.resampledVoxels));
  return e;
}

std::vector<Eigen::Vector3d> singularCurvePoints(const SingularGraph& graph, double spacing)
{
  std::vector<Eigen::Vector3d> out;
  for (const SingularGraphCurve& c : graph.curves) {
    for (std::size_t i = 0; i + 1 < c.smoothed.size(); ++i) {
      const Eigen::Vector3d a = c.smoothed[i], b = c.smoothed[i + 1];
      const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
      for (int s = 0; s < steps; ++s)
        out.push_back(a + (b - a) * (static_cast<double>(s) / steps));
    }
    if (!c.smoothed.empty())
      out.push_back(c.smoothed.back());
  }
  return out;
}

AdaptiveFrameField adaptiveFrameField(const TetMesh& mesh,
                                      const Connection& connection,
                                      const BoundarySurface& surface,
                                      const AdaptiveFrameFieldOptions& options)
{
  const PassPlan plan = planPasses(options);
  if (options.memoryLimit > 0)
    checkMemory(options.knownEstimate
                  ? *options.knownEstimate
                  : estimateAdaptiveFrameField(mesh, connection, surface, options),
                options);
  AdaptiveFrameField out;
  if (!plan.twoPasses) {
    runPass(mesh, connection, surface, options, plan.finest, plan.refinement, out);
    return out;
  }
  runPass(mesh, connection, surface, options, plan.first, plan.firstRefinement, out);
  OctreeRefinementOptions r = plan.refinement;
  r.singularPoints = singularCurvePoints(
    out.graph, Octree(rootBox(mesh), plan.finest).cellSize(plan.finest).minCoeff());
  // Only the curves of the first pass are needed from here; its solve would double the peak.
  out.solve = OctreeSolve();
  out.network = SingularNetwork();
  if (options.memoryLimit > 0) {
    AdaptiveFrameFieldOptions second = options;
    second.refinement.singularPoints = r.singularPoints;
    checkMemory(estimateAdaptiveFrameField(mesh, connection, surface, second), options);
  }
  runPass(mesh, connection, surface, options, plan.finest, r, out);
  return out;
}
} // namespace mf
