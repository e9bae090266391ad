// mfVoxelLayout: cubic voxels over a box (equal spacing on every axis, the counts each axis
// needs, padded for the coarse-to-fine levels) and the stretched grids of before.
#include "mfExpectInputError.h"
#include "mfFrameLevels.h"
#include "mfVoxelLayout.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
using Box = std::array<double, 6>;

mf::VoxelLayout depth(int d)
{
  mf::VoxelLayout layout;
  layout.depth = d;
  return layout;
}

// The levels the optimiser builds on `grid` (all inside, flat): how far the padding lets it
// coarsen.
std::size_t levels(const mf::VoxelGrid& grid)
{
  mf::FrameFieldInput in;
  in.grid = grid;
  const auto n = static_cast<std::size_t>(grid.voxelCount());
  in.mask.assign(n, 1);
  in.metricSqrt.assign(n, Eigen::Matrix3d::Identity());
  for (auto& t : in.transport)
    t.assign(n, Eigen::Quaterniond::Identity());
  return mf::buildFrameHierarchy(in, mf::FrameOptimizerOptions()).levels.size();
}
} // namespace

TEST(VoxelLayout, CubeGetsTheStretchedGridBitForBit)
{
  // On a box with equal sides nothing is padded: the grid of 2^(d+1) voxels per axis, exactly.
  const Box box{{-0.3, 0.7, 2.0, 3.0, 0.1, 1.1}};
  for (int d : {0, 2, 5}) {
    const mf::VoxelGrid cubic = mf::layVoxelGrid(box, depth(d));
    mf::VoxelLayout stretched = depth(d);
    stretched.stretched = true;
    const mf::VoxelGrid old = mf::layVoxelGrid(box, stretched);
    const mf::VoxelGrid fitted = mf::voxelGridOverBox(box, {{2 << d, 2 << d, 2 << d}});
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(cubic.dims[a], 2 << d);
      EXPECT_EQ(old.dims[a], 2 << d);
      EXPECT_EQ(cubic.spacing[a], fitted.spacing[a]) << "depth " << d << " axis " << a;
      EXPECT_EQ(cubic.origin[a], fitted.origin[a]) << "depth " << d << " axis " << a;
      EXPECT_EQ(old.spacing[a], fitted.spacing[a]);
      EXPECT_EQ(old.origin[a], fitted.origin[a]);
    }
  }
}

TEST(VoxelLayout, HalfAndQuarterBoxAtDepth5Is64By32By16CubicVoxels)
{
  const Box box{{0, 1, 0, 0.5, 0, 0.25}};
  const mf::VoxelGrid g = mf::layVoxelGrid(box, depth(5));
  EXPECT_EQ(g.dims, (std::array<int, 3>{{64, 32, 16}}));
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(g.spacing[a], 1.0 / 64);
    EXPECT_EQ(g.corner(0, 0, 0)[a], box[2 * a]);
  }
  EXPECT_EQ(g.corner(64, 32, 16), Eigen::Vector3d(1, 0.5, 0.25));
  // The stretched grid of before: 64^3 voxels, 4 : 2 : 1.
  mf::VoxelLayout stretched = depth(5);
  stretched.stretched = true;
  const mf::VoxelGrid s = mf::layVoxelGrid(box, stretched);
  EXPECT_EQ(s.voxelCount(), 64 * 64 * 64);
  EXPECT_EQ(s.spacing[0], 4 * s.spacing[2]);
  // 64 x 32 x 16 halves once (16 >= 2 * 8), then 8 < 16 stops it.
  EXPECT_EQ(levels(g), 2u);
}

TEST(VoxelLayout, ShortAxesArePaddedEvenlyForTheLevels)
{
  // h = 1/64: 64, ceil(32.64) = 33 and ceil(16.64) = 17 voxels needed. The shortest axis allows
  // one halving (8 * 2 <= 17 < 8 * 4), so every axis is padded to even: 64 x 34 x 18.
  const Box box{{0, 1, 0, 0.51, 0, 0.26}};
  const mf::VoxelGrid g = mf::layVoxelGrid(box, depth(5));
  EXPECT_EQ(g.dims, (std::array<int, 3>{{64, 34, 18}}));
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(g.spacing[a], 1.0 / 64);
    // The padding on either side is the same; the box is covered.
    const double below = box[2 * a] - g.corner(0, 0, 0)[a];
    const double above = g.corner(g.dims[0], g.dims[1], g.dims[2])[a] - box[2 * a + 1];
    EXPECT_NEAR(below, above, 1e-15);
    EXPECT_GE(below, 0.0);
    EXPECT_LT(below, g.spacing[a]);
  }
  EXPECT_EQ(levels(g), 2u);
  // Counts of 33 and 20 alone allow two and one halvings; the fewer decides (multiples of 2).
  EXPECT_EQ(mf::cubicVoxelCounts({{0, 64, 0, 33, 0, 20}}, 1.0), (std::array<int, 3>{{64, 34, 20}}));
  // All long enough for two halvings: multiples of 4 (33 -> 36), and the levels follow.
  const std::array<int, 3> n = mf::cubicVoxelCounts({{0, 64, 0, 33, 0, 40}}, 1.0);
  EXPECT_EQ(n, (std::array<int, 3>{{64, 36, 40}}));
  EXPECT_EQ(levels(mf::voxelGridOverBox({{0, 64, 0, 36, 0, 40}}, n)), 3u);
  // Shorter than the coarsest level: no halving, no padding; a flat axis gets one voxel.
  EXPECT_EQ(mf::cubicVoxelCounts({{0, 64, 0, 5, 0, 0}}, 1.0), (std::array<int, 3>{{64, 5, 1}}));
}

