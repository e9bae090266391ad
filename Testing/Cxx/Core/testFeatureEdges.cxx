// Tests of mfFeatureEdges against closed forms: a subdivided box (12 convex feature lines, 8
// corners), an L-shaped prism (one concave edge), a sphere (no feature), a cylinder (two circular
// convex edges of dihedral 90), a 120-degree wedge decided by the feature angle, a chamfer at
// exactly the feature angle (one line, its corners fixed by it); independence of the triangle order
// and orientation, inside points, and the refusal of bad surfaces.
#include "mfError.h"
#include "mfFeatureEdges.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace {
using Eigen::Vector3d;
using Soup = std::vector<std::array<Vector3d, 3>>;
constexpr double kPi = 3.14159265358979323846;

// Quad (a, b, c, d) as two triangles.
void quad(Soup& s, const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d)
{
  s.push_back({{a, b, c}});
  s.push_back({{a, c, d}});
}

// The box [0, size] split into n x n quads per face.
Soup box(int n, const Vector3d& size)
{
  Soup s;
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto P = [&](int u, int v) {
            Vector3d p = Vector3d::Zero();
            p[a] = side * size[a];
            p[b] = size[b] * u / n;
            p[c] = size[c] * v / n;
            return p;
          };
          quad(s, P(i, j), P(i + 1, j), P(i + 1, j + 1), P(i, j + 1));
        }
    }
  return s;
}

// A prism of height h over a closed polygon in the xy plane (counter-clockwise), its caps fanned
// from vertex 0 (convex polygons) or given as triangles.
Soup prism(const std::vector<Vector3d>& poly, const std::vector<std::array<int, 3>>& cap, double h)
{
  Soup s;
  const std::size_t n = poly.size();
  const Vector3d up(0, 0, h);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3d& a = poly[i];
    const Vector3d& b = poly[(i + 1) % n];
    quad(s, a, b, b + up, a + up);
  }
  for (const auto& t : cap) {
    s.push_back({{poly[t[0]], poly[t[2]], poly[t[1]]}});
    s.push_back({{poly[t[0]] + up, poly[t[1]] + up, poly[t[2]] + up}});
  }
  return s;
}

void expectCounts(const mf::FeatureEdges& f, int convex, int concave, int corners)
{
  EXPECT_EQ(f.count(mf::FeatureKind::Convex), convex);
  EXPECT_EQ(f.count(mf::FeatureKind::Concave), concave);
  EXPECT_EQ(f.count(mf::FeatureKind::Knife), 0);
  EXPECT_EQ(f.count(mf::FeatureKind::Irregular), 0);
  EXPECT_EQ(static_cast<int>(f.corners.size()), corners);
  EXPECT_EQ(static_cast<int>(f.featureEdges.size()), convex + concave);
}

