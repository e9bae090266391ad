// Tests of mfBoundarySurface: a tet mesh's boundary as a surface (oriented by its tets);
// nearest-triangle normals of a cube surface (faces, edges, corners, far outside), independent of
// the triangle order, and the rejection of degenerate triangles; box normals (feature corners and
// edges fix frames, faces give one area-weighted normal, boxes the surface misses none) on a cube,
// a rotated cube and a coarse cylinder; the boundary voxels of a grid are those the surface crosses
// (or, as an option, those with a masked neighbour: both counted independently on an octahedron),
// and their normal off the features is the area-weighted mean unless it is more than maxBlend from
// the nearest face's (closed forms at a smooth crease); a fillet narrower than the rounding width
// gets the frame of the edge it rounds, a chamfer (a sharp feature) and a small ball none; the
// yes-or-no distance test within() agrees with the nearest distance, near and far outside.
#include "mfBoundarySurface.h"
#include "mfError.h"
#include "mfRandom.h"
#include "mfSingularities.h"
#include "mfTestMeshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace {
using Eigen::Vector3d;

std::vector<std::array<Vector3d, 3>> unitCube(
  const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity())
{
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
        p[k] = R * p[k];
      }
      tris.push_back({{p[0], p[1], p[2]}});
      tris.push_back({{p[0], p[2], p[3]}});
    }
  return tris;
}

