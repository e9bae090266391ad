// Tests of mfVoxelGrid: index order and its inverse, strides, centres and corners, the boundary
// test and the names used in error messages.
#include "mfVoxelGrid.h"

#include <gtest/gtest.h>

#include <vector>

namespace {
TEST(VoxelGrid, IndexCentreAndBoundary)
{
  mf::VoxelGrid g;
  g.dims = {{4, 3, 2}};
  g.origin = Eigen::Vector3d(1, 2, 3);
  g.spacing = Eigen::Vector3d(0.5, 0.25, 2);
  EXPECT_EQ(g.voxelCount(), 24);
  for (long long v = 0; v < g.voxelCount(); ++v) {
    const auto c = mf::voxelIjk(g, v);
    EXPECT_EQ(mf::voxelIndex(g, c[0], c[1], c[2]), v);
    EXPECT_EQ(g.index(c[0], c[1], c[2]), v);
    EXPECT_EQ(mf::voxelCentre(g, v), g.centre(c[0], c[1], c[2]));
  }
  EXPECT_EQ(mf::voxelStride(g, 0), 1);
  EXPECT_EQ(mf::voxelStride(g, 1), 4);
  EXPECT_EQ(mf::voxelStride(g, 2), 12);
  EXPECT_EQ(g.corner(0, 0, 0), Eigen::Vector3d(0.75, 1.875, 2));
  EXPECT_EQ(mf::voxelName(g, 13), "voxel 13 (1, 0, 1)");
  EXPECT_EQ(mf::voxelName(g, 13, false), "voxel (1, 0, 1)");

  // A 4 x 3 x 3 block with everything inside: only the centre column is interior.
  g.dims = {{4, 3, 3}};
  std::vector<unsigned char> mask(g.voxelCount(), 1);
  int interior = 0;
  for (long long v = 0; v < g.voxelCount(); ++v)
    interior += mf::isBoundaryVoxel(g, mask, v) ? 0 : 1;
  EXPECT_EQ(interior, 2);
  mask[mf::voxelIndex(g, 1, 1, 1)] = 0; // masked: not a boundary voxel, its neighbour becomes one
  EXPECT_FALSE(mf::isBoundaryVoxel(g, mask, mf::voxelIndex(g, 1, 1, 1)));
  EXPECT_TRUE(mf::isBoundaryVoxel(g, mask, mf::voxelIndex(g, 2, 1, 1)));

  EXPECT_TRUE(mf::plusLink(0b000010, 1));
  EXPECT_FALSE(mf::minusLink(0b000010, 1));
  EXPECT_TRUE(mf::minusLink(0b010000, 1));
}
} // namespace