TEST(FeatureEdges, BoxHasTwelveConvexLinesAndEightCorners)
{
  for (int n : {1, 3}) {
    const mf::FeatureEdges f = mf::classifyFeatureEdges(box(n, Vector3d(1, 0.5, 0.25)));
    expectCounts(f, 12 * n, 0, 8);
    for (int e : f.featureEdges) {
      EXPECT_NEAR(f.edges[e].dihedral, 90, 1e-12);
      // Both faces' normals are axes.
      for (int t : f.edges[e].faces)
        EXPECT_NEAR(f.faceNormals[t].cwiseAbs().maxCoeff(), 1, 1e-15);
    }
    // Outward normals: the face at x = 0 points to -x.
    for (std::size_t t = 0; t < f.triangles.size(); ++t) {
      const Vector3d c =
        (f.points[f.triangles[t][0]] + f.points[f.triangles[t][1]] + f.points[f.triangles[t][2]]) /
        3;
      if (c.x() == 0) {
        EXPECT_EQ(f.faceNormals[t], Vector3d(-1, 0, 0));
      }
    }
    // Every corner of the box is a corner, fixed by an edge through it.
    for (std::size_t k = 0; k < f.corners.size(); ++k) {
      const Vector3d& p = f.points[f.corners[k]];
      EXPECT_TRUE((p.x() == 0 || p.x() == 1) && (p.y() == 0 || p.y() == 0.5) &&
                  (p.z() == 0 || p.z() == 0.25));
      const auto& v = f.edges[f.cornerEdges[k]].vertices;
      EXPECT_TRUE(v[0] == f.corners[k] || v[1] == f.corners[k]);
    }
    // The lookups: every point, edge and corner found by its own ids, nothing else found.
    for (std::size_t v = 0; v < f.points.size(); ++v) {
      EXPECT_EQ(f.pointId(f.points[v]), static_cast<int>(v));
      const auto it = std::find(f.corners.begin(), f.corners.end(), static_cast<int>(v));
      EXPECT_EQ(f.cornerIndex(static_cast<int>(v)),
                it == f.corners.end() ? -1 : static_cast<int>(it - f.corners.begin()));
    }
    EXPECT_EQ(f.pointId(Vector3d(0.5, 0.25, 0.125)), -1);
    for (std::size_t e = 0; e < f.edges.size(); ++e) {
      const auto& v = f.edges[e].vertices;
      EXPECT_EQ(f.edgeId(v[0], v[1]), static_cast<int>(e));
      EXPECT_EQ(f.edgeId(v[1], v[0]), static_cast<int>(e));
    }
    EXPECT_EQ(f.edgeId(f.corners[0], f.corners[0]), -1);
    const int flat = static_cast<int>(f.edges.size()) - 12 * n;
    EXPECT_EQ(f.count(mf::FeatureKind::Smooth), flat);
    // Euler: V - E + F = 2.
    EXPECT_EQ(static_cast<int>(f.points.size() - f.edges.size() + f.triangles.size()), 2);
  }
}