TEST(BoundarySurface, NearestBoundaryNormalsOfACubeSurface)
{
  // The 12 triangles of the unit cube, in two different orders.
  const std::vector<std::array<Vector3d, 3>> tris = unitCube();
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
Eigen::AlignedBox3d cubeAt(const Vector3d& c, double half)
{
  return Eigen::AlignedBox3d(c - Vector3d::Constant(half), c + Vector3d::Constant(half));
}

TEST(BoundarySurface, BoxNormalsFixFramesOnlyOnFeatures)
{
  const mf::BoundarySurface s(unitCube());
  EXPECT_EQ(s.features().count(mf::FeatureKind::Convex), 12);
  // A corner, an edge, a face, the interior, outside.
  const mf::BoundaryNormals corner = s.boxNormals(cubeAt(Vector3d(0.05, 0.05, 0.05), 0.1));
  ASSERT_EQ(corner.count, 2);
  EXPECT_EQ(corner.n[0].dot(corner.n[1]), 0);
  const mf::BoundaryNormals edge = s.boxNormals(cubeAt(Vector3d(0.05, 0.5, 0.05), 0.1));
  ASSERT_EQ(edge.count, 2);
  EXPECT_EQ(std::abs(edge.n[0].x()) + std::abs(edge.n[1].x()), 1);
  EXPECT_EQ(std::abs(edge.n[0].z()) + std::abs(edge.n[1].z()), 1);
  const mf::BoundaryNormals face = s.boxNormals(cubeAt(Vector3d(0.5, 0.45, 0.05), 0.1));
  ASSERT_EQ(face.count, 1);
  EXPECT_NEAR(std::abs(face.n[0].z()), 1, 1e-15);
  EXPECT_EQ(s.boxNormals(cubeAt(Vector3d(0.5, 0.5, 0.5), 0.2)).count, 0);
  EXPECT_EQ(s.boxNormals(cubeAt(Vector3d(2, 0.5, 0.5), 0.2)).count, 0);
  // A box touching the face z = 0 only from below (closed boxes): the face is inside it.
  EXPECT_EQ(
    s.boxNormals(Eigen::AlignedBox3d(Vector3d(0.4, 0.4, -0.2), Vector3d(0.6, 0.6, 0))).count, 1);
}

TEST(BoundarySurface, BoxNormalsOfARotatedCubeAreItsAxes)
{
  const Eigen::Matrix3d R =
    Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const mf::BoundarySurface s(unitCube(R));
  EXPECT_EQ(s.features().count(mf::FeatureKind::Convex), 12);
  EXPECT_EQ(s.features().corners.size(), 8u);
  // Boxes of half-width h: fixed exactly when they meet a feature edge, i.e. never farther than
  // h sqrt(3) from one, always when closer than h.
  const double h = 0.05;
  const mf::FeatureEdges& f = s.features();
  auto edgeDistance = [&](const Vector3d& p) {
    double d = 1e300;
    for (int e : f.featureEdges) {
      const Vector3d& a = f.points[f.edges[e].vertices[0]];
      const Vector3d& b = f.points[f.edges[e].vertices[1]];
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      d = std::min(d, (a + t * (b - a) - p).norm());
    }
    return d;
  };
  int fixed = 0, aligned = 0;
  for (int i = -10; i <= 20; ++i)
    for (int j = -10; j <= 20; ++j)
      for (int k = -10; k <= 20; ++k) {
        const Vector3d c = 0.1 * Vector3d(i, j, k);
        const mf::BoundaryNormals bn = s.boxNormals(cubeAt(c, h));
        // Every normal is one of the rotated axes (the two faces of an edge are never averaged).
        for (int n = 0; n < bn.count; ++n)
          EXPECT_NEAR((R.transpose() * bn.n[n]).cwiseAbs().maxCoeff(), 1, 1e-12);
        const double d = edgeDistance(c);
        if (bn.count == 2) {
          ++fixed;
          EXPECT_LE(d, h * std::sqrt(3.0));
        } else {
          EXPECT_GE(d, h);
        }
        aligned += bn.count == 1;
      }
  EXPECT_GT(fixed, 100);
  EXPECT_GT(aligned, 2 * fixed);
}

TEST(BoundarySurface, BoxNormalsAreAreaWeightedAcrossCoarseFaces)
{
  // The side of a prism over a regular 8-gon (no feature between side faces, 45 degrees apart
  // would be one with plain rounding: use a 12-gon, 30 degrees): a box centred on a vertical
  // edge of the side sees both faces equally, and its normal is the bisector.
  const int n = 12;
  const double pi = 3.14159265358979323846;
  std::vector<std::array<Vector3d, 3>> tris;
  std::vector<Vector3d> ring;
  for (int i = 0; i < n; ++i)
    ring.emplace_back(std::cos(2 * pi * i / n), std::sin(2 * pi * i / n), 0);
  const Vector3d up(0, 0, 1);
  for (int i = 0; i < n; ++i) {
    const Vector3d& a = ring[i];
    const Vector3d& b = ring[(i + 1) % n];
    tris.push_back({{a, b, b + up}});
    tris.push_back({{a, b + up, a + up}});
    tris.push_back({{Vector3d::Zero(), b, a}});
    tris.push_back({{up, a + up, b + up}});
  }
  const mf::BoundarySurface s(tris);
  EXPECT_EQ(s.features().count(mf::FeatureKind::Convex), 2 * n);
  const mf::BoundaryNormals bn = s.boxNormals(cubeAt(Vector3d(1, 0, 0.5), 0.05));
  ASSERT_EQ(bn.count, 1);
  EXPECT_NEAR(std::abs(bn.n[0].x()), 1, 1e-12);
}

TEST(BoundarySurface, BoundaryVoxelsAreThoseTheSurfaceCrosses)
{
  // A 4^3 grid over the unit cube (voxel boxes [i/4, (i+1)/4]): the 56 outer voxels are boundary
  // voxels, edges and corners fixed (24 + 8), faces aligned (24); the 8 inner ones interior.
  mf::VoxelGrid g;
  g.dims = {{4, 4, 4}};
  g.spacing = Vector3d::Constant(0.25);
  g.origin = Vector3d::Constant(0.125);
  const std::vector<unsigned char> mask(64, 1);
  const std::vector<mf::BoundaryNormals> bn =
    mf::surfaceBoundaryNormals(g, mask, mf::BoundarySurface(unitCube()));
  int counts[3] = {0, 0, 0};
  for (const auto& b : bn)
    ++counts[std::min(b.count, 2)];
  EXPECT_EQ(counts[0], 8);
  EXPECT_EQ(counts[1], 24);
  EXPECT_EQ(counts[2], 32);
}

// The closed octahedron |x| + |y| + |z| <= r.
std::vector<std::array<Vector3d, 3>> octahedron(double r)
{
  std::vector<std::array<Vector3d, 3>> tris;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2)
        tris.push_back({{Vector3d(sx * r, 0, 0), Vector3d(0, sy * r, 0), Vector3d(0, 0, sz * r)}});
  return tris;
}

