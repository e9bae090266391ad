// Tests of mfOctreeCoefficients: a same-level face gets bit for bit the uniform grid's coefficient;
// a coarse-fine face the closed-form transport of A = diag(h(z), 1, h(z)) along its oblique
// centre-to-centre segment; the identity for a constant metric; only faces between inside leaves.
#include "mfOctreeCoefficients.h"

#include "mfTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
// h(z) = 1 + 2 z: exactly linear, so the piecewise-linear metric is exact and W[0][1] = -h'/h.
std::vector<Eigen::Matrix3d> layerMetric(const mf::TetMesh& mesh)
{
  std::vector<Eigen::Matrix3d> A(mesh.points.size(), Eigen::Matrix3d::Identity());
  for (std::size_t p = 0; p < A.size(); ++p) {
    const double h = 1 + 2 * mesh.points[p][2];
    A[p](0, 0) = A[p](2, 2) = h;
  }
  return A;
}

// A tree refined towards the corner (0, 0, 0) to level 4, balanced: levels 2..4 and
// coarse-fine faces along all three axes.
mf::Octree cornerTree(const mf::TetMesh& mesh)
{
  mf::Octree t(mf::meshBounds(mesh), 4);
  t.refine([&](int n) {
    const auto& d = t.node(n);
    return d.level < 2 || (d.ijk[0] <= 1 && d.ijk[1] <= 1 && d.ijk[2] <= 1);
  });
  t.balance();
  return t;
}

int leafLevel(const mf::Octree& t, const mf::OctreeLeaves& l, int leaf)
{
  return t.node(l.nodes[leaf]).level;
}

TEST(OctreeCoefficients, SameLevelFacesAreTheUniformGridsCoefficients)
{
  const mf::TetMesh mesh = mftest::kuhnCube(4);
  const mf::Connection conn(mesh, layerMetric(mesh), mf::ConnectionScheme::Thesis);
  const mf::Octree t = cornerTree(mesh);
  const mf::OctreeLeaves leaves = mf::octreeLeaves(t, t.maxLevel());
  const mf::OctreeCoefficients c = mf::computeOctreeCoefficients(mesh, conn, t, leaves);
  ASSERT_FALSE(c.aborted);
  EXPECT_EQ(c.invalidPairs, 0); // a convex domain: every centre and segment inside
  int sameLevel[5] = {0, 0, 0, 0, 0};
  for (int level = 2; level <= 4; ++level) {
    const mf::VoxelGrid g = t.levelGrid(level);
    const mf::RotationCoefficients u = mf::computeRotationCoefficients(mesh, conn, g);
    for (std::size_t f = 0; f < c.faces.size(); ++f) {
      const mf::OctreeFace& face = c.faces[f];
      if (leafLevel(t, leaves, face.lower) != level || leafLevel(t, leaves, face.upper) != level)
        continue;
      const auto& ijk = t.node(leaves.nodes[face.lower]).ijk;
      const long long v = mf::voxelIndex(g, ijk[0], ijk[1], ijk[2]);
      const double* q = &u.rotations[face.axis][4 * v];
      EXPECT_EQ(c.transport[f].w(), q[0]);
      EXPECT_EQ(c.transport[f].x(), q[1]);
      EXPECT_EQ(c.transport[f].y(), q[2]);
      EXPECT_EQ(c.transport[f].z(), q[3]);
      ++sameLevel[level];
    }
  }
  for (int level = 2; level <= 4; ++level)
    EXPECT_GT(sameLevel[level], 0) << "level " << level;
}