TEST(FeatureEdges, LShapedPrismHasOneConcaveEdge)
{
  // L profile: (0,0) (2,0) (2,1) (1,1) (1,2) (0,2); the reflex vertex is (1,1).
  const std::vector<Vector3d> poly{
    {0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  const std::vector<std::array<int, 3>> cap{{{0, 1, 2}}, {{0, 2, 3}}, {{0, 3, 4}}, {{0, 4, 5}}};
  const mf::FeatureEdges f = mf::classifyFeatureEdges(prism(poly, cap, 0.5));
  // 5 convex vertical edges, 12 cap edges, 1 concave vertical edge; 12 corners.
  expectCounts(f, 17, 1, 12);
  for (const auto& e : f.edges) {
    if (e.kind != mf::FeatureKind::Concave)
      continue;
    EXPECT_NEAR(e.dihedral, 270, 1e-12);
    EXPECT_EQ(f.points[e.vertices[0]].head<2>(), Eigen::Vector2d(1, 1));
    EXPECT_EQ(f.points[e.vertices[1]].head<2>(), Eigen::Vector2d(1, 1));
  }
}

TEST(FeatureEdges, SphereHasNoFeature)
{
  // Octahedron subdivided 4 times and pushed to the unit sphere (the largest normal angle
  // between neighbours is far below 45 degrees).
  Soup s;
  const Vector3d ax[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int i : {0, 1})
    for (int j : {2, 3})
      for (int k : {4, 5})
        s.push_back({{ax[i], ax[j], ax[k]}});
  for (int level = 0; level < 4; ++level) {
    Soup next;
    for (const auto& t : s) {
      const Vector3d a = (t[0] + t[1]).normalized(), b = (t[1] + t[2]).normalized(),
                     c = (t[2] + t[0]).normalized();
      next.push_back({{t[0], a, c}});
      next.push_back({{a, t[1], b}});
      next.push_back({{c, b, t[2]}});
      next.push_back({{a, b, c}});
    }
    s = next;
  }
  const mf::FeatureEdges f = mf::classifyFeatureEdges(s);
  expectCounts(f, 0, 0, 0);
  EXPECT_EQ(f.triangles.size(), 8u * 256u);
  for (const auto& e : f.edges)
    EXPECT_GT(e.dihedral, 150); // convex everywhere
}

TEST(FeatureEdges, CylinderHasTwoCircularConvexEdges)
{
  const int n = 48;
  std::vector<Vector3d> circle;
  std::vector<std::array<int, 3>> cap;
  for (int i = 0; i < n; ++i)
    circle.emplace_back(std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n), 0);
  for (int i = 1; i + 1 < n; ++i)
    cap.push_back({{0, i, i + 1}});
  const mf::FeatureEdges f = mf::classifyFeatureEdges(prism(circle, cap, 2));
  expectCounts(f, 2 * n, 0, 0);
  for (int e : f.featureEdges) {
    EXPECT_NEAR(f.edges[e].dihedral, 90, 1e-9);
    EXPECT_EQ(f.points[f.edges[e].vertices[0]].z(), f.points[f.edges[e].vertices[1]].z());
  }
  // The side edges turn by 360 / n degrees.
  for (const auto& e : f.edges) {
    if (e.kind == mf::FeatureKind::Smooth && e.dihedral != 180) {
      EXPECT_NEAR(e.dihedral, 180 - 360.0 / n, 1e-9);
    }
  }
}

TEST(FeatureEdges, InBetweenDihedralFollowsTheFeatureAngle)
{
  // A triangular prism whose profile has a 120-degree vertex at (0, 0) and two 30-degree ones
  // (knife edges: their normals are 150 degrees apart).
  const std::vector<std::array<int, 3>> cap{{{0, 1, 2}}};
  const std::vector<Vector3d> wide{{0, 0, 0}, {1, 0, 0}, {-0.5, std::sqrt(0.75), 0}};
  for (double angle : {45.0, 70.0}) {
    mf::FeatureEdgeOptions opt;
    opt.featureAngle = angle;
    const mf::FeatureEdges f = mf::classifyFeatureEdges(prism(wide, cap, 1), opt);
    int at120 = 0, at30 = 0;
    for (const auto& e : f.edges) {
      if (std::abs(e.dihedral - 120) < 1e-9) {
        ++at120;
        EXPECT_EQ(e.kind, angle < 60 ? mf::FeatureKind::Convex : mf::FeatureKind::Smooth);
      }
      if (std::abs(e.dihedral - 30) < 1e-9) {
        ++at30;
        EXPECT_EQ(e.kind, mf::FeatureKind::Knife);
      }
    }
    EXPECT_EQ(at120, 1);
    EXPECT_EQ(at30, 2);
    EXPECT_EQ(f.corners.size(), angle < 60 ? 2u : 0u);
  }
}

// A prism over a convex polygon (caps fanned from its mean point) whose sides are split into
// `columns` x `layers` quads, so that every vertical edge is a chain of short edges and the side
// faces hold points rounded off their planes (as a mesher's are).
Soup layeredPrism(const std::vector<Vector3d>& poly, double h, int columns, int layers)
{
  Soup s;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3d& a = poly[i];
    const Vector3d& b = poly[(i + 1) % n];
    auto P = [&](int c, int k) {
      const Vector3d base = c == columns ? b : c == 0 ? a : Vector3d(a + (b - a) * c / columns);
      return Vector3d(base.x(), base.y(), k == layers ? h : h * k / layers); // top exactly at h
    };
    for (int c = 0; c < columns; ++c)
      for (int k = 0; k < layers; ++k)
        quad(s, P(c, k), P(c + 1, k), P(c + 1, k + 1), P(c, k + 1));
  }
  // The caps fanned from the polygon's mean point, their edges split as the sides' are.
  const Vector3d up(0, 0, h);
  std::vector<Vector3d> ring;
  Vector3d centre = Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    centre += poly[i] / static_cast<double>(n);
    for (int c = 0; c < columns; ++c)
      ring.push_back(c == 0 ? poly[i] : poly[i] + (poly[(i + 1) % n] - poly[i]) * c / columns);
  }
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vector3d& a = ring[i];
    const Vector3d& b = ring[(i + 1) % ring.size()];
    s.push_back({{centre, b, a}});
    s.push_back({{centre + up, a + up, b + up}});
  }
  return s;
}

