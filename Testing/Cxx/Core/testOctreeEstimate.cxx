// Tests of mfOctreeEstimate: the leaf count is exact when the counted tree is the whole tree, the
// base criterion's closed form 8^l without building it, and on the ball (boundary criterion) and
// the 2D analogue (metric criterion) the extrapolation from coarse counted levels against the
// leaves refineOctree really makes.
#include "mfAdaptiveFrameField.h"
#include "mfMedit.h"
#include "mfMetric.h"
#include "mfOctree.h"
#include "mfOctreeEstimate.h"
#include "mfOctreeRefinement.h"
#include "mfRotationCoefficients.h"
#include "mfTetMesh.h"

#include "mfExpectInputError.h"
#include "mfTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {
long long realLeaves(const std::array<double, 6>& box,
                     int maxLevel,
                     const mf::OctreeRefinementOptions& o,
                     const mf::OctreeRefinementInput& in)
{
  mf::Octree t(box, maxLevel);
  mf::refineOctree(t, o, in);
  return mf::octreeLeaves(t, maxLevel).size();
}

mf::TetMesh ballMesh()
{
  const mf::MeditMesh medit =
    mf::readMedit(std::string(METRICFIELDS_DATA_DIR) + "/sphere_r0.17.mesh");
  return mf::TetMesh::create(medit.vertices, medit.tetrahedra);
}
} // namespace

TEST(OctreeEstimate, ExactWhenTheWholeTreeIsCounted)
{
  const mf::TetMesh ball = ballMesh();
  const mf::BoundarySurface surface = mf::meshBoundarySurface(ball);
  mf::OctreeRefinementOptions o;
  o.minimumLevel = 4;
  o.boundaryLevel = 6;
  mf::OctreeRefinementInput in;
  in.surface = &surface;
  const std::array<double, 6> box = mf::meshBounds(ball);
  const mf::OctreeLeafEstimate e = mf::estimateOctreeLeaves(box, 6, o, in);
  EXPECT_EQ(e.countedLevel, 6);
  EXPECT_TRUE(e.exact());
  EXPECT_EQ(e.countedLeaves, realLeaves(box, 6, o, in));
}

TEST(OctreeEstimate, BaseCriterionIsEightToTheLevel)
{
  // Every node below level 12: 8^12 leaves (68.7 billion), estimated without building them.
  mf::OctreeRefinementOptions o;
  o.minimumLevel = 12;
  const mf::OctreeLeafEstimate e = mf::estimateOctreeLeaves({{0, 1, 0, 1, 0, 1}}, 13, o, {}, 5000);
  EXPECT_EQ(e.countedLevel, 4); // 1 + 8 + 64 + 512 + 4096 nodes; the next level would not fit
  EXPECT_DOUBLE_EQ(e.leaves, std::pow(8.0, 12));
  EXPECT_FALSE(e.exact());
}

TEST(OctreeEstimate, BallBoundaryFromCoarseLevels)
{
  // The defaults of run --adaptive on the ball (interior depth 3, boundary to the finest depth),
  // finest depths 5 and 6, counted only to level 5 (depth 4): the boundary splits grow by 4 per
  // level; the real trees have 52,767 and 223,315 leaves (docs/adaptive.md), the estimates
  // 0.95 and 0.90 of them.
  const mf::TetMesh ball = ballMesh();
  const mf::BoundarySurface surface = mf::meshBoundarySurface(ball);
  mf::OctreeRefinementInput in;
  in.surface = &surface;
  const std::array<double, 6> box = mf::meshBounds(ball);
  for (const int finest : {6, 7}) {
    mf::OctreeRefinementOptions o;
    o.minimumLevel = 4;
    o.boundaryLevel = finest;
    const long long real = realLeaves(box, finest, o, in);
    const mf::OctreeLeafEstimate e = mf::estimateOctreeLeaves(box, finest, o, in, 40000);
    EXPECT_EQ(e.countedLevel, 5);
    const double ratio = e.leaves / static_cast<double>(real);
    EXPECT_GT(ratio, 0.85) << "finest level " << finest << ": " << e.leaves << " / " << real;
    EXPECT_LT(ratio, 1.1) << "finest level " << finest << ": " << e.leaves << " / " << real;
  }
}

TEST(OctreeEstimate, LayersMetricFromCoarseLevels)
{
  // The 2D analogue (layers2d, k = 10) on a Kuhn lattice with its kinks on lattice planes:
  // interior and boundary depth 4, metric depth 6 (levels 5, 5, 7), counted to level 5 or 6.
  const mf::TetMesh mesh = mftest::kuhnCube(6);
  const Eigen::AlignedBox3d unit(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  std::vector<Eigen::Matrix3d> A;
  for (const Eigen::Vector3d& p : mesh.points)
    A.push_back(mf::presetMetricSqrt(mf::MetricPreset::Layers2D, 10, p, unit));
  const mf::Connection conn(mesh, A, mf::ConnectionScheme::Recovered);
  const mf::BoundarySurface surface = mf::meshBoundarySurface(mesh);
  mf::OctreeRefinementInput in;
  in.surface = &surface;
  in.mesh = &mesh;
  in.connection = &conn;
  mf::OctreeRefinementOptions o;
  o.minimumLevel = 5;
  o.boundaryLevel = 5;
  o.metricLevel = 7;
  const std::array<double, 6> box{{0, 1, 0, 1, 0, 1}};
  const long long real = realLeaves(box, 7, o, in);
  for (const long long budget : {40000LL, 300000LL}) {
    const mf::OctreeLeafEstimate e = mf::estimateOctreeLeaves(box, 7, o, in, budget);
    EXPECT_LT(e.countedLevel, 7);
    const double ratio = e.leaves / static_cast<double>(real);
    EXPECT_GT(ratio, 0.5) << "budget " << budget << ": " << e.leaves << " / " << real;
    EXPECT_LT(ratio, 2.0) << "budget " << budget << ": " << e.leaves << " / " << real;
  }
}

TEST(OctreeEstimate, BadInput)
{
  mf::OctreeRefinementOptions o;
  o.boundaryLevel = 3;
  mftest::expectInputError(
    [&] {
      mf::estimateOctreeLeaves({{0, 1, 0, 1, 0, 1}}, 4, o, {});
    },
    {"boundary surface"});
  mftest::expectInputError(
    [&] {
      mf::estimateOctreeLeaves({{0, 1, 0, 1, 0, 1}}, 16, mf::OctreeRefinementOptions(), {});
    },
    {"finest level must be in [1, 15]"});
}
