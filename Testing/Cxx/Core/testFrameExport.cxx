// Resampling voxel frames onto tets (.fra export) and face matchings (.perm export).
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
  const mf::TetFrameField field = mf::resampleOntoTets(mesh, vertexA, grid, &connection);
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
  const mf::TetFrameField field = mf::resampleOntoTets(mesh, vertexA, grid, &connection);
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
