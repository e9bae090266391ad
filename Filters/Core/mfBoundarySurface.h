#ifndef mfBoundarySurface_h
#define mfBoundarySurface_h
// The boundary normals that constrain the frames of boundary voxels (MATH.md section 5): from the
// nearest triangles of the domain's boundary surface (a bucket grid over the boundary faces of
// the tet mesh), or from the voxel mask alone when there is no surface.
#include "mfParallel.h"
#include "mfVoxelGrid.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace mf {
/// Unit boundary normals (Euclidean, either sign) of one voxel: count 0 (interior), 1, 2 or 3.
struct BoundaryNormals
{
  int count = 0;
  Eigen::Vector3d n[3];
};

/// Normals from the mask alone: the axis directions in which the voxel's neighbour is missing
/// (exact for an axis-aligned box, a staircase for anything else). Empty normals elsewhere.
std::vector<BoundaryNormals> maskBoundaryNormals(const VoxelGrid& grid,
                                                 const std::vector<unsigned char>& mask);

/// Nearest-triangle queries on a triangulated boundary surface (the boundary faces of a tet mesh).
/// Triangle orientation does not matter (a frame is aligned with a line, not a direction).
class BoundarySurface
{
public:
  BoundarySurface() = default;
  /// Throws mf::InputError on a non-finite or degenerate (zero-area) triangle, naming it.
  explicit BoundarySurface(std::vector<std::array<Eigen::Vector3d, 3>> triangles);

  bool empty() const { return this->Triangles.empty(); }
  /// Unit normals of the triangles nearest to x: every triangle within `tieTolerance` of the
  /// smallest distance counts, normals closer than 30 degrees to an earlier one are merged, and
  /// the result (at most 3, nearest first, ties in lexicographic normal order) is independent of
  /// the triangle order. *distance receives the smallest distance.
  BoundaryNormals nearestNormals(const Eigen::Vector3d& x,
                                 double tieTolerance,
                                 double* distance = nullptr) const;

private:
  std::vector<std::array<Eigen::Vector3d, 3>> Triangles;
  std::vector<Eigen::Vector3d> Normals;
  // Uniform bucket grid over the triangles' bounding boxes.
  Eigen::Vector3d Lower = Eigen::Vector3d::Zero();
  double Cell = 1;
  std::array<int, 3> Cells{{0, 0, 0}};
  std::vector<int> CellStart; // CSR: triangles of cell c at CellItems[CellStart[c] .. c+1]
  std::vector<int> CellItems;
};

/// Normals of the boundary voxels from the nearest triangles of `surface` (ties within 1e-6 of the
/// smallest voxel spacing), empty normals elsewhere.
std::vector<BoundaryNormals> surfaceBoundaryNormals(const VoxelGrid& grid,
                                                    const std::vector<unsigned char>& mask,
                                                    const BoundarySurface& surface,
                                                    const ParallelFor& parallelFor = ParallelFor());
} // namespace mf

#endif
