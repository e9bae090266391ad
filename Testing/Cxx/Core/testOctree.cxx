// Tests of mfOctree and mfOctreeRefinement: a uniform tree is the uniform grid; the balance
// invariant; leaf volumes and face areas add up to the box; every finest cell is located in the
// leaf that contains it, and findFrom finds what find does; the refinement criteria (the
// holonomy one against its closed form).
#include "mfAdaptiveFrameField.h"
#include "mfOctree.h"
#include "mfOctreeRefinement.h"
#include "mfTransport.h"

#include "mfExpectInputError.h"
#include "mfTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {
const std::array<double, 6> kBox{{-1, 1, 0, 2, 0.5, 1.5}};

double leafVolume(const mf::Octree& t, int node)
{
  return t.cellSize(t.node(node).level).prod();
}

// Sum of the leaf volumes, of the face areas per axis, and the checks every cut must pass.
void expectTiling(const mf::Octree& t, const mf::OctreeLeaves& leaves)
{
  const double boxVolume = 2.0 * 2.0 * 1.0;
  double volume = 0;
  Eigen::Vector3d plusFaces = Eigen::Vector3d::Zero();
  for (const int n : leaves.nodes) {
    volume += leafVolume(t, n);
    const Eigen::Vector3d h = t.cellSize(t.node(n).level);
    for (int a = 0; a < 3; ++a)
      plusFaces[a] += h[(a + 1) % 3] * h[(a + 2) % 3];
  }
  EXPECT_NEAR(volume, boxVolume, 1e-12);
  // Every +a face of a leaf is either a contact (counted once) or on the box's upper face.
  const std::vector<mf::OctreeFace> faces = mf::octreeFaces(t, leaves);
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();
  for (const mf::OctreeFace& f : faces) {
    contact[f.axis] += f.area;
    const Eigen::Vector3d d = t.centre(leaves.nodes[f.upper]) - t.centre(leaves.nodes[f.lower]);
    EXPECT_NEAR(d[f.axis], f.distance, 1e-12);
  }
  const Eigen::Vector3d boxFace(2.0 * 1.0, 2.0 * 1.0, 2.0 * 2.0);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(contact[a], plusFaces[a] - boxFace[a], 1e-12) << "axis " << a;
}

TEST(Octree, UniformTreeIsTheUniformGrid)
{
  mf::Octree t(kBox, 3);
  t.refine([](int) { return true; });
  const mf::OctreeLeaves leaves = mf::octreeLeaves(t, 3);
  ASSERT_EQ(leaves.size(), 512);
  EXPECT_EQ(leaves.finestLevel, 3);
  const std::vector<mf::OctreeFace> faces = mf::octreeFaces(t, leaves);
  EXPECT_EQ(faces.size(), 3u * 8 * 8 * 7);
  const mf::VoxelGrid g = t.levelGrid(3);
  const std::vector<int> map = mf::resampleOctreeLeaves(t, leaves, 3);
  for (long long v = 0; v < g.voxelCount(); ++v) {
    const int n = leaves.nodes[map[v]];
    EXPECT_EQ(t.centre(n), mf::voxelCentre(g, v));
  }
  for (const mf::OctreeFace& f : faces) {
    const Eigen::Vector3d h = g.spacing;
    EXPECT_EQ(f.area, h[(f.axis + 1) % 3] * h[(f.axis + 2) % 3]);
    EXPECT_EQ(f.distance, h[f.axis]);
  }
  expectTiling(t, leaves);
  // The cut at level 1: 8 leaves, 12 faces.
  const mf::OctreeLeaves coarse = mf::octreeLeaves(t, 1);
  EXPECT_EQ(coarse.size(), 8);
  EXPECT_EQ(mf::octreeFaces(t, coarse).size(), 12u);
}

