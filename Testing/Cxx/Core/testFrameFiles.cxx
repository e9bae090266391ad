// .fra / .perm files: exact round trips and rejection of malformed files.
#include "mfError.h"
#include "mfExpectInputError.h"
#include "mfFrameFiles.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace {
// Per-process names: several build trees may run these tests at the same time.
std::string temp(const char* name)
{
  return ::testing::TempDir() + "/mf-" + std::to_string(static_cast<long>(getpid())) + "-" + name;
}
} // namespace

TEST(FrameFiles, FraRoundTripIsExact)
{
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Matrix3d> frames(50);
  for (auto& F : frames) {
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    F = Eigen::Vector3d(1.0 + std::abs(normal(rng)), 0.5, 2.0).asDiagonal() *
        q.normalized().toRotationMatrix();
  }
  const std::string path = temp("frames.fra");
  mf::writeFra(path, frames);
  const auto back = mf::readFra(path);
  ASSERT_EQ(back.size(), frames.size());
  for (std::size_t t = 0; t < frames.size(); ++t) {
    EXPECT_EQ(back[t], frames[t]) << "tet " << t; // %.17g is exact for doubles
  }
  // Layout: header, count line, then columns as lines.
  std::ifstream in(path);
  std::string a, b;
  std::getline(in, a);
  std::getline(in, b);
  EXPECT_EQ(a, "FRA 1");
  EXPECT_EQ(b, "50 3 1");
  double x, y, z;
  in >> x >> y >> z;
  EXPECT_EQ(x, frames[0](0, 0));
  EXPECT_EQ(y, frames[0](1, 0));
  EXPECT_EQ(z, frames[0](2, 0));
  std::remove(path.c_str());
}

TEST(FrameFiles, PermRoundTripAndSignedAxes)
{
  Eigen::Matrix3d G;
  G << 0, -1, 0, 1, 0, 0, 0, 0, 1; // R_z(90): e_x -> e_y, e_y -> -e_x
  const auto axes = mf::signedAxes(G);
  EXPECT_EQ(axes[0], 2);
  EXPECT_EQ(axes[1], -1);
  EXPECT_EQ(axes[2], 3);
  EXPECT_THROW(mf::signedAxes(Eigen::Matrix3d::Constant(0.5)), mf::InputError);

  std::vector<mf::FaceMatching> faces(3);
  faces[0] = {0, 1, axes};
  faces[1] = {4, 2, {{-1, -2, 3}}};
  faces[2] = {3, 5, {{3, 1, 2}}};
  const std::string path = temp("frames.perm");
  mf::writePerm(path, 6, faces);
  int tets = 0;
  const auto back = mf::readPerm(path, tets);
  EXPECT_EQ(tets, 6);
  ASSERT_EQ(back.size(), 3u);
  for (int f = 0; f < 3; ++f) {
    EXPECT_EQ(back[f].tetA, faces[f].tetA);
    EXPECT_EQ(back[f].tetB, faces[f].tetB);
    EXPECT_EQ(back[f].targetAxis, faces[f].targetAxis);
  }
  std::remove(path.c_str());
}

TEST(FrameFiles, MalformedFilesAreRejected)
{
  const std::string path = temp("bad.fra");
  {
    std::ofstream out(path);
    out << "FRA 1\n2 3 1\n1 0 0\n0 1 0\n0 0 1\n1 0 0\n";
  }
  EXPECT_THROW(mf::readFra(path), mf::InputError);
  {
    std::ofstream out(path);
    out << "PERM 1\n2 1 3\n0 7 1 2 3\n";
  }
  int tets = 0;
  EXPECT_THROW(mf::readPerm(path, tets), mf::InputError);
  {
    std::ofstream out(path);
    out << "PERM 1\n2 1 3\n0 1 1 4 3\n";
  }
  EXPECT_THROW(mf::readPerm(path, tets), mf::InputError);
  EXPECT_THROW(mf::readFra(temp("missing.fra")), mf::InputError);
  std::remove(path.c_str());
}

TEST(FrameFiles, PermAxesMustBeASignedPermutation)
{
  // Every entry is in +-1..3, but vectors 1 and 2 of tet a would both map to vector 1 of tet b.
  const std::string path = temp("dup.perm");
  {
    std::ofstream out(path);
    out << "PERM 1\n2 1 3\n0 1 1 -1 3\n";
  }
  int tets = 0;
  mftest::expectInputError([&] { mf::readPerm(path, tets); },
                           {"axes 1 -1 3, not a signed permutation"});
  std::remove(path.c_str());

  // The writer refuses the same matching, and a tet outside the mesh, before creating the file.
  std::vector<mf::FaceMatching> faces(1);
  faces[0] = {0, 1, {{2, 2, 3}}};
  EXPECT_THROW(mf::writePerm(path, 2, faces), mf::InputError);
  faces[0] = {0, 2, {{2, 1, 3}}};
  EXPECT_THROW(mf::writePerm(path, 2, faces), mf::InputError);
  EXPECT_FALSE(std::ifstream(path).good()) << "a rejected matching left a file behind";
}

TEST(FrameFiles, CorruptCountsAreReportedAsTruncation)
{
  // Counts of 10^12 must end in an mf::InputError at the first missing value, not in a
  // terabyte allocation (std::bad_alloc or the OOM killer).
  const std::string path = temp("huge");
  {
    std::ofstream out(path);
    out << "FRA 1\n1000000000000 3 1\n1 0 0\n0 1 0\n0 0 1\n";
  }
  mftest::expectInputError([&] { mf::readFra(path); }, {"missing value for tet 1"});
  {
    std::ofstream out(path);
    out << "PERM 1\n4 1000000000000 3\n0 1 2 1 3\n";
  }
  int tets = 0;
  mftest::expectInputError([&] { mf::readPerm(path, tets); }, {"truncated at face 1"});
  std::remove(path.c_str());
}

TEST(FrameFiles, NonFiniteFramesAreNotWritten)
{
  std::vector<Eigen::Matrix3d> frames(3, Eigen::Matrix3d::Identity());
  frames[2](1, 0) = std::nan("");
  const std::string path = temp("nan.fra");
  mftest::expectInputError([&] { mf::writeFra(path, frames); }, {"tet 2"});
  EXPECT_FALSE(std::ifstream(path).good());
}