TEST(FeatureEdges, ChamferAtTheFeatureAngleIsOneFeatureLineWithItsOwnCorners)
{
  // A unit square prism with one vertical edge chamfered at 45 degrees: two side edges of
  // dihedral 135, exactly the default feature angle's bound, which counts as a feature. The side
  // faces' points rounded off their planes put 6 of the 18 short edges of the chamfer lines
  // 1e-14 degrees on the smooth side; the lines must not break into pieces.
  const std::vector<Vector3d> poly{{0, 0, 0}, {1, 0, 0}, {1, 0.3, 0}, {0.3, 1, 0}, {0, 1, 0}};
  const mf::FeatureEdges f = mf::classifyFeatureEdges(layeredPrism(poly, 0.9, 3, 9));
  int chamfer = 0;
  for (const auto& e : f.edges) {
    const Vector3d& a = f.points[e.vertices[0]];
    const Vector3d& b = f.points[e.vertices[1]];
    if (a.head<2>() != b.head<2>() || !(a.x() == 0.3 || a.y() == 0.3))
      continue;
    ++chamfer;
    EXPECT_NEAR(e.dihedral, 135, 1e-9);
    EXPECT_EQ(e.kind, mf::FeatureKind::Convex) << "at z = " << a.z() << " .. " << b.z();
  }
  EXPECT_EQ(chamfer, 18);
  // Every vertical edge and cap edge is a feature (5 x 9 and 2 x 5 x 3); 10 corners.
  expectCounts(f, 5 * 9 + 2 * 5 * 3, 0, 10);
  // Where a chamfer line meets a cap, the corner takes the chamfer's frame: it has the cap's
  // normal as an axis and is 22.5 degrees off both side faces, where the cap edges' frames are 45
  // degrees off one of them.
  int chamferCorners = 0;
  for (std::size_t k = 0; k < f.corners.size(); ++k) {
    const Vector3d& p = f.points[f.corners[k]];
    const mf::SurfaceEdge& e = f.edges[f.cornerEdges[k]];
    if (!(p.x() == 0.3 || p.y() == 0.3))
      continue;
    ++chamferCorners;
    EXPECT_NEAR(e.dihedral, 135, 1e-9) << "corner " << p.transpose();
    const auto pair = mf::orthonormalPair(f.faceNormals[e.faces[0]], f.faceNormals[e.faces[1]]);
    EXPECT_NEAR(std::abs(pair[0].cross(pair[1]).z()), 1, 1e-12);
    EXPECT_NEAR(std::acos(std::abs(pair[0].dot(f.faceNormals[e.faces[0]]))), kPi / 8, 1e-12);
  }
  EXPECT_EQ(chamferCorners, 4);
  // The same corners and corner edges with the triangles in reverse order, every other one flipped
  // (their normals then come from other vertex orders).
  Soup shuffled = layeredPrism(poly, 0.9, 3, 9);
  std::reverse(shuffled.begin(), shuffled.end());
  for (std::size_t t = 0; t < shuffled.size(); t += 2)
    std::swap(shuffled[t][1], shuffled[t][2]);
  const mf::FeatureEdges g = mf::classifyFeatureEdges(shuffled);
  EXPECT_EQ(g.corners, f.corners);
  EXPECT_EQ(g.cornerEdges, f.cornerEdges);
  EXPECT_EQ(g.featureEdges, f.featureEdges);
}

