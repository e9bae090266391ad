// Findings worth a warning on valid meshes: components, cavities, unused points.
#include "mfMeshQuality.h"
#include "mfTestMeshes.h"

#include <gtest/gtest.h>

TEST(MeshQuality, CubeIsOneComponentWithoutCavities)
{
  const mf::MeshQuality q = mf::meshQuality(mftest::kuhnCube(3));
  EXPECT_EQ(q.components, 1);
  EXPECT_EQ(q.boundarySurfaces, 1);
  EXPECT_EQ(q.cavities(), 0);
  EXPECT_EQ(q.unusedPoints, 0);
  EXPECT_TRUE(mf::meshQualityWarnings(q).empty());
}

TEST(MeshQuality, CavityComponentsAndUnusedPoints)
{
  // The 3^3 lattice without its centre cube (tets 6 * 13 .. 6 * 13 + 5): one cavity.
  std::vector<Eigen::Vector3d> points = mftest::latticePoints(3);
  std::vector<std::array<int, 4>> tets = mftest::kuhnTets(3);
  tets.erase(tets.begin() + 6 * 13, tets.begin() + 6 * 14);
  points.push_back(Eigen::Vector3d(5, 5, 5)); // used by no tet
  const mf::MeshQuality hollow = mf::meshQuality(mf::TetMesh::create(points, tets));
  EXPECT_EQ(hollow.components, 1);
  EXPECT_EQ(hollow.boundarySurfaces, 2);
  EXPECT_EQ(hollow.cavities(), 1);
  EXPECT_EQ(hollow.unusedPoints, 1);
  EXPECT_EQ(hollow.firstUnusedPoint, 64);
  const std::vector<std::string> w = mf::meshQualityWarnings(hollow);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0],
            "the mesh has 1 cavities (inner boundary surfaces); the frames align to them as "
            "to the outer boundary");
  EXPECT_EQ(w[1], "1 points are used by no tet (the first is point 64)");

  // Two unit cubes 2 apart: two components, no cavity.
  std::vector<Eigen::Vector3d> two = mftest::latticePoints(1);
  std::vector<std::array<int, 4>> twoTets = mftest::kuhnTets(1);
  for (int i = 0; i < 8; ++i)
    two.push_back(two[i] + Eigen::Vector3d(2, 0, 0));
  for (int t = 0; t < 6; ++t)
    twoTets.push_back({twoTets[t][0] + 8, twoTets[t][1] + 8, twoTets[t][2] + 8, twoTets[t][3] + 8});
  const mf::MeshQuality q = mf::meshQuality(mf::TetMesh::create(two, twoTets));
  EXPECT_EQ(q.components, 2);
  EXPECT_EQ(q.cavities(), 0);
  EXPECT_EQ(mf::meshQualityWarnings(q).at(0),
            "the mesh has 2 connected components (tets joined through faces); each is a domain of "
            "its own");
}
