#ifndef mfOctree_h
#define mfOctree_h
// The adaptive grid of the method: an octree over a box, each cube divided into eight where
// resolution is needed, 2:1 balanced between face neighbours (docs/adaptive.md). run --adaptive
// lays it over the cube around the mesh (mf::cubeAroundBox), so that its leaves are cubes.
//
// Level l has 2^l cells per axis (the project's depth d, 2^(d+1) voxels per axis, is level d + 1);
// node (l, i, j, k) covers cells [i 2^(m-l), (i+1) 2^(m-l)) of the finest grid (level m =
// maxLevel) along x, and so on. Its geometry is that of voxel (i, j, k) of levelGrid(l), the
// VoxelGrid of a uniform depth-(l - 1) run, so a uniform tree reproduces the uniform grid exactly.
//
// A *cut* at level c is the tree as if every node of level c were a leaf: the leaves of level
// <= c and the nodes of level c. The solver runs coarse to fine over the cuts
// (mfOctreeOptimizer.h); the cut of a 2:1 balanced tree is 2:1 balanced (two face neighbours of
// levels a, b keep |min(a, c) - min(b, c)| <= 1).
#include "mfParallel.h"
#include "mfVoxelGrid.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <functional>
#include <vector>

namespace mf {
struct OctreeNode
{
  int level = 0;
  std::array<int, 3> ijk{{0, 0, 0}};
  int parent = -1;
  /// First of the 8 consecutive children (octant o = di + 2 dj + 4 dk), -1 for a leaf.
  int child = -1;
};

class Octree
{
public:
  /// The root covers `box` (xmin, xmax, ymin, ymax, zmin, zmax; each extent finite and > 0);
  /// maxLevel in [1, 15]. Throws mf::InputError otherwise.
  Octree(const std::array<double, 6>& box, int maxLevel);

  int maxLevel() const { return this->MaxLevel; }
  const std::array<double, 6>& box() const { return this->Box; }
  long long nodeCount() const { return static_cast<long long>(this->Nodes.size()); }
  const OctreeNode& node(int n) const { return this->Nodes[static_cast<std::size_t>(n)]; }
  bool isLeaf(int n) const { return this->node(n).child < 0; }

  /// The uniform grid of level l (2^l voxels per axis over the box).
  VoxelGrid levelGrid(int level) const;
  /// Edge lengths of a cube of level l.
  Eigen::Vector3d cellSize(int level) const;
  Eigen::Vector3d centre(int n) const;

  /// Splits leaf n (below maxLevel) into 8 children. Throws mf::InputError otherwise.
  void split(int n);
  /// Splits every leaf below maxLevel for which wants(n) is true, then tests its children, level
  /// by level (wants is evaluated concurrently through the hook for the leaves of one level, so it
  /// must be thread-safe; the tree does not change during those calls).
  void refine(const std::function<bool(int node)>& wants, const ParallelFor& parallelFor = {});
  /// Splits leaves until the levels of face-neighbouring leaves differ by at most one (the finest
  /// leaves first; each split can only ask coarser leaves to split, so one sweep per level ends).
  void balance();

  /// The node whose cube contains finest cell `cell` (coordinates in [0, 2^maxLevel)) and that is
  /// a leaf of the cut at `cutLevel`.
  int locateCell(const std::array<int, 3>& cell, int cutLevel) const;
  /// The node (l, ijk) if the tree has it, else the leaf that contains it; descends no deeper than
  /// cutLevel. -1 when ijk is outside [0, 2^l).
  int find(int level, const std::array<int, 3>& ijk, int cutLevel) const;
  /// find() by a walk from node `start`: up to the first ancestor that contains (level, ijk), then
  /// down. The same result; for a target near `start` (a neighbour's cell) it visits a few nodes
  /// close in memory instead of a path from the root.
  int findFrom(int start, int level, const std::array<int, 3>& ijk, int cutLevel) const;

private:
  std::array<double, 6> Box;
  int MaxLevel;
  std::vector<OctreeNode> Nodes;
};

/// The leaves of the cut at `level` (a level >= maxLevel: the tree's own leaves), in depth-first
/// order (octants in order: a Morton order, so neighbours are mostly close in memory).
struct OctreeLeaves
{
  int cutLevel = 0;
  std::vector<int> nodes;      ///< leaf -> node
  std::vector<int> leafOfNode; ///< node -> leaf, -1 for nodes that are not leaves of the cut
  int finestLevel = 0;         ///< the largest level among the leaves

  long long size() const { return static_cast<long long>(this->nodes.size()); }
};
OctreeLeaves octreeLeaves(const Octree& tree, int cutLevel);

/// Two face-neighbouring leaves: their contact is one face of the smaller (or of either, at the
/// same level), because the cubes of coarser levels are aligned with those of finer ones.
struct OctreeFace
{
  int lower = -1; ///< leaf on the lower side along `axis`
  int upper = -1; ///< leaf on the upper side
  int axis = 0;
  double area = 0;     ///< contact area: the face of the smaller leaf
  double distance = 0; ///< normal distance of the centres: (h_lower + h_upper) / 2 along axis
};

/// Every pair of face-neighbouring leaves of the cut once: a same-level pair from its lower leaf,
/// a coarse-fine pair from the fine leaf (one face per fine neighbour). Ordered by the leaf that
/// records it, then axis, then side.
std::vector<OctreeFace> octreeFaces(const Octree& tree, const OctreeLeaves& leaves);

/// The largest level difference over the faces (<= 1 for a balanced tree).
int maxFaceLevelJump(const Octree& tree,
                     const OctreeLeaves& leaves,
                     const std::vector<OctreeFace>& faces);

/// For every voxel of levelGrid(level) (VTK order) the leaf that contains the voxel's centre cell
/// (a leaf finer than the voxel: the one at the finest cell (2^(m-l-1) per axis) above the
/// voxel's lower corner, i.e. just above its centre; a coarser leaf: the one that contains it).
std::vector<int> resampleOctreeLeaves(const Octree& tree, const OctreeLeaves& leaves, int level);
} // namespace mf

#endif
