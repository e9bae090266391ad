// Resampling voxel frames onto tets (.fra export) and face matchings (.perm export).
#include "mfConnection.h"
#include "mfError.h"
#include "mfFrameExport.h"
#include "mfFrameFiles.h"
#include "mfSingularities.h"
#include "mfSphericalHarmonics.h"
#include "mfTestMeshes.h"
#include "mfTetMesh.h"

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
