#ifndef mfOctreeSingularities_h
#define mfOctreeSingularities_h
// Singular curves of a frame field on the leaves of an octree (docs/adaptive.md): loops through
// the leaves around every elementary edge of the tree, then the graph builder of the voxel grid
// (mfSingularGraph.h).
//
// An elementary edge is an edge of a leaf that no finer leaf subdivides: the edge of a level-l
// leaf along axis a whose four quadrant neighbours (the cells just beside it across the two other
// axes) all lie in leaves of level <= l. Each such leaf contains the whole edge in its closure
// (coarser cubes are aligned with finer ones), the leaves around the edge are face neighbours in
// cyclic order, and a coarse leaf covering two quadrants appears once: the loop has 4 leaves
// (conforming edge) or 3 (an edge of fine leaves lying on a coarse leaf's face, the
// non-conforming case). The edges tile every line of the tree's edge lattice without overlap, so
// a singular curve is a chain of them, as on the voxel grid. Every consecutive pair of a loop is
// matched through the transport of its own face (mfSingularities.h: G_xy nearest to
// R_x^T R_xy^T R_y), and G_loop, the product in loop order, is classified with the loop normal
// e_a (right-hand order of the quadrants (-,-), (+,-), (+,+), (-,+) in the axes a+1, a+2), in the
// coordinates A e_a of the first leaf's frame. On a uniform tree the loops, elements and edges
// are exactly those of extractSingularities on the uniform grid.
#include "mfOctree.h"
#include "mfOctreeCoefficients.h"
#include "mfParallel.h"
#include "mfSingularGraph.h"
#include "mfSingularities.h"

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace mf {
struct OctreeSingularityCounts
{
  long long loopsTested = 0;    ///< elementary interior edges whose leaves are inside and coupled
  long long threeLeafLoops = 0; ///< of which around a non-conforming edge
  std::array<int, SingularityTypeCount> edgeCounts{{}}; ///< singular edges per loop type
  double maxHolonomyAngle = 0; ///< of the transports around the tested loops (radians)
};

/// The singular edges of `rotation` (one per leaf of the cut) as a network for
/// buildSingularGraph: points at the tree's corners, one edge per elementary edge whose loop is
/// not the identity. Boundary points: corners touching a leaf outside the domain or the box;
/// smoothing box: the smallest cube size of the edges at the point; length unit: the largest.
/// Throws mf::InputError on inconsistent sizes or an unusable rotation. The leaves are scanned
/// in blocks through parallelFor (empty: in this thread); the result does not depend on it.
SingularNetwork octreeSingularNetwork(const Octree& tree,
                                      const OctreeLeaves& leaves,
                                      const OctreeCoefficients& coefficients,
                                      const std::vector<Eigen::Quaterniond>& rotation,
                                      double alignmentThreshold = 0.5,
                                      OctreeSingularityCounts* counts = nullptr,
                                      const ParallelFor& parallelFor = {});
} // namespace mf

#endif
