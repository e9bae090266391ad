#ifndef mfVoxelGrid_h
#define mfVoxelGrid_h
// The regular voxel grid every stage after the rotation coefficients works on (the coefficients
// image of vtkMFRotationCoefficients, the optimiser's levels, the singularity loops, the export's
// SH lattice), so that they agree on one index order and one voxel geometry.
//
// Voxel (i, j, k) has linear index i + nx (j + ny k) (VTK image order) and centre
// origin + (i, j, k) * spacing; corner (ci, cj, ck), 0 <= ci <= nx etc., lies at
// origin + (ci - 1/2, cj - 1/2, ck - 1/2) * spacing. The index helpers are inline: they sit in the
// optimiser's innermost loops.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mf {
struct VoxelGrid
{
  std::array<int, 3> dims{{0, 0, 0}};
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(); ///< centre of voxel (0, 0, 0)
  Eigen::Vector3d spacing = Eigen::Vector3d::Ones();

  long long voxelCount() const { return (long long)dims[0] * dims[1] * dims[2]; }
  /// 32-bit index, for code that bounds the grid to int (see voxelIndex() for 64 bits).
  int index(int i, int j, int k) const { return i + dims[0] * (j + dims[1] * k); }
  Eigen::Vector3d centre(int i, int j, int k) const
  {
    return origin + Eigen::Vector3d(i, j, k).cwiseProduct(spacing);
  }
  /// Position of voxel corner (ci, cj, ck).
  Eigen::Vector3d corner(int ci, int cj, int ck) const
  {
    return origin + Eigen::Vector3d(ci - 0.5, cj - 0.5, ck - 0.5).cwiseProduct(spacing);
  }
};

/// 64-bit index of voxel (i, j, k).
inline long long voxelIndex(const VoxelGrid& g, int i, int j, int k)
{
  return i + static_cast<long long>(g.dims[0]) * (j + static_cast<long long>(g.dims[1]) * k);
}

/// (i, j, k) of voxel v.
inline std::array<int, 3> voxelIjk(const VoxelGrid& g, long long v)
{
  const long long nx = g.dims[0], ny = g.dims[1];
  return {
    {static_cast<int>(v % nx), static_cast<int>((v / nx) % ny), static_cast<int>(v / (nx * ny))}};
}

/// Centre of voxel v.
inline Eigen::Vector3d voxelCentre(const VoxelGrid& g, long long v)
{
  const auto c = voxelIjk(g, v);
  return g.origin + Eigen::Vector3d(c[0] * g.spacing[0], c[1] * g.spacing[1], c[2] * g.spacing[2]);
}

/// Index offset of a step +1 along axis a.
inline long long voxelStride(const VoxelGrid& g, int a)
{
  return a == 0 ? 1 : a == 1 ? g.dims[0] : static_cast<long long>(g.dims[0]) * g.dims[1];
}

/// A voxel is on the boundary when it is inside and one of its 6 neighbours is masked or outside
/// the grid.
bool isBoundaryVoxel(const VoxelGrid& grid, const std::vector<unsigned char>& mask, long long v);

/// How error messages name voxel v: "voxel v (i, j, k)", or "voxel (i, j, k)" without the index.
std::string voxelName(const VoxelGrid& grid, long long v, bool withIndex = true);

// Links of a voxel to its 6 neighbours as one byte: bit a (0..2) set when it is coupled to
// v + e_a, bit 3 + a when coupled to v - e_a (that voxel's bit a).
inline bool plusLink(std::uint8_t links, int a)
{
  return (links >> a) & 1u;
}
inline bool minusLink(std::uint8_t links, int a)
{
  return (links >> (3 + a)) & 1u;
}
} // namespace mf

#endif
