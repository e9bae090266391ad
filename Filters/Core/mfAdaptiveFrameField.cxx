#include "mfAdaptiveFrameField.h"

#include "mfError.h"
#include "mfRotationCoefficients.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace mf {
namespace {
double secondsSince(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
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
  out.tree.reset(new Octree(meshBounds(mesh), finestLevel));
  OctreeRefinementInput in;
  in.surface = &surface;
  in.mesh = &mesh;
  in.connection = &connection;
  in.transport.epsilon = options.coefficients.epsilon;
  in.transport.maxDepth = options.coefficients.maximumSubdivisionDepth;
  const ParallelFor pf = options.frames.parallelFor ? options.frames.parallelFor
                                                    : threadParallelFor(options.frames.threads);
  refineOctree(*out.tree, refinement, in, pf);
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

int capped(int level, int finest)
{
  return level < 0 ? -1 : std::min(level, finest);
}
} // namespace

BoundarySurface meshBoundarySurface(const TetMesh& mesh)
{
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  triangles.reserve(mesh.boundaryFaces.size());
  for (const BoundaryFace& f : mesh.boundaryFaces)
    triangles.push_back(
      {{mesh.points[f.vertices[0]], mesh.points[f.vertices[1]], mesh.points[f.vertices[2]]}});
  return BoundarySurface(std::move(triangles));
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
  const int finest = options.finestLevel;
  OctreeRefinementOptions r = options.refinement;
  r.minimumLevel = std::min(r.minimumLevel, finest);
  r.boundaryLevel = capped(r.boundaryLevel, finest);
  r.metricLevel = capped(r.metricLevel, finest);
  r.holonomyLevel = capped(r.holonomyLevel, finest);
  r.singularLevel = capped(r.singularLevel, finest);
  r.singularPoints.clear();
  AdaptiveFrameField out;
  if (r.singularLevel < 0) {
    runPass(mesh, connection, surface, options, finest, r, out);
    return out;
  }
  // First pass without the singular criterion, on a coarser tree.
  const int first =
    std::max(std::min(finest, r.minimumLevel),
             options.firstPassLevel >= 0 ? std::min(options.firstPassLevel, finest) : finest - 2);
  OctreeRefinementOptions r1 = r;
  r1.singularLevel = -1;
  r1.boundaryLevel = capped(r1.boundaryLevel, first);
  r1.metricLevel = capped(r1.metricLevel, first);
  r1.holonomyLevel = capped(r1.holonomyLevel, first);
  runPass(mesh, connection, surface, options, first, r1, out);
  r.singularPoints =
    singularCurvePoints(out.graph, Octree(meshBounds(mesh), finest).cellSize(finest).minCoeff());
  runPass(mesh, connection, surface, options, finest, r, out);
  return out;
}
} // namespace mf