TEST(OctreeCoefficients, CoarseFineFacesFollowTheClosedForm)
{
  const mf::TetMesh mesh = mftest::kuhnCube(4);
  const mf::Connection conn(mesh, layerMetric(mesh), mf::ConnectionScheme::Thesis);
  const mf::Octree t = cornerTree(mesh);
  const mf::OctreeLeaves leaves = mf::octreeLeaves(t, t.maxLevel());
  mf::RotationCoefficientOptions o;
  o.epsilon = 1e-12;
  const mf::OctreeCoefficients c = mf::computeOctreeCoefficients(mesh, conn, t, leaves, o);
  int coarseFine[3] = {0, 0, 0};
  double worst = 0;
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    const mf::OctreeFace& face = c.faces[f];
    if (leafLevel(t, leaves, face.lower) == leafLevel(t, leaves, face.upper))
      continue;
    ++coarseFine[face.axis];
    ASSERT_TRUE(c.faceValid[f]);
    const Eigen::Vector3d q = t.centre(leaves.nodes[face.lower]);
    const Eigen::Vector3d p = t.centre(leaves.nodes[face.upper]);
    const Eigen::Vector3d d = p - q;
    // dR/dt = [W^T d]_x R with W^T d = (0, -d_x h'/h, 0): a rotation about +y by
    // -d_x int h'/h dt = -(d_x / d_z) ln(h(p_z) / h(q_z)) (-d_x h'/h(q_z) when d_z = 0).
    const double h0 = 1 + 2 * q[2], h1 = 1 + 2 * p[2];
    const double angle = d[2] != 0 ? -(d[0] / d[2]) * std::log(h1 / h0) : -d[0] * 2 / h0;
    const Eigen::Quaterniond expected(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()));
    worst = std::max(worst, c.transport[f].angularDistance(expected));
  }
  for (int a = 0; a < 3; ++a)
    EXPECT_GT(coarseFine[a], 0) << "axis " << a;
  EXPECT_LT(worst, 1e-5);
}

TEST(OctreeCoefficients, ConstantMetricIsTheIdentityAndTheVoidIsNotCrossed)
{
  // An L-shaped domain: the unit cube without the octant x, y > 1/2 (tets whose centroid lies
  // there removed). Constant A: every valid transport is the identity.
  const mf::TetMesh cube = mftest::kuhnCube(4);
  std::vector<std::array<int, 4>> tets;
  for (const auto& tet : cube.tets) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int v : tet)
      c += 0.25 * cube.points[v];
    if (!(c[0] > 0.5 && c[1] > 0.5))
      tets.push_back(tet);
  }
  const mf::TetMesh mesh = mf::TetMesh::create(cube.points, tets);
  const mf::Connection conn(
    mesh,
    std::vector<Eigen::Matrix3d>(mesh.points.size(), Eigen::Matrix3d::Identity()),
    mf::ConnectionScheme::Thesis);
  const mf::Octree t = cornerTree(cube);
  const mf::OctreeLeaves leaves = mf::octreeLeaves(t, t.maxLevel());
  const mf::OctreeCoefficients c = mf::computeOctreeCoefficients(mesh, conn, t, leaves);
  auto inVoid = [](const Eigen::Vector3d& x) { return x[0] > 0.5 && x[1] > 0.5; };
  long long inside = 0;
  for (const mf::OctreeFace& f : mf::octreeFaces(t, leaves))
    inside += !inVoid(t.centre(leaves.nodes[f.lower])) && !inVoid(t.centre(leaves.nodes[f.upper]));
  EXPECT_EQ(static_cast<long long>(c.faces.size()), inside);
  long long valid = 0, invalid = 0;
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    EXPECT_FALSE(inVoid(t.centre(leaves.nodes[c.faces[f].lower])));
    EXPECT_FALSE(inVoid(t.centre(leaves.nodes[c.faces[f].upper])));
    if (c.faceValid[f]) {
      EXPECT_LT(c.transport[f].vec().norm(), 1e-14);
      ++valid;
    } else {
      EXPECT_EQ(c.transport[f].w(), 1);
      ++invalid;
    }
  }
  EXPECT_GT(valid, 0);
  EXPECT_EQ(c.invalidPairs, invalid);
  for (std::size_t l = 0; l < leaves.nodes.size(); ++l) {
    const Eigen::Vector3d x = t.centre(leaves.nodes[l]);
    EXPECT_EQ(c.mask[l] != 0, !(x[0] > 0.5 && x[1] > 0.5));
  }
}
} // namespace
