#include "mfVoxelLayout.h"

#include "mfError.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace mf {
namespace {
constexpr long long kMaximumAxisVoxels = 1 << 20;
constexpr double kMinimumExtent = 1e-30, kMaximumExtent = 1e30;

} // namespace

void checkVoxelBox(const std::array<double, 6>& box)
{
  for (int a = 0; a < 3; ++a) {
    const double lo = box[2 * a], hi = box[2 * a + 1];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo <= hi)) {
      std::ostringstream msg;
      msg << "the voxel box must be finite with min <= max on every axis; axis " << a << " has ["
          << lo << ", " << hi << "]";
      throw InputError(msg.str());
    }
  }
  // The exact predicates of the segment walk under- or overflow beyond (the range `mesh --box`
  // accepts): a box of 1e-200 made the transports crawl through subnormal arithmetic.
  double longest = 0, scale = 0;
  for (int a = 0; a < 3; ++a) {
    longest = std::max(longest, box[2 * a + 1] - box[2 * a]);
    scale = std::max({scale, std::abs(box[2 * a]), std::abs(box[2 * a + 1])});
  }
  if (longest > 0 &&
      (longest < kMinimumExtent || longest > kMaximumExtent || scale > kMaximumExtent)) {
    std::ostringstream msg;
    msg << "the voxel box [" << box[0] << ", " << box[1] << "] x [" << box[2] << ", " << box[3]
        << "] x [" << box[4] << ", " << box[5] << "] is out of range: its longest side and its "
        << "coordinates must lie within [" << kMinimumExtent << ", " << kMaximumExtent
        << "] (the exact predicates under- or overflow beyond)";
    throw InputError(msg.str());
  }
}

void VoxelLayout::validate() const
{
  const bool explicitDims =
    this->dimensions[0] > 0 && this->dimensions[1] > 0 && this->dimensions[2] > 0;
  if (!explicitDims &&
      (this->dimensions[0] != 0 || this->dimensions[1] != 0 || this->dimensions[2] != 0)) {
    std::ostringstream msg;
    msg << "Dimensions must be all > 0 (explicit voxel counts) or all 0 (use Depth or VoxelSize); "
           "got "
        << this->dimensions[0] << " " << this->dimensions[1] << " " << this->dimensions[2] << ".";
    throw InputError(msg.str());
  }
  if (!(this->voxelSize >= 0) || !std::isfinite(this->voxelSize)) {
    std::ostringstream msg;
    msg << "VoxelSize must be finite and > 0 (or 0: from Depth); got " << this->voxelSize << ".";
    throw InputError(msg.str());
  }
  if (this->voxelSize > 0 && (this->stretched || explicitDims)) {
    throw InputError("VoxelSize gives cubic voxels: it does not go with stretched voxels or "
                     "explicit Dimensions");
  }
  if (!explicitDims && this->voxelSize == 0 &&
      (this->depth < 0 || this->depth > kMaximumVoxelDepth)) {
    std::ostringstream msg;
    msg << "Depth " << this->depth << " is outside [0, " << kMaximumVoxelDepth
        << "] (depth d means 2^(d+1) voxels along the longest side).";
    throw InputError(msg.str());
  }
  if (this->coarsestSize < 1) {
    throw InputError("the coarsest size of the voxel layout must be >= 1, got " +
                     std::to_string(this->coarsestSize));
  }
}

bool VoxelLayout::cubic() const
{
  return !this->stretched &&
         !(this->dimensions[0] > 0 && this->dimensions[1] > 0 && this->dimensions[2] > 0);
}

VoxelGrid voxelGridOverBox(const std::array<double, 6>& box, const std::array<int, 3>& dims)
{
  VoxelGrid grid;
  grid.dims = dims;
  for (int a = 0; a < 3; ++a) {
    grid.spacing[a] = (box[2 * a + 1] - box[2 * a]) / dims[a];
    grid.origin[a] = box[2 * a] + 0.5 * grid.spacing[a];
  }
  return grid;
}

