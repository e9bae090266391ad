#ifndef mfOctreeRefinement_h
#define mfOctreeRefinement_h
// Where the octree is refined (docs/adaptive.md): criteria a user chooses and combines (a node is
// split when any chosen criterion asks for it), followed by the 2:1 balance.
//
//  * base: every node below minimumLevel (the coarse uniform interior);
//  * boundary: nodes whose cube may meet the boundary surface (distance from the centre to the
//    nearest triangle at most the half diagonal plus boundaryBand cube sizes), to boundaryLevel;
//  * metric: nodes where |grad A| h / |A| (central differences of A over the cube, Frobenius
//    norms, A at the centre) exceeds metricThreshold, to metricLevel;
//  * singular curves: nodes within singularBand cube sizes (plus the half diagonal) of a point of
//    the singular curves of a coarser solve, to singularLevel (coarse solve, refine, solve again).
#include "mfBoundarySurface.h"
#include "mfConnection.h"
#include "mfOctree.h"
#include "mfParallel.h"
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <vector>

namespace mf {
struct OctreeRefinementOptions
{
  int minimumLevel = 1;
  /// -1: off. The levels are capped at the tree's maxLevel.
  int boundaryLevel = -1;
  double boundaryBand = 0;
  int metricLevel = -1;
  double metricThreshold = 0.1;
  int singularLevel = -1;
  double singularBand = 1;
  /// Points on the singular curves (world coordinates), e.g. the smoothed polylines resampled at
  /// the finest cube size.
  std::vector<Eigen::Vector3d> singularPoints;

  /// Throws mf::InputError naming the first invalid option.
  void validate() const;
};

/// What refineOctree needs: the boundary surface for the boundary criterion, the mesh and its
/// connection for the metric criterion (either may be null when its criterion is off).
struct OctreeRefinementInput
{
  const BoundarySurface* surface = nullptr;
  const TetMesh* mesh = nullptr;
  const Connection* connection = nullptr;
};

/// |grad A| h / |A| over the cube of node n (0 where A cannot be evaluated: centre outside).
double metricVariation(const Octree& tree,
                       int node,
                       const TetMesh& mesh,
                       const Connection& connection);

/// Refines `tree` by the chosen criteria, then balances it. Throws mf::InputError when a chosen
/// criterion lacks its input.
void refineOctree(Octree& tree,
                  const OctreeRefinementOptions& options,
                  const OctreeRefinementInput& input,
                  const ParallelFor& parallelFor = {});
} // namespace mf

#endif
