#ifndef mfAdaptiveFrameField_h
#define mfAdaptiveFrameField_h
// The adaptive pipeline after the metric (docs/adaptive.md): octree by the chosen criteria
// (mfOctreeRefinement.h), coefficients and MBO coarse to fine over its cuts
// (mfOctreeOptimizer.h), singular curves by the loops around its elementary edges
// (mfOctreeSingularities.h). With the singular-curve criterion the solve adapts: a first pass on
// the tree without it (capped at firstPassLevel), its curves sampled, the tree rebuilt with all
// criteria, and the field solved again.
#include "mfBoundarySurface.h"
#include "mfConnection.h"
#include "mfOctree.h"
#include "mfOctreeOptimizer.h"
#include "mfOctreeRefinement.h"
#include "mfOctreeSingularities.h"
#include "mfSingularGraph.h"
#include "mfTetMesh.h"

#include <memory>
#include <vector>

namespace mf {
struct AdaptiveFrameFieldOptions
{
  /// The tree's finest level (depth + 1); the criteria's levels are capped at it.
  int finestLevel = 7;
  /// Levels of the refinement options are tree levels (depth + 1). singularLevel >= 0 turns the
  /// two-pass solve on (singularPoints are filled from the first pass).
  OctreeRefinementOptions refinement;
  /// The first pass's finest level (-1: finestLevel - 2, at least minimumLevel).
  int firstPassLevel = -1;
  /// The coarsest cut of the solve (lowered to the tree's coarsest leaf level).
  int coarsestLevel = 3;
  RotationCoefficientOptions coefficients;
  FrameOptimizerOptions frames;
  /// Boundary leaves off the features: BoundaryVoxelOptions::maxBlend, as for voxels.
  double maxNormalBlend = BoundaryVoxelOptions().maxBlend;
  double alignmentThreshold = 0.5;
  SingularGraphOptions graph;
};

struct AdaptivePass
{
  int finestLevel = 0;
  long long leaves = 0;
  double refineSeconds = 0, solveSeconds = 0, singularSeconds = 0;
  int curves = 0;
};

struct AdaptiveFrameField
{
  std::unique_ptr<Octree> tree;
  OctreeSolve solve;
  OctreeSingularityCounts counts;
  SingularNetwork network;
  SingularGraph graph;
  std::vector<AdaptivePass> passes; ///< one, or two with the singular-curve criterion
};

/// Throws mf::InputError for invalid options or input (an empty surface with the boundary
/// criterion, ...).
AdaptiveFrameField adaptiveFrameField(const TetMesh& mesh,
                                      const Connection& connection,
                                      const BoundarySurface& surface,
                                      const AdaptiveFrameFieldOptions& options);

/// The boundary faces of a tet mesh as the surface the boundary criterion and the boundary
/// normals use.
BoundarySurface meshBoundarySurface(const TetMesh& mesh);

/// Points along the smoothed curves of a graph, at most `spacing` apart (the input of the
/// singular-curve criterion).
std::vector<Eigen::Vector3d> singularCurvePoints(const SingularGraph& graph, double spacing);
} // namespace mf

#endif
