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
#include "mfOctreeEstimate.h"
#include "mfOctreeOptimizer.h"
#include "mfOctreeRefinement.h"
#include "mfOctreeSingularities.h"
#include "mfSingularGraph.h"
#include "mfTetMesh.h"

#include <memory>
#include <vector>

namespace mf {
struct AdaptiveSizeEstimate;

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
  /// Refuse (mf::InputError, before a tree is built) a run whose estimated peak memory
  /// (estimateAdaptiveFrameField) exceeds this many bytes; 0: no check.
  double memoryLimit = 0;
  /// The level of the uniform grid the caller resamples the field to, counted in the memory
  /// estimate (-1: none).
  int resampleLevel = -1;
  /// An estimate made before for this input and these options (estimateAdaptiveFrameField): the
  /// first memory check uses it instead of counting again. Not owned; may be null.
  const AdaptiveSizeEstimate* knownEstimate = nullptr;
};

/// The size of a run before it allocates a tree (mfOctreeEstimate.h), and the peak memory it
/// implies.
struct AdaptiveSizeEstimate
{
  /// The tree of each pass: one, or two with the singular-curve criterion. Before the first pass
  /// has found its curves the second one lacks the singular criterion's band (singularBandMissing).
  std::vector<OctreeLeafEstimate> passes;
  bool singularBandMissing = false;
  double resampledVoxels = 0;
  double bytes = 0; ///< estimated peak resident memory of the whole run
  /// The larger estimate of the passes' leaves.
  double leaves() const;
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

/// The size of adaptiveFrameField(mesh, connection, surface, options), counted on coarse trees.
/// Throws mf::InputError as adaptiveFrameField for invalid options.
AdaptiveSizeEstimate estimateAdaptiveFrameField(const TetMesh& mesh,
                                                const Connection& connection,
                                                const BoundarySurface& surface,
                                                const AdaptiveFrameFieldOptions& options);

/// Peak resident bytes of a run whose largest tree has `leaves` leaves, `insideLeaves` of them in
/// the domain (the unknowns), resampled to `resampledVoxels` voxels (fitted to the ball and the 2D
/// analogue, docs/adaptive.md).
double adaptiveFrameFieldBytes(double leaves, double insideLeaves, double resampledVoxels);

/// Points along the smoothed curves of a graph, at most `spacing` apart (the input of the
/// singular-curve criterion).
std::vector<Eigen::Vector3d> singularCurvePoints(const SingularGraph& graph, double spacing);
} // namespace mf

#endif