TEST(VoxelLayout, VoxelSizeGivenDirectly)
{
  mf::VoxelLayout layout;
  layout.voxelSize = 0.1;
  const mf::VoxelGrid g = mf::layVoxelGrid({{0, 3.2, 0, 1.6, 0, 0.8}}, layout);
  EXPECT_EQ(g.dims, (std::array<int, 3>{{32, 16, 8}}));
  EXPECT_EQ(g.spacing, Eigen::Vector3d::Constant(0.1));
  EXPECT_NEAR(g.origin[0], 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(mf::voxelSizeForDepth({{0, 3, 0, 6, 0, 1}}, 1), 1.5);
}

TEST(VoxelLayout, TheOctreesRootIsTheCubeAroundTheBox)
{
  // The longest axis is the box's own, the others padded evenly about the box's centre.
  const Box cube = mf::cubeAroundBox({{0, 1, 0, 0.5, 0, 0.25}});
  EXPECT_EQ(cube, (Box{{0, 1, -0.25, 0.75, -0.375, 0.625}}));
  const Box tall = mf::cubeAroundBox({{-1, 1, 2, 6, 0.5, 1.5}});
  EXPECT_EQ(tall, (Box{{-2, 2, 2, 6, -1, 3}}));
  const Box same{{-1, 1, -1, 1, -1, 1}};
  EXPECT_EQ(mf::cubeAroundBox(same), same);
  mftest::expectInputError([] { mf::cubeAroundBox({{0, 1, 0, std::nan(""), 0, 1}}); }, {"box"});
}

TEST(VoxelLayout, BadLayoutsAreRefusedWithTheirName)
{
  const Box unit{{0, 1, 0, 1, 0, 1}};
  mftest::expectInputError([&] { mf::layVoxelGrid(unit, depth(11)); }, {"Depth 11 is outside"});
  mf::VoxelLayout layout;
  layout.voxelSize = -1;
  mftest::expectInputError([&] { mf::layVoxelGrid(unit, layout); }, {"VoxelSize", "-1"});
  layout.voxelSize = 1e-9;
  mftest::expectInputError([&] { mf::layVoxelGrid(unit, layout); }, {"voxels along axis 0"});
  layout.voxelSize = 0.1;
  layout.stretched = true;
  mftest::expectInputError([&] { mf::layVoxelGrid(unit, layout); }, {"does not go with"});
  layout = mf::VoxelLayout();
  layout.dimensions = {{4, 0, 4}};
  mftest::expectInputError([&] { mf::layVoxelGrid(unit, layout); }, {"Dimensions must be all"});
  mftest::expectInputError(
    [&] {
      mf::layVoxelGrid({{0, 1, 0, std::nan(""), 0, 1}}, depth(2));
    },
    {"axis 1"});
  mftest::expectInputError(
    [&] {
      mf::layVoxelGrid({{0, 0, 0, 0, 1, 1}}, depth(2));
    },
    {"zero extent along every axis"});
  layout = depth(2);
  layout.stretched = true;
  mftest::expectInputError(
    [&] {
      mf::layVoxelGrid({{0, 1, 0, 0, 0, 1}}, layout);
    },
    {"zero extent along axis 1"});
}

TEST(VoxelLayout, VoxelSizeCoarserThanDepthZeroIsRefused)
{
  // Depth 0 (h = half the longest side, 2 x 1 x 1 here) is the coarsest grid; a larger h gave one
  // voxel, and h = 1e300 put its centre at the box corner (the padding's round-off).
  const Box box{{0, 1, 0, 0.5, 0, 0.25}};
  mf::VoxelLayout layout;
  layout.voxelSize = 0.5;
  EXPECT_EQ(mf::layVoxelGrid(box, layout).dims, (std::array<int, 3>{{2, 1, 1}}));
  for (double h : {0.51, 1.0, 1e300}) {
    layout.voxelSize = h;
    mftest::expectInputError([&] { mf::layVoxelGrid(box, layout); },
                             {"is larger than half the longest side of the box, 0.5"});
  }
}

TEST(VoxelLayout, BoxOutsideThePredicatesRangeIsRefused)
{
  // A 1e-200 box made the transports crawl through subnormal arithmetic (minutes for 64 voxels).
  for (const Box& box : {Box{{0, 1e-200, 0, 1e-200, 0, 1e-200}},
                         Box{{0, 1e31, 0, 1, 0, 1}},
                         Box{{1e31, 1e31 + 1e20, 0, 1, 0, 1}}}) {
    mftest::expectInputError([&] { mf::layVoxelGrid(box, depth(2)); },
                             {"is out of range", "within [1e-30, 1e+30]"});
  }
  EXPECT_EQ(mf::layVoxelGrid({{0, 1e-29, 0, 1e-29, 0, 1e-29}}, depth(1)).dims[0], 4);
}
