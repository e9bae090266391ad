// Tests of mfOctreeOptimizer: on a uniform tree of cubes the octree MBO is the voxel grid's
// (same energy, iterations and frames); on a boundary-refined ball the energy it reports is the
// energy of its frames, boundary leaves are aligned with the surface and the coarse-to-fine solve
// lowers the energy of every cut.
#include "mfOctreeOptimizer.h"

#include "mfAdaptiveFrameField.h"
#include "mfError.h"
#include "mfMedit.h"
#include "mfMetric.h"
#include "mfOctreeRefinement.h"
#include "mfTestMeshes.h"
#include "mfVoxelLayout.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
constexpr double kPi = 3.14159265358979323846;
std::vector<Eigen::Matrix3d> layerMetric(const mf::TetMesh& mesh)
{
  std::vector<Eigen::Matrix3d> A(mesh.points.size(), Eigen::Matrix3d::Identity());
  for (std::size_t p = 0; p < A.size(); ++p) {
    const double h = 1 + 3 * mesh.points[p][2];
    A[p](0, 0) = A[p](2, 2) = h;
  }
  return A;
}

// The voxel optimiser's input from the uniform coefficients.
mf::FrameFieldInput voxelInput(const mf::VoxelGrid& g, const mf::RotationCoefficients& c)
{
  mf::FrameFieldInput in;
  in.grid = g;
  in.mask = c.mask;
  const std::size_t n = static_cast<std::size_t>(g.voxelCount());
  in.metricSqrt.resize(n);
  for (int a = 0; a < 3; ++a) {
    in.transport[a].resize(n);
    in.pairValid[a].resize(n);
  }
  for (std::size_t v = 0; v < n; ++v) {
    in.metricSqrt[v] = mf::matrixFromRowMajor9(&c.metricSqrt[9 * v]);
    for (int a = 0; a < 3; ++a) {
      const double* q = &c.rotations[a][4 * v];
      in.transport[a][v] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      in.pairValid[a][v] = c.pairValid[3 * v + a];
    }
  }
  return in;
}

TEST(OctreeOptimizer, UniformTreeIsTheVoxelOptimiser)
{
  const mf::TetMesh mesh = mftest::kuhnCube(4);
  const mf::Connection conn(mesh, layerMetric(mesh), mf::ConnectionScheme::Thesis);
  mf::Octree t(mf::meshBounds(mesh), 3);
  t.refine([](int) { return true; });
  const mf::OctreeLeaves leaves = mf::octreeLeaves(t, 3);
  const mf::OctreeCoefficients oc = mf::computeOctreeCoefficients(mesh, conn, t, leaves);
  const mf::VoxelGrid g = t.levelGrid(3);
  const mf::FrameFieldInput vin = voxelInput(g, mf::computeRotationCoefficients(mesh, conn, g));

  mf::FrameOptimizerOptions opt;
  opt.coarseToFine = false;
  opt.threads = 1;
  const mf::FrameFieldResult voxel = mf::optimizeFrameField(vin, opt);
  mf::OctreeLevelInput in;
  in.tree = &t;
  in.leaves = &leaves;
  in.coefficients = &oc;
  mf::OctreeLevelReport rep;
  const mf::OctreeFrameField tree = mf::optimizeOctreeLevel(in, opt, {}, true, &rep);
  EXPECT_EQ(rep.iterations, voxel.totalIterations);
  EXPECT_NEAR(rep.lambda1, voxel.levels.back().lambda1, 1e-12);
  EXPECT_NEAR(tree.finalEnergy, voxel.finalEnergy, 1e-9 * voxel.finalEnergy);
  EXPECT_GT(voxel.finalEnergy, 1); // a field that is not constant
  double worst = 0;
  for (std::size_t l = 0; l < leaves.nodes.size(); ++l) {
    const auto& ijk = t.node(leaves.nodes[l]).ijk;
    const long long v = mf::voxelIndex(g, ijk[0], ijk[1], ijk[2]);
    EXPECT_EQ(tree.kind[l], voxel.kind[v]);
    worst = std::max(worst, (tree.sh[l] - voxel.sh[v]).norm());
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_NEAR(
    mf::octreeFrameFieldEnergy(in, tree.rotation), tree.finalEnergy, 1e-12 * tree.finalEnergy);
}

TEST(OctreeOptimizer, FinerCutsStartFromTheTransportedCoarseField)
{
  // Layer metric h = 1 + 3z: transports along x turn about +y by -3 dx / h(z), along y and z they
  // are the identity. A child of the next cut starts at its parent's frame moved half-way along
  // its sibling link in x, R_y(-+ 1.5 s / h(z)) (s the child's size, -: the upper child); leaves
  // kept from the coarser cut keep their frame.
  const mf::TetMesh mesh = mftest::kuhnCube(4);
  const mf::Connection conn(mesh, layerMetric(mesh), mf::ConnectionScheme::Thesis);
  mf::Octree t(mf::meshBounds(mesh), 3);
  t.refine([&](int n) { return t.node(n).level < 2 || t.centre(n)[0] < 0.5; });
  const mf::OctreeLeaves coarse = mf::octreeLeaves(t, 2), fine = mf::octreeLeaves(t, 3);
  mf::RotationCoefficientOptions o;
  o.epsilon = 1e-12;
  const mf::OctreeCoefficients c = mf::computeOctreeCoefficients(mesh, conn, t, fine, o);
  std::vector<Eigen::Quaterniond> coarseRot;
  for (std::size_t l = 0; l < coarse.nodes.size(); ++l)
    coarseRot.emplace_back(Eigen::AngleAxisd(0.1 * l, Eigen::Vector3d(1, 2, 3).normalized()));
  const std::vector<Eigen::Quaterniond> start =
    mf::prolongateOctreeCut(t, fine, c, coarse, coarseRot);
  ASSERT_EQ(start.size(), fine.nodes.size());
  int children = 0, kept = 0;
  double worst = 0;
  for (std::size_t l = 0; l < fine.nodes.size(); ++l) {
    const mf::OctreeNode& d = t.node(fine.nodes[l]);
    if (d.level == 2) {
      ++kept;
      EXPECT_EQ(start[l].coeffs(), coarseRot[coarse.leafOfNode[fine.nodes[l]]].coeffs());
      continue;
    }
    ++children;
    const double s = t.cellSize(3)[0], z = t.centre(fine.nodes[l])[2];
    const double angle = (d.ijk[0] & 1 ? -1 : 1) * 1.5 * s / (1 + 3 * z);
    const Eigen::Quaterniond expected =
      Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY())) *
      coarseRot[coarse.leafOfNode[d.parent]];
    worst = std::max(worst, start[l].angularDistance(expected));
  }
  EXPECT_EQ(children, 4 * 8 * 8);
  EXPECT_EQ(kept, 2 * 4 * 4);
  EXPECT_LT(worst, 1e-6);
}

