// Resampling voxel frames onto tets (.fra export) and face matchings (.perm export); the boundary
// tets snapped onto their faces (an axis along A^-1 n, g F_i parallel to n; on a feature edge or
// corner the frame its two faces fix).
#include "mfConnection.h"
#include "mfError.h"
#include "mfFrameExport.h"
#include "mfFrameFiles.h"
#include "mfMedit.h"
#include "mfSingularities.h"
#include "mfSphericalHarmonics.h"
#include "mfTestMeshes.h"
#include "mfTetMesh.h"
#include "mfTetSingularities.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace {
mf::SHGrid gridOf(int n, const std::function<Eigen::Quaterniond(const Eigen::Vector3d&)>& R)
{
  mf::SHGrid g;
  g.dims = {{n, n, n}};
  g.spacing = Eigen::Vector3d::Constant(1.0 / n);
  g.origin = 0.5 * g.spacing;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d x = g.origin + Eigen::Vector3d(i, j, k).cwiseProduct(g.spacing);
        g.sh.push_back(mf::frameSH(R(x)));
        g.mask.push_back(1);
      }
  return g;
}

mf::TetBoundaryOptions sampledBoundary()
{
  mf::TetBoundaryOptions o;
  o.align = false;
  return o;
}

// Frame distance modulo the octahedral group (0 for the same frame).
double frameDistance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B)
{
  double trace;
  mf::nearestOctahedral(A.transpose() * B, &trace);
  return std::acos(std::clamp((trace - 1.0) / 2.0, -1.0, 1.0));
}
} // namespace

TEST(FrameExport, ConstantFieldIsReproducedOnEveryTet)
{
  const mf::TetMesh mesh = mftest::kuhnCube(3);
  const Eigen::Quaterniond R0 =
    Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const mf::SHGrid grid = gridOf(6, [&](const Eigen::Vector3d&) { return R0; });
  // A = diag(2, 1, 0.5) everywhere: F = A^{-1} R.
  const Eigen::Matrix3d A = Eigen::Vector3d(2, 1, 0.5).asDiagonal();
  const std::vector<Eigen::Matrix3d> vertexA(mesh.numberOfPoints(), A);
  const mf::Connection connection(mesh, vertexA, mf::ConnectionScheme::Thesis);
  const mf::TetFrameField field =
    mf::resampleOntoTets(mesh, vertexA, grid, &connection, {}, sampledBoundary());
  ASSERT_EQ(static_cast<int>(field.frames.size()), mesh.numberOfTets());
  EXPECT_EQ(field.invalidTransports, 0);
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    const Eigen::Matrix3d R = field.rotations[t].toRotationMatrix();
    EXPECT_LT(frameDistance(R, R0.toRotationMatrix()), 1e-9) << "tet " << t;
    EXPECT_LT((A * field.frames[t] - R).norm(), 1e-12);
  }
  // Every listed matching relabels b's frame vectors into a's exactly (transport = identity).
  for (const mf::FaceMatching& m : field.matchings) {
    for (int i = 0; i < 3; ++i) {
      const int j = std::abs(m.targetAxis[i]) - 1;
      const double s = m.targetAxis[i] > 0 ? 1.0 : -1.0;
      EXPECT_LT((field.frames[m.tetA].col(i) - s * field.frames[m.tetB].col(j)).norm(), 1e-9);
    }
  }
}