TEST(FeatureEdges, IndependentOfTriangleOrderAndOrientation)
{
  const Soup s = box(2, Vector3d(1, 1, 1));
  Soup shuffled = s;
  std::reverse(shuffled.begin(), shuffled.end());
  for (std::size_t t = 0; t < shuffled.size(); t += 3)
    std::swap(shuffled[t][1], shuffled[t][2]);
  const mf::FeatureEdges a = mf::classifyFeatureEdges(s), b = mf::classifyFeatureEdges(shuffled);
  ASSERT_EQ(a.edges.size(), b.edges.size());
  EXPECT_EQ(a.points, b.points);
  for (std::size_t e = 0; e < a.edges.size(); ++e) {
    EXPECT_EQ(a.edges[e].vertices, b.edges[e].vertices);
    EXPECT_EQ(a.edges[e].kind, b.edges[e].kind);
    EXPECT_EQ(a.edges[e].dihedral, b.edges[e].dihedral);
  }
  EXPECT_EQ(a.corners, b.corners);
  // Inside points (the box centre) give the same classification, and the opposite side (a point
  // outside for every face) reads the box as a cavity: every edge concave.
  const mf::FeatureEdges in = mf::classifyFeatureEdges(
    shuffled, {}, std::vector<Vector3d>(s.size(), Vector3d(0.5, 0.5, 0.5)));
  EXPECT_EQ(in.count(mf::FeatureKind::Convex), 24);
  Soup cavity;
  std::vector<Vector3d> outside;
  for (const auto& t : s) {
    cavity.push_back(t);
    const Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
    const Vector3d mid = (t[0] + t[1] + t[2]) / 3;
    outside.push_back(mid + (n.dot(mid - Vector3d(0.5, 0.5, 0.5)) > 0 ? 1.0 : -1.0) * n);
  }
  const mf::FeatureEdges hollow = mf::classifyFeatureEdges(cavity, {}, outside);
  EXPECT_EQ(hollow.count(mf::FeatureKind::Concave), 24);
  for (int e : hollow.featureEdges)
    EXPECT_NEAR(hollow.edges[e].dihedral, 270, 1e-12);
}

TEST(FeatureEdges, OrthonormalPairIsSymmetric)
{
  const Vector3d a = Vector3d(1, 0, 0), b = Vector3d(std::cos(1.0), std::sin(1.0), 0);
  const auto p = mf::orthonormalPair(a, b);
  EXPECT_NEAR(p[0].norm(), 1, 1e-15);
  EXPECT_NEAR(p[1].norm(), 1, 1e-15);
  EXPECT_NEAR(p[0].dot(p[1]), 0, 1e-15);
  // Each is turned by (90 - 57.3) / 2 degrees away from the other's input.
  const double off = (kPi / 2 - 1.0) / 2;
  EXPECT_NEAR(std::acos(p[0].dot(a)), off, 1e-12);
  EXPECT_NEAR(std::acos(p[1].dot(b)), off, 1e-12);
  // The frame they fix: a rotation whose first columns are the pair.
  const Eigen::Matrix3d R = mf::orthonormalFrame(a, b);
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-15);
  EXPECT_NEAR(R.determinant(), 1, 1e-15);
  EXPECT_EQ(Vector3d(R.col(0)), p[0]);
  EXPECT_EQ(Vector3d(R.col(1)), p[1]);
  const auto q = mf::orthonormalPair(Vector3d::UnitY(), Vector3d::UnitZ());
  EXPECT_NEAR((q[0] - Vector3d::UnitY()).norm(), 0, 1e-15);
  EXPECT_NEAR((q[1] - Vector3d::UnitZ()).norm(), 0, 1e-15);
}

TEST(FeatureEdges, BadSurfacesAreRefused)
{
  Soup s = box(1, Vector3d(1, 1, 1));
  mf::FeatureEdgeOptions opt;
  opt.featureAngle = 90;
  EXPECT_THROW(mf::classifyFeatureEdges(s, opt), mf::InputError);
  EXPECT_THROW(mf::classifyFeatureEdges(s, {}, {Vector3d::Zero()}), mf::InputError);
  Soup flat = s;
  flat[3][2] = flat[3][1];
  EXPECT_THROW(mf::classifyFeatureEdges(flat), mf::InputError);
  Soup nan = s;
  nan[0][0].x() = std::nan("");
  EXPECT_THROW(mf::classifyFeatureEdges(nan), mf::InputError);
  // An open box: the rim edges have one face each.
  Soup open(s.begin() + 2, s.end());
  const mf::FeatureEdges f = mf::classifyFeatureEdges(open);
  EXPECT_EQ(f.count(mf::FeatureKind::Irregular), 4);
}
} // namespace
