// Tests of mfFrameLevels: the restriction of the optimiser's input to a coarser grid (second
// order for a flat connection, masks and rows with missing fine voxels).
#include "mfError.h"
#include "mfFrameLevels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {
// Every voxel of [0, 1]^3 inside, flat metric, identity transports.
mf::FrameFieldInput cubeInput(int n)
{
  mf::FrameFieldInput in;
  in.grid.dims = {{n, n, n}};
  in.grid.spacing = Vector3d::Constant(1.0 / n);
  in.grid.origin = 0.5 * in.grid.spacing;
  in.mask.assign(in.grid.voxelCount(), 1);
  in.metricSqrt.assign(in.mask.size(), Matrix3d::Identity());
  for (auto& t : in.transport)
    t.assign(in.mask.size(), Quaterniond::Identity());
  return in;
}

TEST(FrameLevels, RestrictionOfAFlatConnectionIsNearlyFlat)
{
  // A flat connection in a smooth gauge: T_qp = Q(p) Q(q)^T (loop holonomy exactly I).
  auto Q = [](const Vector3d& x) {
    return Quaterniond(Eigen::AngleAxisd(0.7 * std::sin(2 * x.x()) + x.y() * x.z(),
                                         Vector3d(1, 2 * x.z(), 0.5 + x.x()).normalized()));
  };
  for (const int n : {16, 32}) {
    mf::FrameFieldInput in = cubeInput(n);
    for (long long v = 0; v < in.grid.voxelCount(); ++v) {
      const auto c = mf::voxelIjk(in.grid, v);
      for (int a = 0; a < 3; ++a) {
        if (c[a] + 1 < n) {
          const Vector3d p = mf::voxelCentre(in.grid, v);
          in.transport[a][v] = Q(p + in.grid.spacing[a] * Vector3d::Unit(a)) * Q(p).conjugate();
        }
      }
    }
    EXPECT_LT(mf::maxLoopHolonomy(in), 1e-12);
    const mf::FrameFieldInput c = mf::restrictFrameFieldInput(in);
    EXPECT_EQ(c.grid.dims[0], n / 2);
    EXPECT_NEAR(c.grid.spacing[0], 2.0 / n, 1e-15);
    EXPECT_NEAR(c.grid.origin[0], 1.0 / n, 1e-15);
    // Second order: the coarse transports are the flat ones between the coarse centres up to
    // O(h^2), and the coarse loops close up to O(h^3) per loop.
    double err = 0;
    for (long long V = 0; V < c.grid.voxelCount(); ++V) {
      const auto C = mf::voxelIjk(c.grid, V);
      for (int a = 0; a < 3; ++a) {
        if (C[a] + 1 >= c.grid.dims[a])
          continue;
        const Vector3d p = mf::voxelCentre(c.grid, V);
        const Quaterniond exact = Q(p + c.grid.spacing[a] * Vector3d::Unit(a)) * Q(p).conjugate();
        err = std::max(err, mf::rotationAngle(exact.conjugate() * c.transport[a][V]));
      }
    }
    const double h = 1.0 / n;
    EXPECT_LT(err, 2.0 * h * h) << n;
    EXPECT_LT(mf::maxLoopHolonomy(c), 2.0 * h * h) << n;
  }
}

TEST(FrameLevels, RestrictionMasksAndMissingRows)
{
  mf::FrameFieldInput in = cubeInput(8);
  // Mask out the fine slab x in {2, 3}: coarse column 1 keeps no fine voxel -> masked; the coarse
  // pair (0, 1) along x is therefore not coupled, (1, 2) neither.
  for (long long v = 0; v < in.grid.voxelCount(); ++v) {
    const auto c = mf::voxelIjk(in.grid, v);
    if (c[0] == 2 || c[0] == 3)
      in.mask[v] = 0;
  }
  // Fine voxel (4, 0, 0) masked too: coarse voxel (2, 0, 0) stays in (7 children left).
  in.mask[mf::voxelIndex(in.grid, 4, 0, 0)] = 0;
  const mf::FrameFieldInput c = mf::restrictFrameFieldInput(in);
  EXPECT_EQ(c.mask[mf::voxelIndex(c.grid, 1, 0, 0)], 0);
  EXPECT_EQ(c.mask[mf::voxelIndex(c.grid, 2, 0, 0)], 1);
  EXPECT_EQ(c.mask[mf::voxelIndex(c.grid, 0, 0, 0)], 1);
  // Coupled pairs along y inside the remaining columns are identity; no coupling into the slab.
  EXPECT_TRUE(c.transport[1][mf::voxelIndex(c.grid, 2, 0, 0)].coeffs().isApprox(
    Quaterniond::Identity().coeffs()));
  EXPECT_TRUE(std::isnan(c.transport[0][mf::voxelIndex(c.grid, 0, 0, 0)].w()));
  EXPECT_THROW(mf::restrictFrameFieldInput(cubeInput(5)), mf::InputError);
}
} // namespace

TEST(FrameLevels, ConstraintIndexFindsEveryRecord)
{
  // Constrained voxels across word boundaries (63/64, 127/128), empty words between, the last
  // voxel; records in any order (aligned and fixed voxels number their records separately).
  const long long n = 1000;
  const std::vector<long long> voxels = {0, 1, 63, 64, 127, 128, 129, 500, 998, 999};
  mf::ConstraintIndex index;
  index.reset(n);
  for (std::size_t k = 0; k < voxels.size(); ++k)
    index.add(voxels[k], static_cast<int>(voxels.size() - k) * 7);
  for (std::size_t k = 0; k < voxels.size(); ++k)
    EXPECT_EQ(index[voxels[k]], static_cast<int>(voxels.size() - k) * 7) << voxels[k];
  // Reset forgets them: a new set is numbered afresh.
  index.reset(n);
  index.add(700, 3);
  EXPECT_EQ(index[700], 3);
}