std::array<int, 3> cubicVoxelCounts(const std::array<double, 6>& box, double h, int coarsestSize)
{
  checkVoxelBox(box);
  if (!(h > 0) || !std::isfinite(h)) {
    std::ostringstream msg;
    msg << "the voxel size must be finite and > 0; got " << h;
    throw InputError(msg.str());
  }
  std::array<long long, 3> n{{1, 1, 1}};
  for (int a = 0; a < 3; ++a) {
    // A billionth of a voxel is rounding (extent / h of a box side that is a multiple of h), not
    // a voxel more.
    const double need = std::ceil((box[2 * a + 1] - box[2 * a]) / h - 1e-9);
    if (!(need <= static_cast<double>(kMaximumAxisVoxels))) {
      std::ostringstream msg;
      msg << "voxel size " << h << " needs " << need << " voxels along axis " << a << ", more than "
          << kMaximumAxisVoxels;
      throw InputError(msg.str());
    }
    n[a] = std::max(1LL, static_cast<long long>(need));
  }
  // k: the halvings the shortest axis allows (coarsestSize 2^k <= its count).
  int k = 64;
  for (int a = 0; a < 3; ++a) {
    int ka = 0;
    while (static_cast<long long>(coarsestSize) << (ka + 1) <= n[a])
      ++ka;
    k = std::min(k, ka);
  }
  const long long block = 1LL << k;
  std::array<int, 3> dims;
  for (int a = 0; a < 3; ++a)
    dims[a] = static_cast<int>((n[a] + block - 1) / block * block);
  return dims;
}

double voxelSizeForDepth(const std::array<double, 6>& box, int depth)
{
  checkVoxelBox(box);
  double longest = 0;
  for (int a = 0; a < 3; ++a)
    longest = std::max(longest, box[2 * a + 1] - box[2 * a]);
  return longest / std::ldexp(1.0, depth + 1);
}

std::array<double, 6> cubeAroundBox(const std::array<double, 6>& box)
{
  const double side = 2 * voxelSizeForDepth(box, 0); // the longest side (validates the box)
  std::array<double, 6> cube;
  for (int a = 0; a < 3; ++a) {
    const double centre = 0.5 * (box[2 * a] + box[2 * a + 1]);
    // min / max: round-off of the centre must not shave the box (the longest axis is the box's).
    cube[2 * a] = std::min(box[2 * a], centre - 0.5 * side);
    cube[2 * a + 1] = std::max(box[2 * a + 1], centre + 0.5 * side);
  }
  return cube;
}

VoxelGrid layVoxelGrid(const std::array<double, 6>& box, const VoxelLayout& layout)
{
  layout.validate();
  checkVoxelBox(box);
  if (!layout.cubic()) {
    std::array<int, 3> dims = layout.dimensions;
    if (layout.stretched)
      dims[0] = dims[1] = dims[2] = 2 << layout.depth;
    for (int a = 0; a < 3; ++a)
      if (!(box[2 * a + 1] > box[2 * a]))
        throw InputError("the voxel box has zero extent along axis " + std::to_string(a) +
                         ": stretched voxels need a box of positive extent on every axis");
    return voxelGridOverBox(box, dims);
  }
  const double h = layout.voxelSize > 0 ? layout.voxelSize : voxelSizeForDepth(box, layout.depth);
  // Coarser than depth 0 (two voxels along the longest side) is no field: one voxel, and a huge h
  // loses the box in the padding's round-off (h = 1e300 put the voxel's centre at the box corner).
  const double coarsest = voxelSizeForDepth(box, 0);
  if (layout.voxelSize > 0 && coarsest > 0 && layout.voxelSize > coarsest * (1 + 1e-9)) {
    std::ostringstream msg;
    msg << "the voxel size " << layout.voxelSize
        << " (VoxelSize, --voxel-size) is larger than half "
        << "the longest side of the box, " << coarsest << ": depth 0's two voxels along it are the "
        << "coarsest grid";
    throw InputError(msg.str());
  }
  if (!(h > 0))
    throw InputError("the voxel box has zero extent along every axis: give a box (or a mesh) of "
                     "positive size");
  VoxelGrid grid;
  grid.dims = cubicVoxelCounts(box, h, layout.coarsestSize);
  for (int a = 0; a < 3; ++a) {
    // Where the box is a whole number of voxels the padding is exactly 0 and the grid is the
    // stretched one's bit for bit (a cube).
    const double padding = grid.dims[a] * h - (box[2 * a + 1] - box[2 * a]);
    grid.spacing[a] = h;
    grid.origin[a] = box[2 * a] - 0.5 * padding + 0.5 * h;
  }
  return grid;
}
} // namespace mf