TEST(Octree, BalanceLeavesAtMostOneLevelBetweenFaceNeighbours)
{
  mf::Octree t(kBox, 7);
  // Refine towards the box centre from below only: the cubes (c, c, c), c = 2^(l-1) - 1, whose
  // upper corner is the centre, so that levels 2 .. 7 touch the level-1 leaves of the other
  // octants.
  t.refine([&](int n) {
    const auto& d = t.node(n);
    const int c = d.level == 0 ? 0 : (1 << (d.level - 1)) - 1;
    return d.ijk[0] == c && d.ijk[1] == c && d.ijk[2] == c;
  });
  mf::OctreeLeaves before = mf::octreeLeaves(t, 7);
  EXPECT_EQ(before.size(), 1 + 7 * 7);
  EXPECT_EQ(mf::maxFaceLevelJump(t, before, mf::octreeFaces(t, before)), 6);
  expectTiling(t, before);
  t.balance();
  const mf::OctreeLeaves after = mf::octreeLeaves(t, 7);
  EXPECT_EQ(mf::maxFaceLevelJump(t, after, mf::octreeFaces(t, after)), 1);
  expectTiling(t, after);
  // Balancing is idempotent, and every cut of a balanced tree is balanced.
  const long long nodes = t.nodeCount();
  t.balance();
  EXPECT_EQ(t.nodeCount(), nodes);
  for (int c = 1; c <= 7; ++c) {
    const mf::OctreeLeaves cut = mf::octreeLeaves(t, c);
    EXPECT_LE(mf::maxFaceLevelJump(t, cut, mf::octreeFaces(t, cut)), 1) << "cut " << c;
    EXPECT_EQ(cut.finestLevel, c);
    expectTiling(t, cut);
  }
  // Every finest cell lies in the leaf locateCell returns.
  const int n = 1 << 7;
  for (int k = 0; k < n; k += 5)
    for (int j = 0; j < n; j += 3)
      for (int i = 0; i < n; ++i) {
        const int node = t.locateCell({{i, j, k}}, 7);
        ASSERT_TRUE(t.isLeaf(node));
        const auto& d = t.node(node);
        const int s = 7 - d.level;
        EXPECT_EQ(d.ijk[0], i >> s);
        EXPECT_EQ(d.ijk[1], j >> s);
        EXPECT_EQ(d.ijk[2], k >> s);
      }
  // findFrom gives find's answer from any start node (a walk up, then down), at every cut and
  // target level; -1 outside the grid.
  for (int start = 0; start < t.nodeCount(); start += 7)
    for (int level = 0; level <= 7; level += 3)
      for (int cut = 0; cut <= 7; cut += 2) {
        const int m = 1 << level;
        for (int c = 0; c < m; c += std::max(1, m / 5)) {
          const std::array<int, 3> ijk{{c, (c * 5 + 1) % m, (c * 3 + 2) % m}};
          ASSERT_EQ(t.findFrom(start, level, ijk, cut), t.find(level, ijk, cut))
            << "start " << start << " level " << level << " cut " << cut << " c " << c;
        }
        EXPECT_EQ(t.findFrom(start, level, {{m, 0, 0}}, cut), -1);
        EXPECT_EQ(t.findFrom(start, level, {{0, -1, 0}}, cut), -1);
      }
  // A coarse-fine face has the fine face's area.
  for (const mf::OctreeFace& f : mf::octreeFaces(t, after)) {
    const int la = t.node(after.nodes[f.lower]).level, lb = t.node(after.nodes[f.upper]).level;
    const Eigen::Vector3d h = t.cellSize(std::max(la, lb));
    EXPECT_EQ(f.area, h[(f.axis + 1) % 3] * h[(f.axis + 2) % 3]);
  }
}

TEST(Octree, ResampleToAnyLevel)
{
  mf::Octree t(kBox, 4);
  t.refine([&](int n) { return t.node(n).level < 2 || t.node(n).ijk[0] == 0; });
  t.balance();
  const mf::OctreeLeaves leaves = mf::octreeLeaves(t, 4);
  for (int level : {1, 3, 4, 5}) {
    const mf::VoxelGrid g = t.levelGrid(level);
    const std::vector<int> map = mf::resampleOctreeLeaves(t, leaves, level);
    ASSERT_EQ(static_cast<long long>(map.size()), g.voxelCount());
    for (long long v = 0; v < g.voxelCount(); ++v) {
      // The leaf's cube contains the voxel centre (closed, on a shared face either side).
      const int n = leaves.nodes[map[v]];
      const Eigen::Vector3d c = t.centre(n), h = t.cellSize(t.node(n).level);
      const Eigen::Vector3d x = mf::voxelCentre(g, v);
      for (int a = 0; a < 3; ++a)
        EXPECT_LE(std::abs(x[a] - c[a]), 0.5 * h[a] + 1e-12);
    }
  }
}

