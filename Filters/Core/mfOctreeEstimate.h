#ifndef mfOctreeEstimate_h
#define mfOctreeEstimate_h
// How many leaves refineOctree will make, known before the fine levels are allocated
// (docs/adaptive.md): the tree is built and counted exactly up to the deepest level whose nodes fit
// a budget, and the splits below it are extrapolated per criterion from the splits each criterion
// asks for at the last two counted levels (their ratio, at most 8, per level):
//  * base (every node below minimumLevel): all 8^l nodes of level l, exactly;
//  * boundary: the cubes within a fixed number of cube sizes of a surface, about 4 times more
//    per level (the factor used where the level before had none);
//  * singular curves: the same around curves, about 2 times more;
//  * metric and holonomy: their thresholds are relative to the cube size, so the set they refine
//    changes with the level in a way only the metric knows (8 where the level before had none).
// The overlap of the criteria and the splits the 2:1 balance adds are carried over from the
// counted levels as ratios. Exact when the whole tree fits the budget. Measured against the real
// trees (docs/adaptive.md): 0.87 to 0.99 of the ball's leaves, 1.0 to 1.25 of the 2D analogue's.
#include "mfOctree.h"
#include "mfOctreeRefinement.h"
#include "mfParallel.h"

#include <array>
#include <vector>

namespace mf {
struct OctreeLeafEstimate
{
  /// The tree was built and counted up to this level (== the finest level: the count is exact).
  int countedLevel = 0;
  /// Leaves of the balanced tree capped at countedLevel.
  long long countedLeaves = 0;
  /// The estimate of the leaves of the tree at the finest level.
  double leaves = 0;
  /// The share of the counted tree's leaves whose centre lies in the mesh (input.mesh; 1 without
  /// one): the inside leaves are the solve's unknowns.
  double insideShare = 1;
  /// Estimated splits per level (0 .. finest - 1), counted up to countedLevel - 1.
  std::vector<double> levelSplits;

  bool exact() const { return this->leaves == static_cast<double>(this->countedLeaves); }
};

/// The leaves of the tree refineOctree(Octree(box, maxLevel), options, input) builds (and the
/// share inside input.mesh). The counted
/// trees keep at most about nodeBudget nodes. Throws mf::InputError as refineOctree.
OctreeLeafEstimate estimateOctreeLeaves(const std::array<double, 6>& box,
                                        int maxLevel,
                                        const OctreeRefinementOptions& options,
                                        const OctreeRefinementInput& input,
                                        long long nodeBudget = 1LL << 21,
                                        const ParallelFor& parallelFor = {});
} // namespace mf

#endif