TEST(FrameExport, MatchingsFollowTheFieldAndRoundTripThroughFiles)
{
  // A frame field turning about z by a quarter turn across the cube: R_z(pi/2 x). Tets sampled at
  // different x get genuinely different frames; the matchings connect them consistently.
  const mf::TetMesh mesh = mftest::kuhnCube(4);
  const mf::SHGrid grid = gridOf(16, [](const Eigen::Vector3d& x) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2 * x.x(), Eigen::Vector3d::UnitZ()));
  });
  const std::vector<Eigen::Matrix3d> vertexA(mesh.numberOfPoints(), Eigen::Matrix3d::Identity());
  const mf::Connection connection(mesh, vertexA, mf::ConnectionScheme::Thesis);
  const mf::TetFrameField field =
    mf::resampleOntoTets(mesh, vertexA, grid, &connection, {}, sampledBoundary());
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int v = 0; v < 4; ++v)
      c += 0.25 * mesh.vertex(t, v);
    const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(M_PI / 2 * c.x(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    // Trilinear SH interpolation of a smooth field: error O(h^2) of the 1/16 grid.
    EXPECT_LT(frameDistance(field.rotations[t].toRotationMatrix(), expected), 0.01) << t;
  }
  // Across every interior face the matched vectors of a and b are close (the field is smooth).
  for (const mf::FaceMatching& m : field.matchings)
    for (int i = 0; i < 3; ++i) {
      const int j = std::abs(m.targetAxis[i]) - 1;
      const double s = m.targetAxis[i] > 0 ? 1.0 : -1.0;
      EXPECT_GT(field.frames[m.tetA].col(i).dot(s * field.frames[m.tetB].col(j)), 0.9);
    }

  const std::string fra = ::testing::TempDir() + "/export-test.fra";
  const std::string perm = ::testing::TempDir() + "/export-test.perm";
  mf::writeFra(fra, field.frames);
  mf::writePerm(perm, mesh.numberOfTets(), field.matchings);
  EXPECT_EQ(mf::readFra(fra), field.frames);
  int tets = 0;
  const auto back = mf::readPerm(perm, tets);
  EXPECT_EQ(tets, mesh.numberOfTets());
  ASSERT_EQ(back.size(), field.matchings.size());
  for (std::size_t f = 0; f < back.size(); ++f) {
    EXPECT_EQ(back[f].tetA, field.matchings[f].tetA);
    EXPECT_EQ(back[f].tetB, field.matchings[f].tetB);
    EXPECT_EQ(back[f].targetAxis, field.matchings[f].targetAxis);
  }
}