TEST(Octree, BadInput)
{
  mftest::expectInputError([] { mf::Octree(kBox, 0); }, {"finest level", "[1, 15]"});
  mftest::expectInputError([] { mf::Octree({{0, 0, 0, 1, 0, 1}}, 3); }, {"axis 0"});
  mf::Octree t(kBox, 1);
  t.split(0);
  mftest::expectInputError([&] { t.split(0); }, {"node 0", "cannot be split"});
  mftest::expectInputError([&] { t.split(1); }, {"node 1"});
  mf::OctreeRefinementOptions o;
  o.boundaryLevel = 3;
  mftest::expectInputError([&] { mf::refineOctree(t, o, {}); }, {"boundary surface"});
  o = {};
  o.singularBand = -1;
  mftest::expectInputError([&] { mf::refineOctree(t, o, {}); }, {"singularBand"});
}

TEST(Octree, BoundaryAndMetricCriteria)
{
  // The unit cube's boundary: a boundary-refined tree has level-5 leaves exactly on the six
  // faces and is balanced.
  const mf::TetMesh mesh = mftest::kuhnCube(2);
  const mf::BoundarySurface surface = mf::meshBoundarySurface(mesh);
  mf::Octree t({{0, 1, 0, 1, 0, 1}}, 5);
  mf::OctreeRefinementOptions o;
  o.minimumLevel = 2;
  o.boundaryLevel = 5;
  mf::OctreeRefinementInput in;
  in.surface = &surface;
  mf::refineOctree(t, o, in);
  const mf::OctreeLeaves leaves = mf::octreeLeaves(t, 5);
  EXPECT_EQ(mf::maxFaceLevelJump(t, leaves, mf::octreeFaces(t, leaves)), 1);
  int onBoundary = 0;
  for (const int n : leaves.nodes) {
    const auto& d = t.node(n);
    const int last = (1 << d.level) - 1;
    const bool touches = d.ijk[0] == 0 || d.ijk[1] == 0 || d.ijk[2] == 0 || d.ijk[0] == last ||
                         d.ijk[1] == last || d.ijk[2] == last;
    if (touches) {
      EXPECT_EQ(d.level, 5);
      ++onBoundary;
    }
    EXPECT_GE(d.level, 2);
  }
  EXPECT_EQ(onBoundary, 32 * 32 * 32 - 30 * 30 * 30);
  EXPECT_LT(leaves.size(), 32 * 32 * 32 / 2);

  // A constant metric varies nowhere; A = diag(1 + x, 1, 1) by |grad A| h / |A|.
  std::vector<Eigen::Matrix3d> A(mesh.points.size(), Eigen::Matrix3d::Identity());
  const mf::Connection flat(mesh, A, mf::ConnectionScheme::Thesis);
  mf::Octree u({{0, 1, 0, 1, 0, 1}}, 3);
  u.refine([](int) { return true; });
  for (int n = 0; n < u.nodeCount(); ++n)
    EXPECT_EQ(mf::metricVariation(u, n, mesh, flat), 0);
  for (std::size_t p = 0; p < A.size(); ++p)
    A[p](0, 0) = 1 + mesh.points[p][0];
  const mf::Connection ramp(mesh, A, mf::ConnectionScheme::Thesis);
  const mf::OctreeLeaves ul = mf::octreeLeaves(u, 3);
  for (const int n : ul.nodes) {
    const Eigen::Vector3d c = u.centre(n);
    const double expected = 0.125 / std::sqrt(std::pow(1 + c[0], 2) + 2);
    EXPECT_NEAR(mf::metricVariation(u, n, mesh, ramp), expected, 1e-12);
  }
}

