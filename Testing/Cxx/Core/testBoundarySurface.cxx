// Tests of mfBoundarySurface: nearest-triangle normals of a cube surface (faces, edges, corners,
// far outside), independent of the triangle order, and the rejection of degenerate triangles.
#include "mfBoundarySurface.h"
#include "mfError.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace {
using Eigen::Vector3d;

TEST(BoundarySurface, NearestBoundaryNormalsOfACubeSurface)
{
  // The 12 triangles of the unit cube, in two different orders.
  std::vector<std::array<Vector3d, 3>> tris;
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      Vector3d p[4];
      for (int k = 0; k < 4; ++k) {
        p[k] = Vector3d::Zero();
        p[k][a] = side;
        p[k][b] = (k == 1 || k == 2) ? 1 : 0;
        p[k][c] = (k >= 2) ? 1 : 0;
      }
      tris.push_back({{p[0], p[1], p[2]}});
      tris.push_back({{p[0], p[2], p[3]}});
    }
  std::vector<std::array<Vector3d, 3>> shuffled = tris;
  std::reverse(shuffled.begin(), shuffled.end());
  std::swap(shuffled[0][0], shuffled[0][2]);
  const mf::BoundarySurface s1(tris), s2(shuffled);
  const double tie = 1e-9;
  for (const auto* s : {&s1, &s2}) {
    double d = 0;
    mf::BoundaryNormals face = s->nearestNormals(Vector3d(0.5, 0.45, 0.1), tie, &d);
    EXPECT_NEAR(d, 0.1, 1e-15);
    ASSERT_EQ(face.count, 1);
    EXPECT_NEAR(std::abs(face.n[0].z()), 1, 1e-15);
    mf::BoundaryNormals edge = s->nearestNormals(Vector3d(0.1, 0.5, 0.1), tie);
    EXPECT_EQ(edge.count, 2);
    mf::BoundaryNormals corner = s->nearestNormals(Vector3d(0.1, 0.1, 0.1), tie);
    EXPECT_EQ(corner.count, 3);
    // Far outside: still the nearest face.
    mf::BoundaryNormals out = s->nearestNormals(Vector3d(5, 0.5, 0.5), tie, &d);
    EXPECT_NEAR(d, 4, 1e-12);
    ASSERT_EQ(out.count, 1);
    EXPECT_NEAR(std::abs(out.n[0].x()), 1, 1e-15);
  }
  // Same normals, same order, whatever the triangle order.
  const mf::BoundaryNormals a = s1.nearestNormals(Vector3d(0.1, 0.5, 0.1), tie);
  const mf::BoundaryNormals b = s2.nearestNormals(Vector3d(0.1, 0.5, 0.1), tie);
  for (int k = 0; k < a.count; ++k)
    EXPECT_EQ(a.n[k], b.n[k]);
  std::vector<std::array<Vector3d, 3>> degenerate(1);
  degenerate[0] = {{Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitX()}};
  EXPECT_THROW(mf::BoundarySurface{degenerate}, mf::InputError);
}
} // namespace