// The octahedron's faces each cut into four `cuts` times and pushed onto the sphere of radius r.
std::vector<std::array<Vector3d, 3>> roundOctahedron(double r, int cuts)
{
  std::vector<std::array<Vector3d, 3>> tris = octahedron(1);
  for (int c = 0; c < cuts; ++c) {
    std::vector<std::array<Vector3d, 3>> finer;
    for (const auto& t : tris) {
      const Vector3d a = (t[0] + t[1]).normalized(), b = (t[1] + t[2]).normalized(),
                     m = (t[2] + t[0]).normalized();
      for (const std::array<Vector3d, 3>& u : {std::array<Vector3d, 3>{{t[0], a, m}},
                                               std::array<Vector3d, 3>{{a, t[1], b}},
                                               std::array<Vector3d, 3>{{m, b, t[2]}},
                                               std::array<Vector3d, 3>{{a, b, m}}})
        finer.push_back(u);
    }
    tris = finer;
  }
  for (auto& t : tris)
    for (Vector3d& p : t)
      p = r * p.normalized();
  return tris;
}

// Distance from x to triangle t, by its own route: to the plane where x projects inside the
// triangle, else to the nearest of its three edges.
double triangleDistance(const Vector3d& x, const std::array<Vector3d, 3>& t)
{
  const Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
  const Vector3d p = x - n.dot(x - t[0]) * n;
  bool inside = true;
  for (int k = 0; k < 3; ++k)
    inside = inside && n.dot((t[(k + 1) % 3] - t[k]).cross(p - t[k])) >= 0;
  if (inside)
    return std::abs(n.dot(x - t[0]));
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const Vector3d a = t[k], ab = t[(k + 1) % 3] - t[k];
    const double s = std::clamp(ab.dot(x - a) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + s * ab - x).norm());
  }
  return best;
}

TEST(BoundarySurface, DistanceTestAgreesWithTheNearestDistance)
{
  // The octahedron |x| + |y| + |z| = 1 seen from (a, a, a): the distance (3 a - 1) / sqrt(3).
  const mf::BoundarySurface diamond(octahedron(1));
  for (double a : {0.5, 1.0, 4.0}) {
    const double d = (3 * a - 1) / std::sqrt(3.0);
    EXPECT_TRUE(diamond.within(Vector3d(a, a, a), d * (1 + 1e-12)));
    EXPECT_FALSE(diamond.within(Vector3d(a, a, a), d * (1 - 1e-12)));
  }
  // A surface of 2048 triangles (a bucket grid of many cells) against points in and far around
  // it (the search leaves the grid): the nearest distance is the minimum over all triangles
  // (measured independently), and within(x, r) holds exactly for r >= it.
  const std::vector<std::array<Vector3d, 3>> tris = roundOctahedron(1, 4);
  const mf::BoundarySurface ball(tris);
  mf::SplitMix random(17);
  for (int i = 0; i < 400; ++i) {
    Vector3d x;
    for (int a = 0; a < 3; ++a)
      x[a] = (i % 2 ? 8 : 2.4) * (random.uniform() - 0.5);
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& t : tris)
      brute = std::min(brute, triangleDistance(x, t));
    double d = -1;
    ball.nearestNormals(x, 0, &d);
    EXPECT_NEAR(d, brute, 1e-12) << x.transpose();
    EXPECT_TRUE(ball.within(x, d * (1 + 1e-9))) << x.transpose();
    EXPECT_FALSE(ball.within(x, d * (1 - 1e-9))) << x.transpose();
  }
  // Exact ties: lattice points around a Kuhn cube, whose nearest points often lie on the faces of
  // the bucket cells (the grid's lower faces lie on the surface): within is closed, to the last
  // bit (the per-cell bound once pruned about 3 % of these).
  for (int n : {3, 8}) {
    const mf::BoundarySurface cube = mf::meshBoundarySurface(mftest::kuhnCube(n));
    mf::SplitMix lattice(n);
    for (int i = 0; i < 3000; ++i) {
      Vector3d x;
      for (int a = 0; a < 3; ++a)
        x[a] = std::round((lattice.uniform() * 3 - 1) * 4 * n) / (4.0 * n);
      double d = -1;
      cube.nearestNormals(x, 0, &d);
      ASSERT_TRUE(cube.within(x, d)) << n << ": " << x.transpose() << " at " << d;
      if (d > 0) {
        ASSERT_FALSE(cube.within(x, std::nextafter(d, 0.0))) << n << ": " << x.transpose();
      }
    }
  }
  EXPECT_FALSE(
    mf::BoundarySurface(std::vector<std::array<Vector3d, 3>>()).within(Vector3d::Zero(), 1));
}

