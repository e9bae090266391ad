#include "mfVoxelGrid.h"

#include <sstream>

namespace mf {
bool isBoundaryVoxel(const VoxelGrid& g, const std::vector<unsigned char>& mask, long long v)
{
  if (!mask[static_cast<std::size_t>(v)])
    return false;
  const auto c = voxelIjk(g, v);
  for (int a = 0; a < 3; ++a) {
    if (c[a] == 0 || c[a] + 1 == g.dims[a] || !mask[v - voxelStride(g, a)] ||
        !mask[v + voxelStride(g, a)])
      return true;
  }
  return false;
}

std::string voxelName(const VoxelGrid& g, long long v, bool withIndex)
{
  const auto c = voxelIjk(g, v);
  std::ostringstream s;
  s << "voxel ";
  if (withIndex)
    s << v << " ";
  s << "(" << c[0] << ", " << c[1] << ", " << c[2] << ")";
  return s.str();
}
} // namespace mf