TEST(FrameExport, BoundaryTetsAreSnappedOntoTheirFaces)
{
  // The unit cube's tets and a constant frame off the axes. A tet with a boundary face and no
  // vertex on a cube edge must get a frame with an axis R_i parallel to A^-1 n, so that g F_i =
  // A R_i is parallel to n (MATH.md 5), here in a constant non-diagonal metric; a tet with a vertex
  // on a cube edge (a convex feature, 90 degrees) or corner has its frame fixed by the two faces
  // there (in the metric: an axis along m_a x m_b; with A = I: the cube's axes); the interior tets
  // keep the sampled frame.
  const mf::TetMesh mesh = mftest::kuhnCube(3);
  const Eigen::Quaterniond R0 =
    Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const mf::SHGrid grid = gridOf(6, [&](const Eigen::Vector3d&) { return R0; });
  Eigen::Matrix3d A;
  A << 2, 0.3, 0, 0.3, 1, 0.2, 0, 0.2, 0.5;
  const std::vector<Eigen::Matrix3d> vertexA(mesh.numberOfPoints(), A);
  const std::vector<Eigen::Matrix3d> flat(mesh.numberOfPoints(), Eigen::Matrix3d::Identity());
  const mf::Connection connection(mesh, vertexA, mf::ConnectionScheme::Thesis);
  const mf::TetFrameField metric = mf::resampleOntoTets(mesh, vertexA, grid, &connection);
  const mf::TetFrameField euclidean = mf::resampleOntoTets(mesh, flat, grid, nullptr);
  // The cube faces a point lies on, as a bit set (bit 2a + side).
  auto facesOf = [](const Eigen::Vector3d& p) {
    int bits = 0;
    for (int a = 0; a < 3; ++a)
      bits |= (p[a] == 0 ? 1 : 0) << (2 * a) | (p[a] == 1 ? 1 : 0) << (2 * a + 1);
    return bits;
  };
  auto popcount = [](int bits) {
    int n = 0;
    for (; bits; bits &= bits - 1)
      ++n;
    return n;
  };
  int aligned = 0, fixed = 0, fixedOnOneEdge = 0, interior = 0;
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    EXPECT_LT((A * metric.frames[t] - metric.rotations[t].toRotationMatrix()).norm(), 1e-12);
    int onFeature = 0; // the cube faces of a feature edge or corner the tet touches
    for (int i = 0; i < 4 && !onFeature; ++i) {
      // A vertex on a cube edge (two faces) or corner (three): the tet takes that feature.
      const int faces = facesOf(mesh.vertex(t, i));
      if (popcount(faces) >= 2)
        onFeature = faces;
    }
    std::vector<Eigen::Vector3d> normals;
    for (int k = 0; k < 4; ++k) {
      if (mesh.neighbors[t][k] >= 0)
        continue;
      const auto& f = mf::TetMesh::faceVertices[k];
      normals.push_back((mesh.vertex(t, f[1]) - mesh.vertex(t, f[0]))
                          .cross(mesh.vertex(t, f[2]) - mesh.vertex(t, f[0]))
                          .normalized());
    }
    const Eigen::Matrix3d R = metric.rotations[t].toRotationMatrix();
    const Eigen::Matrix3d E = euclidean.rotations[t].toRotationMatrix();
    if (onFeature) {
      ++fixed;
      // In the metric the two faces' metric directions m = A^-1 n are not orthogonal: the fixed
      // frame is their symmetric orthonormalisation, whose third axis is along m_a x m_b (where
      // the tet touches one cube edge only, so that the feature is known).
      int touched = 0;
      for (int i = 0; i < 4; ++i)
        touched |= popcount(facesOf(mesh.vertex(t, i))) >= 2 ? facesOf(mesh.vertex(t, i)) : 0;
      if (popcount(touched) == 2) {
        Eigen::Vector3d m[2];
        int found = 0;
        for (int a = 0; a < 3; ++a)
          if (touched & (3 << (2 * a)))
            m[found++] = A.ldlt().solve(Eigen::Vector3d::Unit(a)).normalized();
        const Eigen::Vector3d axis = m[0].cross(m[1]).normalized();
        EXPECT_NEAR((R.transpose() * axis).cwiseAbs().maxCoeff(), 1, 1e-12) << "tet " << t;
        ++fixedOnOneEdge;
      }
      // The feature's two faces' normals are frame axes (any two of a corner's three are too).
      for (int a = 0; a < 3; ++a) {
        if (onFeature & (3 << (2 * a))) {
          EXPECT_NEAR((E.transpose() * Eigen::Vector3d::Unit(a)).cwiseAbs().maxCoeff(), 1, 1e-12)
            << "tet " << t;
        }
      }
    } else if (!normals.empty()) {
      ++aligned;
      ASSERT_EQ(normals.size(), 1u); // two faces of a tet share an edge: a cube edge
      double best = 0;
      for (int i = 0; i < 3; ++i)
        best = std::max(best, std::abs((A * R.col(i)).normalized().dot(normals[0])));
      EXPECT_NEAR(best, 1, 1e-12) << "tet " << t;
    } else {
      ++interior;
      EXPECT_LT(frameDistance(R, R0.toRotationMatrix()), 1e-9) << "tet " << t;
    }
  }
  EXPECT_GT(aligned, 0);
  EXPECT_GT(fixed, 0);
  EXPECT_GT(fixedOnOneEdge, 0);
  EXPECT_GT(interior, 0);
  // (That the matchings are those of the snapped frames: the octopus test below, which snaps.)
  // Snapping an aligned field changes nothing: the identity is aligned with every cube face.
  const mf::SHGrid identity =
    gridOf(6, [](const Eigen::Vector3d&) { return Eigen::Quaterniond::Identity(); });
  const mf::TetFrameField same = mf::resampleOntoTets(mesh, flat, identity, nullptr);
  for (int t = 0; t < mesh.numberOfTets(); ++t)
    EXPECT_LT(frameDistance(same.rotations[t].toRotationMatrix(), Eigen::Matrix3d::Identity()),
              1e-9);
  mf::TetBoundaryOptions bad;
  for (double angle : {0.5, 90.0, std::nan("")}) {
    bad.featureAngle = angle;
    EXPECT_THROW(mf::resampleOntoTets(mesh, flat, identity, nullptr, {}, bad), mf::InputError);
  }
}

TEST(FrameExport, RejectsInconsistentInput)
{
  const mf::TetMesh mesh = mftest::kuhnCube(1);
  mf::SHGrid grid =
    gridOf(2, [](const Eigen::Vector3d&) { return Eigen::Quaterniond::Identity(); });
  const std::vector<Eigen::Matrix3d> tooFew(3, Eigen::Matrix3d::Identity());
  EXPECT_THROW(mf::resampleOntoTets(mesh, tooFew, grid, nullptr), mf::InputError);
  const std::vector<Eigen::Matrix3d> vertexA(mesh.numberOfPoints(), Eigen::Matrix3d::Identity());
  std::fill(grid.mask.begin(), grid.mask.end(), 0);
  EXPECT_THROW(mf::resampleOntoTets(mesh, vertexA, grid, nullptr), mf::InputError);
}