TEST(BoundarySurface, BoundaryLayersOfAnOctahedron)
{
  // 8^3 voxels of 0.3 centred at odd multiples of 0.15 over |x|+|y|+|z| <= 1.1 (no voxel corner or
  // centre within 1e-6 of the surface: their sums are multiples of 0.15). Counted independently:
  // the surface crosses a voxel with its centre inside iff a corner of its box is outside (the
  // solid is convex); a MaskedNeighbour voxel has a face neighbour outside.
  const double r = 1.1, h = 0.3;
  mf::VoxelGrid g;
  g.dims = {{8, 8, 8}};
  g.spacing = Vector3d::Constant(h);
  g.origin = Vector3d::Constant(-1.05);
  auto inside = [&](const Vector3d& x) { return x.cwiseAbs().sum() < r; };
  std::vector<unsigned char> mask(512);
  for (long long v = 0; v < 512; ++v)
    mask[v] = inside(mf::voxelCentre(g, v));
  int crossing = 0, neighbour = 0;
  for (long long v = 0; v < 512; ++v) {
    if (!mask[v])
      continue;
    const Vector3d c = mf::voxelCentre(g, v);
    bool corner = false, face = false;
    for (int k = 0; k < 8; ++k)
      corner =
        corner || !inside(c + 0.5 * h * Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
    for (int a = 0; a < 3; ++a)
      for (int side = -1; side <= 1; side += 2)
        face = face || !inside(c + side * h * Vector3d::Unit(a));
    crossing += corner;
    neighbour += face;
  }
  ASSERT_GT(crossing, neighbour); // the voxels the slanted faces cross diagonally
  const mf::BoundarySurface s(octahedron(r));
  mf::BoundaryVoxelOptions options;
  for (auto layer : {mf::BoundaryVoxelOptions::Layer::SurfaceCrossing,
                     mf::BoundaryVoxelOptions::Layer::MaskedNeighbour}) {
    for (double blend : {0.0, 90.0}) {
      options.layer = layer;
      options.maxBlend = blend;
      int boundary = 0;
      for (const mf::BoundaryNormals& bn : mf::surfaceBoundaryNormals(g, mask, s, options)) {
        boundary += bn.count > 0;
        // A face normal (1, 1, 1) / sqrt(3) up to signs; the mean also sees the slivers of the
        // neighbouring faces in the box grown by 1e-6 (voxelBox()).
        if (bn.count == 1) {
          EXPECT_NEAR(bn.n[0].cwiseAbs().maxCoeff(), 1 / std::sqrt(3.0), blend == 0 ? 1e-12 : 1e-5);
        }
      }
      EXPECT_EQ(boundary,
                layer == mf::BoundaryVoxelOptions::Layer::SurfaceCrossing ? crossing : neighbour)
        << mf::layerName(layer) << ", largest blend " << blend;
    }
  }
}

TEST(BoundarySurface, TheMeanNormalUnlessItBlendsACreaseTooFar)
{
  // A prism under a roof whose faces meet at a ridge along y of dihedral 150 degrees (smooth at
  // feature angle 45): normals (+-sin 15, 0, cos 15). One voxel of side 1 centred at (0.1, 0, -0.2)
  // holds 0.6 of the ridge's x-extent on the +x face, whose plane is also nearest to the centre.
  // The mean line of the two faces' areas, x-extents 0.6 : 0.4 (+ 1e-6 each, voxelBox()), is at
  // phi from z, tan 2 phi = (aA - aB) / (aA + aB) tan 30: 3.29 degrees, 11.7 from the nearest face.
  const double pi = 3.14159265358979323846, t = std::tan(pi / 12);
  const Vector3d section[5] = {Vector3d(-2, 0, -2 * t),
                               Vector3d(0, 0, 0),
                               Vector3d(2, 0, -2 * t),
                               Vector3d(2, 0, -3),
                               Vector3d(-2, 0, -3)};
  std::vector<std::array<Vector3d, 3>> tris;
  const Vector3d front(0, -2, 0), back(0, 2, 0);
  for (int i = 1; i + 1 < 5; ++i) {
    tris.push_back({{section[0] + front, section[i] + front, section[i + 1] + front}});
    tris.push_back({{section[0] + back, section[i + 1] + back, section[i] + back}});
  }
  for (int i = 0; i < 5; ++i) {
    const Vector3d& a = section[i];
    const Vector3d& b = section[(i + 1) % 5];
    tris.push_back({{a + front, b + front, b + back}});
    tris.push_back({{a + front, b + back, a + back}});
  }
  const mf::BoundarySurface s(tris);
  mf::VoxelGrid g;
  g.dims = {{1, 1, 1}};
  g.spacing = Vector3d::Ones();
  g.origin = Vector3d(0.1, 0, -0.2);
  const std::vector<unsigned char> mask(1, 1);
  const double phi = 0.5 * std::atan(0.2 / (1 + 2e-6) * std::tan(pi / 6));
  mf::BoundaryVoxelOptions options;
  ASSERT_EQ(options.maxBlend, 10);
  for (double blend : {10.0, 0.0, 11.0, 12.0, 90.0}) {
    options.maxBlend = blend;
    const mf::BoundaryNormals bn = mf::surfaceBoundaryNormals(g, mask, s, options)[0];
    ASSERT_EQ(bn.count, 1);
    const double expected = blend < 15 - phi * 180 / pi ? pi / 12 : phi;
    EXPECT_NEAR(bn.n[0].x(), std::sin(expected), 1e-12) << "largest blend " << blend;
    EXPECT_NEAR(bn.n[0].z(), std::cos(expected), 1e-12) << "largest blend " << blend;
  }
  // A voxel the surface misses: not a boundary voxel by crossing; by its masked (missing)
  // neighbours it is one, with the nearest face's normal whatever the largest blend.
  g.origin = Vector3d(0.1, 0, -1.0);
  for (double blend : {0.0, 90.0}) {
    options.maxBlend = blend;
    options.layer = mf::BoundaryVoxelOptions::Layer::SurfaceCrossing;
    EXPECT_EQ(mf::surfaceBoundaryNormals(g, mask, s, options)[0].count, 0);
    options.layer = mf::BoundaryVoxelOptions::Layer::MaskedNeighbour;
    const mf::BoundaryNormals bn = mf::surfaceBoundaryNormals(g, mask, s, options)[0];
    ASSERT_EQ(bn.count, 1);
    EXPECT_NEAR(bn.n[0].x(), std::sin(pi / 12), 1e-12);
    EXPECT_NEAR(bn.n[0].z(), std::cos(pi / 12), 1e-12);
  }
}

TEST(BoundarySurface, ATetMeshsBoundaryIsItsSurfaceOrientedByItsTets)
{
  // kuhnCube(2): the unit cube's 8 cells, each in 6 tets. Its boundary: 6 faces x 4 squares x 2
  // triangles, every cube edge cut in 2 convex 90-degree feature edges, the 8 corners; triangle t
  // is boundary face t, oriented outward by its tet's far vertex.
  const mf::TetMesh mesh = mftest::kuhnCube(2);
  const mf::BoundarySurface surface = mf::meshBoundarySurface(mesh);
  const mf::FeatureEdges& f = surface.features();
  ASSERT_EQ(f.triangles.size(), mesh.boundaryFaces.size());
  EXPECT_EQ(f.triangles.size(), 48u);
  EXPECT_EQ(f.count(mf::FeatureKind::Convex), 24);
  EXPECT_EQ(f.count(mf::FeatureKind::Concave), 0);
  EXPECT_EQ(f.corners.size(), 8u);
  for (std::size_t t = 0; t < f.triangles.size(); ++t) {
    const mf::BoundaryFace& b = mesh.boundaryFaces[t];
    EXPECT_NEAR(f.faceNormals[t].dot(b.normal), 1, 1e-12) << "triangle " << t;
    EXPECT_LT(f.faceNormals[t].dot(mesh.vertex(b.tet, b.local) - mesh.points[b.vertices[0]]), 0);
  }
}

// An L profile whose corner is rounded: the face y = 0 for x in [0, 1 - r], a quarter cylinder of
// radius r about (1 - r, r, z) in `facets` flat pieces, the face x = 1 for y in [r, 1], extruded
// over z in [0, 1]; an open patch (its normals are lines, orientation does not matter).
std::vector<std::array<Vector3d, 3>> roundedL(double r, int facets)
{
  std::vector<Vector3d> profile{{0, 0, 0}};
  const double kPi = 3.14159265358979323846;
  for (int k = 0; k <= facets; ++k) {
    const double a = -kPi / 2 + (kPi / 2) * k / facets;
    profile.emplace_back(1 - r + r * std::cos(a), r + r * std::sin(a), 0);
  }
  profile.emplace_back(1, 1, 0);
  std::vector<std::array<Vector3d, 3>> tris;
  const Vector3d up(0, 0, 1);
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    tris.push_back({{profile[i], profile[i + 1], profile[i + 1] + up}});
    tris.push_back({{profile[i], profile[i + 1] + up, profile[i] + up}});
  }
  return tris;
}