// Refines t at the mesh's boundary to its finest level (every leaf at least minimumLevel) and
// solves it from cut coarsestLevel, its progress reports appended to progress.
mf::OctreeSolve boundaryRefinedSolve(const mf::TetMesh& mesh,
                                     const mf::Connection& conn,
                                     const mf::BoundarySurface& surface,
                                     mf::Octree& t,
                                     int minimumLevel,
                                     int coarsestLevel,
                                     std::vector<double>& progress)
{
  mf::OctreeRefinementOptions ro;
  ro.minimumLevel = minimumLevel;
  ro.boundaryLevel = t.maxLevel();
  mf::OctreeRefinementInput ri;
  ri.surface = &surface;
  mf::refineOctree(t, ro, ri);
  mf::FrameOptimizerOptions opt;
  opt.progress = [&](double p) {
    progress.push_back(p);
    return true;
  };
  return mf::solveOctreeFrameField(
    mesh, conn, t, &surface, mf::RotationCoefficientOptions(), opt, coarsestLevel);
}

TEST(OctreeOptimizer, AThinPartStartsAtItsFirstCutWithALeafInside)
{
  // A Kuhn cube flattened to 1 x 1 x 0.05 in the cube around it (z from -0.475 to 0.525), refined
  // at its boundary to level 6: no centre of a cube of levels 2 to 4 lies in the plate, so the
  // solve starts at cut 5 (with Palmer's schedule, lambda_1 of that cut's inside leaves) and
  // ends at 6; progress counts the solved cuts only.
  mf::TetMesh flat = mftest::kuhnCube(4);
  for (Eigen::Vector3d& p : flat.points)
    p.z() *= 0.05;
  const mf::TetMesh mesh = mf::TetMesh::create(flat.points, flat.tets);
  const mf::Connection conn(
    mesh,
    std::vector<Eigen::Matrix3d>(mesh.points.size(), Eigen::Matrix3d::Identity()),
    mf::ConnectionScheme::Thesis);
  const mf::BoundarySurface surface = mf::meshBoundarySurface(mesh);
  mf::Octree t(mf::cubeAroundBox(mf::meshBounds(mesh)), 6);
  std::vector<double> progress;
  const mf::OctreeSolve s = boundaryRefinedSolve(mesh, conn, surface, t, 2, 2, progress);
  ASSERT_EQ(s.levels.size(), 2u);
  EXPECT_EQ(s.levels.front().cutLevel, 5);
  EXPECT_GT(s.levels.front().lambda1, 0);
  EXPECT_EQ(s.levels.back().cutLevel, 6);
  // The constant field converges at once: one report per cut, the first at cut 5's share of the
  // solved cuts' leaves (the skipped cuts count for nothing).
  ASSERT_EQ(progress.size(), 2u);
  const double l5 = static_cast<double>(s.levels[0].leaves),
               l6 = static_cast<double>(s.levels[1].leaves);
  EXPECT_NEAR(progress.front(), l5 / (l5 + l6), 1e-12);
  EXPECT_EQ(progress.back(), 1.0);
  for (std::size_t i = 1; i < progress.size(); ++i)
    EXPECT_GE(progress[i], progress[i - 1]) << "event " << i;
  // The plate's field is its axes' (constant metric, flat faces): the energy of a constant field.
  EXPECT_LT(s.field.finalEnergy, 1e-6);
}