TEST(FrameExport, EveryFaceOfANonConvexMeshIsMatchedAsItsFramesSay)
{
  // octopus-low: 5 interior faces whose centroid-to-centroid segment leaves the domain. With a
  // constant metric (no transport) the .perm must agree, face by face, with the matchings a reader
  // recomputes from the .fra (nearest of the 24 rotations), and so must the singular edges.
  mf::MeditMesh medit = mf::readMedit(std::string(METRICFIELDS_DATA_DIR) + "/octopus-low.mesh");
  const mf::TetMesh mesh = mf::TetMesh::create(medit.vertices, medit.tetrahedra);
  Eigen::AlignedBox3d box;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : mesh.points) {
    box.extend(p);
    c += p / mesh.numberOfPoints();
  }
  // A singular line about z through the mean vertex (the body), frames tilted off the axes.
  const Eigen::Vector3d d = Eigen::Vector3d(0.1, 0.2, 1).normalized();
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()));
  mf::SHGrid grid;
  grid.dims = {{24, 24, 24}};
  grid.spacing = box.sizes() / 23;
  grid.origin = box.min();
  for (int k = 0; k < 24; ++k)
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 24; ++i) {
        const Eigen::Vector3d r = grid.centre(i, j, k) - c;
        const double azimuth = std::atan2(r.y(), r.x());
        grid.sh.push_back(
          mf::frameSH(Eigen::Quaterniond(Eigen::AngleAxisd(azimuth / 4, d)) * tilt));
        grid.mask.push_back(1);
      }
  const std::vector<Eigen::Matrix3d> vertexA(mesh.numberOfPoints(), Eigen::Matrix3d::Identity());
  const mf::Connection connection(mesh, vertexA, mf::kDefaultConnectionScheme);
  const mf::TetFrameField field = mf::resampleOntoTets(mesh, vertexA, grid, &connection);
  EXPECT_EQ(field.invalidTransports, 0);

  const std::string fra = ::testing::TempDir() + "/octopus-export.fra";
  const std::string perm = ::testing::TempDir() + "/octopus-export.perm";
  mf::writeFra(fra, field.frames);
  mf::writePerm(perm, mesh.numberOfTets(), field.matchings);
  int tets = 0;
  const mf::TetFaceMatchings listed = mf::tetMatchingsFromList(mesh, mf::readPerm(perm, tets));
  const mf::TetFrames frames = mf::decomposeFrames(mesh, mf::readFra(fra));
  const mf::TetFaceMatchings recomputed = mf::matchTetFrames(mesh, frames);
  int faces = 0, nonIdentity = 0;
  for (int a = 0; a < mesh.numberOfTets(); ++a)
    for (int k = 0; k < 4; ++k)
      if (mesh.neighbors[a][k] > a) {
        ++faces;
        nonIdentity += listed[a][k] != 0;
        EXPECT_EQ(listed[a][k], recomputed[a][k]) << "face " << a << " " << mesh.neighbors[a][k];
      }
  EXPECT_EQ(nonIdentity, static_cast<int>(field.matchings.size()));
  EXPECT_EQ(faces, (4 * mesh.numberOfTets() - static_cast<int>(mesh.boundaryFaces.size())) / 2);
  const mf::TetSingularities fromPerm = mf::extractTetSingularities(mesh, frames, listed);
  const mf::TetSingularities fromFrames = mf::extractTetSingularities(mesh, frames, recomputed);
  ASSERT_EQ(fromPerm.edges.size(), fromFrames.edges.size());
  EXPECT_GT(fromPerm.edges.size(), 3u);
  for (std::size_t e = 0; e < fromPerm.edges.size(); ++e) {
    EXPECT_EQ(fromPerm.edges[e].points, fromFrames.edges[e].points);
    EXPECT_EQ(fromPerm.edges[e].loop.element, fromFrames.edges[e].loop.element);
  }
}