TEST(BoundarySurface, RoundingsNarrowerThanTheWidthGetTheFrameOfTheirEdge)
{
  // A fillet of radius 0.1 in 8 facets of 11.25 degrees: no sharp feature, so a voxel box on it
  // has one normal. With roundingWidth 0.3 (more than the fillet's 0.14 chord each side of its
  // middle) a box about any point of the fillet holds both faces and the whole turn: the frame
  // best aligned with its normals is the axes' frame, the one the sharp corner would fix. Away
  // from the fillet (the box holds one face) and with the width 0, nothing.
  const double r = 0.1;
  const auto tris = roundedL(r, 8);
  for (double width : {0.0, 0.3}) {
    mf::FeatureEdgeOptions options;
    options.roundingWidth = width;
    const mf::BoundarySurface s(tris, options);
    EXPECT_TRUE(s.features().featureEdges.empty());
    EXPECT_EQ(s.featureOptions().roundingWidth, width);
    for (double a : {0.05, 0.3, 0.5, 0.7, 0.95}) { // along the quarter turn
      const double t = -3.14159265358979323846 / 2 * (1 - a);
      const Vector3d onFillet(1 - r + r * std::cos(t), r + r * std::sin(t), 0.5);
      const mf::BoundaryNormals bn = s.roundedNormals(onFillet);
      if (width == 0) {
        EXPECT_EQ(bn.count, 0);
        continue;
      }
      ASSERT_EQ(bn.count, 2) << a;
      Eigen::Matrix3d R;
      R << bn.n[0], bn.n[1], bn.n[2];
      double trace = 0;
      mf::nearestOctahedral(R, &trace); // tr(G^T R) = 3 exactly when R is an axis permutation
      EXPECT_NEAR(trace, 3, 1e-9) << a << "\n" << R;
      EXPECT_NEAR(std::abs(R.determinant()), 1, 1e-12);
    }
    // On the flat faces, farther than the width from the fillet: one face, no rounding.
    EXPECT_EQ(s.roundedNormals(Vector3d(0.3, 0, 0.5)).count, 0);
    EXPECT_EQ(s.roundedNormals(Vector3d(1, 0.7, 0.5)).count, 0);
  }
  // A width that holds only part of the turn: the box of side 0.12 about the fillet's middle holds
  // its middle 6 facets (normals 56 degrees apart: a rounding), the box of 0.04 its middle 2 (11
  // degrees: none).
  for (double width : {0.04, 0.12}) {
    mf::FeatureEdgeOptions options;
    options.roundingWidth = width;
    const mf::BoundarySurface s(tris, options);
    const double t = -3.14159265358979323846 / 4;
    EXPECT_EQ(s.roundedNormals(Vector3d(1 - r + r * std::cos(t), r + r * std::sin(t), 0.5)).count,
              width > 0.1 ? 2 : 0)
      << width;
  }
}