TEST(OctreeOptimizer, BoundaryRefinedBall)
{
  const mf::MeditMesh medit =
    mf::readMedit(std::string(METRICFIELDS_DATA_DIR) + "/sphere_r0.17.mesh");
  const mf::TetMesh mesh = mf::TetMesh::create(medit.vertices, medit.tetrahedra);
  const mf::Connection conn(
    mesh,
    std::vector<Eigen::Matrix3d>(mesh.points.size(), Eigen::Matrix3d::Identity()),
    mf::ConnectionScheme::Thesis);
  const mf::BoundarySurface surface = mf::meshBoundarySurface(mesh);
  mf::Octree t(mf::meshBounds(mesh), 5);
  std::vector<double> progress;
  const mf::OctreeSolve s = boundaryRefinedSolve(mesh, conn, surface, t, 3, 3, progress);
  ASSERT_EQ(s.levels.size(), 3u); // cuts 3, 4, 5
  EXPECT_LT(s.leaves.size(), 32 * 32 * 32 / 2);
  double leaves = 0;
  for (const mf::OctreeLevelReport& r : s.levels) {
    EXPECT_LT(r.finalEnergy, r.initialEnergy) << "cut " << r.cutLevel;
    EXPECT_GT(r.boundaryLeaves, 0);
    leaves += static_cast<double>(r.leaves);
  }
  // Progress over the cuts in proportion to their leaves: never back, 1 at the end, no jump
  // above two steps of the finest cut (as for the voxel grid, TestFrameField).
  ASSERT_GE(progress.size(), 3u);
  EXPECT_EQ(progress.back(), 1.0);
  double largest = progress[0];
  for (std::size_t i = 1; i < progress.size(); ++i) {
    EXPECT_GE(progress[i], progress[i - 1]) << "event " << i;
    largest = std::max(largest, progress[i] - progress[i - 1]);
  }
  EXPECT_LE(largest,
            2 * (static_cast<double>(s.leaves.size()) / leaves) / s.levels.back().iterations);
  mf::OctreeLevelInput in;
  in.tree = &t;
  in.leaves = &s.leaves;
  in.coefficients = &s.coefficients;
  EXPECT_NEAR(mf::octreeFrameFieldEnergy(in, s.field.rotation),
              s.field.finalEnergy,
              1e-12 * s.field.finalEnergy);
  double sum = 0;
  for (double e : s.field.localEnergy)
    sum += e;
  EXPECT_NEAR(sum, s.field.finalEnergy, 1e-12 * s.field.finalEnergy);
  // Aligned leaves: one frame axis along the surface's normal in the leaf (A = I), by the voxels'
  // rule: the mean inside the cube within the largest blend of the nearest triangle's normal,
  // else that normal (the nearest triangle's too where the surface misses the cube). With blend
  // 0 every aligned leaf takes the nearest triangle's normal. `apart` counts the leaves whose
  // normal is more than 1 degree from the mean, so that a solve ignoring the blend fails here (on
  // this coarse ball: 7 leaves with the default 10 degrees, 1007 with 0).
  auto checkAligned = [&](const mf::OctreeSolve& solve, double blend, int* apart) {
    int aligned = 0;
    for (std::size_t l = 0; l < solve.leaves.nodes.size(); ++l) {
      if (solve.field.kind[l] != mf::VoxelKind::Aligned)
        continue;
      ++aligned;
      const Eigen::Vector3d x = t.centre(solve.leaves.nodes[l]);
      const Eigen::Vector3d half = 0.5 * t.cellSize(t.node(solve.leaves.nodes[l]).level);
      const Eigen::AlignedBox3d box(x - half, x + half);
      const double tie = 1e-6 * t.cellSize(5).minCoeff();
      const mf::BoundaryNormals bn = mf::blendedBoundaryNormals(surface, box, x, blend, true, tie);
      const mf::BoundaryNormals mean = surface.boxNormals(box);
      if (mean.count == 1 && std::abs(mean.n[0].dot(bn.n[0])) < std::cos(kPi / 180))
        ++*apart;
      const Eigen::Matrix3d R = solve.field.rotation[l].toRotationMatrix();
      EXPECT_NEAR((R.transpose() * bn.n[0]).cwiseAbs().maxCoeff(), 1, 1e-12) << "blend " << blend;
    }
    return aligned;
  };
  const mf::FrameOptimizerOptions opt;
  int apart = 0;
  EXPECT_GT(checkAligned(s, 10, &apart), 1000);
  EXPECT_GT(apart, 0);
  const mf::OctreeSolve nearest = mf::solveOctreeFrameField(
    mesh, conn, t, &surface, mf::RotationCoefficientOptions(), opt, 3, 0.0);
  apart = 0;
  EXPECT_GT(checkAligned(nearest, 0, &apart), 1000);
  EXPECT_GT(apart, 500);
  EXPECT_THROW(mf::solveOctreeFrameField(
                 mesh, conn, t, &surface, mf::RotationCoefficientOptions(), opt, 3, 91.0),
               mf::InputError);
}
} // namespace
