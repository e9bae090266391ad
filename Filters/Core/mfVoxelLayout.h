#ifndef mfVoxelLayout_h
#define mfVoxelLayout_h
// How the voxel grid is laid over a box (the mesh's bounding box, or one the user gives).
//
// Cubic voxels (the default): one voxel size h on every axis, from the depth d (h = longest side
// of the box / 2^(d+1), so that the longest side gets 2^(d+1) voxels) or given directly. Each
// axis gets the voxels it needs to cover the box, ceil(extent / h), padded to a multiple of 2^k so
// that the coarse-to-fine hierarchy (mfFrameLevels.h: halve while every axis is even and at least
// 2 * coarsestSize) still halves k times, k as large as the shortest axis allows; the padding is
// split evenly on both sides of the box. On a box with equal sides this is exactly the grid of
// 2^(d+1) voxels per axis.
//
// Stretched voxels (on request, the grids before cubic voxels): a fixed count per axis, 2^(d+1)
// or explicit dimensions, fitted to the box, so that a non-cubic box gets non-cubic voxels.
#include "mfVoxelGrid.h"

#include <array>

namespace mf {
/// The optimiser's default coarsest level (FrameOptimizerOptions::coarsestSize), which the cubic
/// layout pads for.
constexpr int kDefaultCoarsestSize = 8;

/// The largest depth accepted: 2^11 voxels along the longest side.
constexpr int kMaximumVoxelDepth = 10;

struct VoxelLayout
{
  /// Depth d in [0, kMaximumVoxelDepth]: 2^(d+1) voxels along the longest side (cubic) or along
  /// every axis (stretched). Unused when voxelSize or dimensions are set.
  int depth = 4;
  /// > 0: the cubic voxels' size h itself (then depth is unused); 0: from depth.
  double voxelSize = 0;
  /// 2^(depth+1) voxels along every axis, stretched to the box.
  bool stretched = false;
  /// All > 0: exactly these counts, stretched to the box (all 0: not used).
  std::array<int, 3> dimensions{{0, 0, 0}};
  /// The coarsest level the padding is for (>= 1).
  int coarsestSize = kDefaultCoarsestSize;

  /// Throws mf::InputError naming the first invalid setting (or an invalid combination).
  void validate() const;
  /// Whether the voxel counts depend on the box (cubic voxels), not only on the settings.
  bool cubic() const;
};

/// Throws mf::InputError unless box (xmin, xmax, ymin, ymax, zmin, zmax) is finite with min <= max
/// on every axis and, unless it is a point, its longest side and coordinates lie within
/// [1e-30, 1e30] (the range of `mesh --box`, where the exact predicates neither under- nor
/// overflow).
void checkVoxelBox(const std::array<double, 6>& box);

/// The grid of dims voxels covering box (xmin, xmax, ymin, ymax, zmin, zmax): spacing = extent /
/// dims, origin = the centre of voxel (0, 0, 0) = box minimum + half a voxel.
VoxelGrid voxelGridOverBox(const std::array<double, 6>& box, const std::array<int, 3>& dims);

/// Cubic voxels of size h over box: per axis max(1, ceil(extent / h)), padded as described above.
/// Throws mf::InputError if h is not finite and > 0, the box is not finite with min <= max, or an
/// axis would need more than 2^20 voxels.
std::array<int, 3> cubicVoxelCounts(const std::array<double, 6>& box,
                                    double h,
                                    int coarsestSize = kDefaultCoarsestSize);

/// The voxel size of depth d over box: its longest side / 2^(d+1).
double voxelSizeForDepth(const std::array<double, 6>& box, int depth);

/// The cube of side the longest extent of box, centred on it (the padding split evenly on both
/// sides of the short axes, as the cubic layout does): the root of the adaptive octree, so that its
/// leaves are cubes at every level. Throws mf::InputError as voxelSizeForDepth().
std::array<double, 6> cubeAroundBox(const std::array<double, 6>& box);

/// The grid `layout` lays over `box`. Throws mf::InputError for an invalid layout, a box that is
/// not finite with min <= max, a box of zero extent along an axis whose voxels are stretched to
/// it (or along every axis), or too many voxels along an axis.
VoxelGrid layVoxelGrid(const std::array<double, 6>& box, const VoxelLayout& layout);
} // namespace mf

#endif