TEST(BoundarySurface, RoundingsBesideAChamferAndOnASmallBall)
{
  // roundedL(0.1, 1): one 45-degree chamfer facet from (0.9, 0) to (1, 0.1), its two edges
  // 135-degree features. The box of side 0.3 about (0.8, 0, 0.5) holds the face y = 0 (0.075 of
  // area) and a corner of the chamfer (0.021): 45 degrees of turn, and the fit is the face's
  // frame with the edge along an axis, the axes' frame (the chamfer's own frame is 22.5 degrees
  // from it, as the feature rule fixes the voxels on the edge).
  mf::FeatureEdgeOptions options;
  options.roundingWidth = 0.3;
  const mf::BoundarySurface chamfer(roundedL(0.1, 1), options);
  ASSERT_EQ(chamfer.features().featureEdges.size(), 2u);
  const mf::BoundaryNormals beside = chamfer.roundedNormals(Vector3d(0.8, 0, 0.5));
  ASSERT_EQ(beside.count, 2);
  Eigen::Matrix3d R;
  R << beside.n[0], beside.n[1], beside.n[2];
  double trace = 0;
  mf::nearestOctahedral(R, &trace);
  EXPECT_NEAR(trace, 3, 1e-9) << R;
  // A small ball (an octahedron subdivided three times onto radius 0.05) inside the box: its
  // normals turn by far more than the feature angle but cancel in band 4, so they fix no frame.
  std::vector<std::array<Vector3d, 3>> ball = octahedron(0.05);
  for (int level = 0; level < 3; ++level) {
    std::vector<std::array<Vector3d, 3>> finer;
    for (const auto& T : ball) {
      const Vector3d m[3] = {(0.05 * (T[0] + T[1]).normalized()),
                             (0.05 * (T[1] + T[2]).normalized()),
                             (0.05 * (T[2] + T[0]).normalized())};
      finer.push_back({{T[0], m[0], m[2]}});
      finer.push_back({{m[0], T[1], m[1]}});
      finer.push_back({{m[2], m[1], T[2]}});
      finer.push_back({{m[0], m[1], m[2]}});
    }
    ball = finer;
  }
  const mf::BoundarySurface small(ball, options);
  EXPECT_EQ(small.roundedNormals(Vector3d(0.05, 0, 0)).count, 0);
}

TEST(BoundarySurface, BoundaryOptionNamesAndLimits)
{
  using O = mf::BoundaryVoxelOptions;
  for (auto layer : {O::Layer::SurfaceCrossing, O::Layer::MaskedNeighbour}) {
    EXPECT_EQ(mf::layerFromName(mf::layerName(layer)), layer);
  }
  EXPECT_THROW(mf::layerFromName("diagonal"), mf::InputError);
  for (double bad : {-1.0, 90.5, std::nan("")}) {
    O o;
    o.maxBlend = bad;
    EXPECT_THROW(o.validate(), mf::InputError) << bad;
  }
  for (double bad : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    mf::FeatureEdgeOptions f;
    f.roundingWidth = bad;
    EXPECT_THROW(f.validate(), mf::InputError) << bad;
    EXPECT_THROW(mf::BoundarySurface(unitCube(), f), mf::InputError) << bad;
  }
}
} // namespace
