// Checks before TetGen: extents, open surfaces and self-intersections, each decided exactly.
#include "mfExpectInputError.h"
#include "mfMeshingInput.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace {
using Vec = Eigen::Vector3d;

// The four outward faces of the tetrahedron with corners p[first .. first + 3].
void addTetSurface(std::vector<std::vector<int>>& polygons, int first)
{
  const int a = first, b = first + 1, c = first + 2, d = first + 3;
  polygons.insert(polygons.end(), {{a, c, b}, {a, b, d}, {b, c, d}, {a, d, c}});
}

std::vector<Vec> tetCorners(const Vec& shift)
{
  return {shift + Vec(0, 0, 0), shift + Vec(1, 0, 0), shift + Vec(0, 1, 0), shift + Vec(0, 0, 1)};
}

// Two tetrahedra: the unit one and one moved by `shift`.
mf::SurfaceDefects twoTets(const Vec& shift)
{
  std::vector<Vec> points = tetCorners(Vec::Zero());
  const std::vector<Vec> moved = tetCorners(shift);
  points.insert(points.end(), moved.begin(), moved.end());
  std::vector<std::vector<int>> polygons;
  addTetSurface(polygons, 0);
  addTetSurface(polygons, 4);
  return mf::findSurfaceDefects(points, polygons);
}
} // namespace

TEST(MeshingInput, ClosedTetrahedronHasNoDefects)
{
  std::vector<std::vector<int>> polygons;
  addTetSurface(polygons, 0);
  const mf::SurfaceDefects d = mf::findSurfaceDefects(tetCorners(Vec::Zero()), polygons);
  EXPECT_TRUE(d.degeneratePolygons.empty());
  EXPECT_TRUE(d.openEdges.empty());
  EXPECT_EQ(d.intersectionCount, 0);
  EXPECT_NO_THROW(mf::requireClosedSurface(tetCorners(Vec::Zero()), polygons));
}

TEST(MeshingInput, OpenSurfaceNamesItsBoundaryEdges)
{
  std::vector<std::vector<int>> polygons;
  addTetSurface(polygons, 0);
  polygons.pop_back(); // face (0, 3, 2) removed: its three edges are boundary edges
  const mf::SurfaceDefects d = mf::findSurfaceDefects(tetCorners(Vec::Zero()), polygons);
  const std::vector<std::array<int, 2>> expected = {{0, 2}, {0, 3}, {2, 3}};
  EXPECT_EQ(d.openEdges, expected);
  mftest::expectInputError([&] { mf::requireClosedSurface(tetCorners(Vec::Zero()), polygons); },
                           {"not closed: 3 boundary edges", "from point 0 (0, 0, 0) to point 2"});
}

TEST(MeshingInput, OverlappingTetrahedraIntersect)
{
  // Disjoint: none. Overlapping (moved by 0.3 along x): the faces cross.
  EXPECT_EQ(twoTets(Vec(2, 0, 0)).intersectionCount, 0);
  const mf::SurfaceDefects d = twoTets(Vec(0.3, 0.1, 0.1));
  EXPECT_GT(d.intersectionCount, 0);
  ASSERT_FALSE(d.intersections.empty());
  for (const auto& pair : d.intersections) {
    EXPECT_LT(pair[0], 4); // one face of each tetrahedron
    EXPECT_GE(pair[1], 4);
  }
}

TEST(MeshingInput, TouchingCountsSharingDoesNot)
{
  // A corner exactly on the other's face (distinct point ids): touching is an intersection.
  EXPECT_GT(twoTets(Vec(0.25, 0.25, 0.5)).intersectionCount, 0); // corner 0 at x + y + z = 1
  // A shared corner (same coordinates, so the same point): only the vertex is shared.
  EXPECT_EQ(twoTets(Vec(1, 0, 0)).intersectionCount, 0);
  // A duplicated face is a coplanar overlap.
  std::vector<std::vector<int>> polygons;
  addTetSurface(polygons, 0);
  polygons.push_back({0, 2, 1});
  polygons.push_back({0, 1, 2});
  const mf::SurfaceDefects d = mf::findSurfaceDefects(tetCorners(Vec::Zero()), polygons);
  EXPECT_TRUE(d.openEdges.empty());
  EXPECT_EQ(d.intersectionCount, 3); // faces 0, 4 and 5 pairwise
}

TEST(MeshingInput, FlatDoubleSidedTriangle)
{
  // Closed (every edge twice) but both faces are the same triangle: a flat extent along z.
  const std::vector<Vec> points = {Vec(0, 0, 0), Vec(1, 0, 0), Vec(0, 1, 0)};
  const mf::SurfaceDefects d = mf::findSurfaceDefects(points, {{0, 1, 2}, {0, 2, 1}});
  EXPECT_TRUE(d.openEdges.empty());
  EXPECT_EQ(d.intersectionCount, 1);
}

TEST(MeshingInput, DegeneratePolygon)
{
  std::vector<Vec> points = tetCorners(Vec::Zero());
  points.push_back(Vec(0.5, 0, 0)); // on the edge 0-1
  std::vector<std::vector<int>> polygons;
  addTetSurface(polygons, 0);
  polygons.push_back({0, 4, 1});
  mftest::expectInputError([&] { mf::requireClosedSurface(points, polygons); },
                           {"zero-area polygons (collinear or repeated vertices): 1", "polygon 4"});
}

TEST(MeshingInput, Extents)
{
  const Vec zero = Vec::Zero();
  EXPECT_NO_THROW(mf::requireMeshableExtent(zero, Vec(1, 2, 3), "the box"));
  EXPECT_NO_THROW(mf::requireMeshableExtent(zero, Vec::Constant(1e-20), "the box"));
  mftest::expectInputError(
    [&] { mf::requireMeshableExtent(zero, Vec::Constant(1e-100), "the box"); },
    {"the box: axis 0 has [0, 1e-100]", "within [1e-30, 1e30]"});
  mftest::expectInputError(
    [&] { mf::requireMeshableExtent(Vec::Constant(1e6), Vec::Constant(1e6 + 1e-6), "b"); },
    {"below 1e-9 of its coordinates' magnitude"});
  mftest::expectInputError([&] { mf::requireMeshableExtent(zero, Vec(1, 1, 1e-7), "b"); },
                           {"axis 2 has [0, 1e-07]", "below 1e-6 of the longest"});
  mftest::expectInputError([&] { mf::requireMeshableExtent(zero, Vec(1, NAN, 1), "b"); },
                           {"axis 1", "not finite"});
}