TEST(Octree, HolonomyCriterion)
{
  // A = diag(h(z), 1, h(z)), h = 1 + 2z (thesis scheme on a Kuhn cube: exact for it). Transports
  // along x turn about y by -dx h'/h(z); along y and z they are the identity. So only the faces
  // normal to y have holonomy: around a cube of size s at z0, 2 s (1/h(z0) - 1/h(z0 + s)) =
  // 4 s^2 / (h(z0) h(z0 + s)).
  const mf::TetMesh mesh = mftest::kuhnCube(4);
  std::vector<Eigen::Matrix3d> A(mesh.points.size(), Eigen::Matrix3d::Identity());
  const mf::Connection flat(mesh, A, mf::ConnectionScheme::Thesis);
  for (std::size_t p = 0; p < A.size(); ++p)
    A[p](0, 0) = A[p](2, 2) = 1 + 2 * mesh.points[p][2];
  const mf::Connection layers(mesh, A, mf::ConnectionScheme::Thesis);
  auto closedForm = [](const mf::Octree& t, int n) {
    const double s = t.cellSize(t.node(n).level)[2];
    const double z0 = t.centre(n)[2] - 0.5 * s;
    return 4 * s * s / ((1 + 2 * z0) * (1 + 2 * (z0 + s)));
  };
  mf::TransportSettings settings;
  settings.epsilon = 1e-12;
  mf::MeshTransporter transporter(mesh, layers, settings);
  mf::MeshTransporter flatTransporter(mesh, flat, settings);
  mf::Octree u({{0, 1, 0, 1, 0, 1}}, 3);
  u.refine([](int) { return true; });
  for (int n = 0; n < u.nodeCount(); ++n) {
    EXPECT_NEAR(mf::cubeFaceHolonomy(u, n, transporter), closedForm(u, n), 1e-5) << "node " << n;
    EXPECT_LT(mf::cubeFaceHolonomy(u, n, flatTransporter), 1e-12);
  }
  // Refinement by it: every leaf coarser than the criterion's level is below the threshold; the
  // criterion refines where h is small (low z) and not where it is large.
  mf::Octree t({{0, 1, 0, 1, 0, 1}}, 6);
  mf::OctreeRefinementOptions o;
  o.minimumLevel = 2;
  o.holonomyLevel = 6;
  o.holonomyThreshold = 0.01;
  mf::OctreeRefinementInput in;
  in.mesh = &mesh;
  in.connection = &layers;
  in.transport = settings;
  mf::refineOctree(t, o, in);
  const mf::OctreeLeaves leaves = mf::octreeLeaves(t, 6);
  EXPECT_EQ(mf::maxFaceLevelJump(t, leaves, mf::octreeFaces(t, leaves)), 1);
  // Level 2 splits everywhere (>= 0.033); level 3 (s = 1/8) where h(z0) h(z0 + s) < 6.25, z0 <=
  // 5/8; level 4 (s = 1/16) where it is < 1.5625, z0 <= 1/16; level 5 nowhere (<= 0.0039). The
  // balance adds nothing: level 5 below z = 1/8, level 4 up to 3/4, level 3 above.
  std::map<int, int> perLevel;
  for (const int n : leaves.nodes) {
    const auto& d = t.node(n);
    EXPECT_LE(closedForm(t, n), o.holonomyThreshold + 1e-6) << "level " << d.level;
    const double z = t.centre(n)[2];
    const int expected = z < 0.125 ? 5 : z < 0.75 ? 4 : 3;
    EXPECT_EQ(d.level, expected) << "z " << z;
    ++perLevel[d.level];
  }
  EXPECT_EQ(perLevel[5], 32 * 32 * 4);
  EXPECT_EQ(perLevel[4], 16 * 16 * 10);
  EXPECT_EQ(perLevel[3], 8 * 8 * 2);
  mftest::expectInputError(
    [&] {
      mf::OctreeRefinementOptions bad;
      bad.holonomyLevel = 3;
      mf::refineOctree(t, bad, {});
    },
    {"holonomy", "connection"});
}
} // namespace
