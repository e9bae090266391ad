// Tests of mfTetSingularities: singular edges of per-tet frame fields on tet meshes. A field with
// one straight singular line must give one curve of the line's valence (the same convention as
// the voxel loops: +azimuth/4 is valence 3), of about the line's length, between two boundary
// ends, whatever the metric part of the frames and the octahedral labelling of each tet; .perm
// matchings give the same edges as the matchings recomputed from the frames; the edges that hug
// the boundary are those the closed-form distance to a box finds.
#include "mfError.h"
#include "mfMedit.h"
#include "mfSingularGraph.h"
#include "mfSingularities.h"
#include "mfTestMeshes.h"
#include "mfTetSingularities.h"

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {
// The frame field of a straight singular line through c along d: the frame turns by
// sign * (azimuth around the line) / 4 about d, one frame axis along d (as in testSingularGraph).
Eigen::Matrix3d lineFrame(const Eigen::Vector3d& c,
                          const Eigen::Vector3d& direction,
                          double sign,
                          const Eigen::Vector3d& x)
{
  const Eigen::Vector3d d = direction.normalized();
  const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);
  const Eigen::Vector3d r = x - c;
  const double azimuth = std::atan2(r.dot(v), r.dot(u));
  const Eigen::Quaterniond base = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d);
  return (Eigen::AngleAxisd(sign * azimuth / 4, d) * base).toRotationMatrix();
}

Eigen::Vector3d centroid(const mf::TetMesh& mesh, int t)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int v = 0; v < 4; ++v)
    c += 0.25 * mesh.vertex(t, v);
  return c;
}

std::vector<Eigen::Matrix3d> lineFrames(const mf::TetMesh& mesh,
                                        const Eigen::Vector3d& c,
                                        const Eigen::Vector3d& d,
                                        double sign,
                                        const Eigen::Matrix3d& A = Eigen::Matrix3d::Identity())
{
  std::vector<Eigen::Matrix3d> frames;
  for (int t = 0; t < mesh.numberOfTets(); ++t)
    frames.push_back(A.inverse() * lineFrame(c, d, sign, centroid(mesh, t)));
  return frames;
}

mf::SingularGraph graphOf(const mf::TetMesh& mesh,
                          const std::vector<Eigen::Matrix3d>& F,
                          mf::TetSingularities* edges = nullptr)
{
  const mf::TetFrames frames = mf::decomposeFrames(mesh, F);
  const mf::TetSingularities s =
    mf::extractTetSingularities(mesh, frames, mf::matchTetFrames(mesh, frames));
  if (edges)
    *edges = s;
  return mf::buildSingularGraph(mf::tetSingularNetwork(mesh, frames, s));
}

mf::TetMesh meshFile(const std::string& name)
{
  mf::MeditMesh m = mf::readMedit(std::string(METRICFIELDS_DATA_DIR) + "/" + name);
  return mf::TetMesh::create(std::move(m.vertices), std::move(m.tetrahedra));
}

void expectOneLine(const mf::SingularGraph& g, mf::SingularityType type, double length, double tol)
{
  ASSERT_EQ(g.curves.size(), 1u);
  EXPECT_EQ(g.curves[0].type, type);
  EXPECT_NEAR(g.curves[0].length, length, tol * length);
  EXPECT_EQ(g.nodeCounts[static_cast<int>(mf::SingularNodeType::BoundaryEnd)], 2);
  EXPECT_EQ(g.nodeCounts[static_cast<int>(mf::SingularNodeType::Junction)], 0);
  EXPECT_EQ(g.nodeCounts[static_cast<int>(mf::SingularNodeType::InteriorEnd)], 0);
}
} // namespace

TEST(TetSingularities, VerticalLineHasTheVoxelValenceConvention)
{
  const mf::TetMesh mesh = mftest::kuhnCube(8);
  const Eigen::Vector3d c(0.53, 0.46, 0), z = Eigen::Vector3d::UnitZ();
  // Every edge on the line's chain is a quarter turn about z: its ring's frames turn by +90
  // (sign +1, valence 3) or -90 degrees. On the Kuhn mesh the chain is the z lattice line next to
  // the line (length 1) or a zigzag through the diagonals of its cubes.
  for (const double sign : {+1.0, -1.0}) {
    mf::TetSingularities edges;
    const mf::SingularGraph g = graphOf(mesh, lineFrames(mesh, c, z, sign), &edges);
    expectOneLine(
      g, sign > 0 ? mf::SingularityType::Valence3 : mf::SingularityType::Valence5, 1, 0.03);
    const int type =
      static_cast<int>(sign > 0 ? mf::SingularityType::Valence3 : mf::SingularityType::Valence5);
    // Per edge: the vertical edges carry the valence, the horizontal jogs of the zigzag are
    // quarter turns about z too, hence misaligned with their own direction (alignment 0).
    const int misaligned = static_cast<int>(mf::SingularityType::Misaligned);
    EXPECT_GE(edges.edgeCounts[type], 8);
    EXPECT_EQ(edges.edgeCounts[type] + edges.edgeCounts[misaligned],
              static_cast<int>(edges.edges.size()));
    for (const mf::TetSingularEdge& e : edges.edges) {
      EXPECT_EQ(mf::octahedralAngleDegrees(e.loop.element), 90);
      const Eigen::Vector3d d = mesh.points[e.points[1]] - mesh.points[e.points[0]];
      EXPECT_NEAR(std::abs(e.loop.alignment), std::abs(d.normalized().z()), 1e-9);
    }
    EXPECT_GE(g.curves[0].rawLength, 1.0 - 1e-12);
  }
}

TEST(TetSingularities, SlopedLinesOnAnUnstructuredMeshAreOneCurveOfTheirLength)
{
  // cubeS.mesh: 2,974 TetGen tets of the unit cube. Lines through the centre along (1, 1, 1)
  // (length sqrt 3 inside the cube) and (1, 2, 0) (sqrt 5 / 2). The raw chain of mesh edges
  // zigzags; the smoothed curve must be within 5 % of the line's length.
  const mf::TetMesh mesh = meshFile("cubeS.mesh");
  const Eigen::Vector3d c(0.5, 0.5, 0.5);
  const std::vector<std::pair<Eigen::Vector3d, double>> lines = {
    {Eigen::Vector3d(1, 1, 1), std::sqrt(3.0)}, {Eigen::Vector3d(1, 2, 0), std::sqrt(5.0) / 2}};
  for (const auto& [d, length] : lines)
    for (const double sign : {+1.0, -1.0}) {
      const mf::SingularGraph g = graphOf(mesh, lineFrames(mesh, c, d, sign));
      SCOPED_TRACE(testing::Message() << "direction " << d.transpose() << " sign " << sign);
      expectOneLine(
        g, sign > 0 ? mf::SingularityType::Valence3 : mf::SingularityType::Valence5, length, 0.05);
      EXPECT_GT(g.curves[0].rawLength, g.curves[0].length);
    }
}

TEST(TetSingularities, HuggingEdgesTouchTheBoundaryOrLieWithinTheirLengthOfIt)
{
  // On the unit cube the distance to the boundary is min(x, 1 - x, y, 1 - y, z, 1 - z): the
  // hugging edges of a line through the middle and of one along the bottom face, counted from
  // that closed form, must be those the kernel finds with its surface queries.
  const mf::TetMesh mesh = meshFile("cubeS.mesh");
  const auto boxDistance = [](const Eigen::Vector3d& x) {
    return std::min({x.x(), 1 - x.x(), x.y(), 1 - x.y(), x.z(), 1 - x.z()});
  };
  struct Line
  {
    Eigen::Vector3d c, d;
  };
  const Line lines[] = {{Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(1, 2, 0)},
                        {Eigen::Vector3d(0.5, 0.5, 0.04), Eigen::Vector3d(1, 2, 0)}};
  std::vector<double> shares;
  for (const Line& line : lines) {
    mf::TetSingularities edges;
    graphOf(mesh, lineFrames(mesh, line.c, line.d, 1.0), &edges);
    ASSERT_GT(edges.edges.size(), 5u);
    long long expected = 0;
    for (const mf::TetSingularEdge& e : edges.edges) {
      const Eigen::Vector3d a = mesh.points[e.points[0]], b = mesh.points[e.points[1]];
      const bool hugs =
        boxDistance(a) == 0 || boxDistance(b) == 0 || boxDistance(0.5 * (a + b)) < (b - a).norm();
      EXPECT_EQ(e.hugsBoundary, hugs) << "edge " << e.points[0] << " " << e.points[1];
      expected += hugs ? 1 : 0;
    }
    EXPECT_EQ(edges.huggingEdges, expected);
    shares.push_back(double(edges.huggingEdges) / double(edges.edges.size()));
  }
  // Through the middle only the ends hug; along the bottom face nearly every edge does.
  EXPECT_LT(shares[0], 0.3);
  EXPECT_GT(shares[1], 0.9);
}

TEST(TetSingularities, MetricAndLabellingOfTheFramesDoNotChangeTheEdges)
{
  const mf::TetMesh mesh = mftest::kuhnCube(6);
  const Eigen::Vector3d c(0.53, 0.46, 0), z = Eigen::Vector3d::UnitZ();
  mf::TetSingularities reference;
  graphOf(mesh, lineFrames(mesh, c, z, 1), &reference);
  ASSERT_GT(reference.edges.size(), 5u);

  // F = A^-1 R: the polar decomposition gives back A and R.
  const Eigen::Matrix3d A = Eigen::Vector3d(2, 1, 0.5).asDiagonal();
  std::vector<Eigen::Matrix3d> F = lineFrames(mesh, c, z, 1, A);
  // Each tet's frame relabelled by a random element of the octahedral group and its vector
  // signs flipped (a left-handed triple for odd flips): the same cross.
  std::mt19937 rng(7);
  for (Eigen::Matrix3d& f : F) {
    f = f * mf::octahedralElement(static_cast<int>(rng() % 24));
    if (rng() % 2)
      f.col(1) = -f.col(1);
  }
  const mf::TetFrames frames = mf::decomposeFrames(mesh, F);
  for (int t = 0; t < mesh.numberOfTets(); ++t)
    EXPECT_LT((frames.metric[t] - A).norm(), 1e-12) << t;
  mf::TetSingularities edges;
  const mf::SingularGraph g = graphOf(mesh, F, &edges);
  ASSERT_EQ(edges.edges.size(), reference.edges.size());
  for (std::size_t e = 0; e < edges.edges.size(); ++e) {
    EXPECT_EQ(edges.edges[e].points, reference.edges[e].points);
    EXPECT_EQ(edges.edges[e].loop.type, reference.edges[e].loop.type);
  }
  expectOneLine(g, mf::SingularityType::Valence3, 1, 0.03);
  EXPECT_EQ(edges.loopsTested, reference.loopsTested);
}

TEST(TetSingularities, ListedMatchingsGiveTheSameEdgesAsRecomputedOnes)
{
  const mf::TetMesh mesh = meshFile("cubeS.mesh");
  std::vector<Eigen::Matrix3d> F =
    lineFrames(mesh, Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(1, 1, 1), 1);
  std::mt19937 rng(3);
  for (Eigen::Matrix3d& f : F)
    f = f * mf::octahedralElement(static_cast<int>(rng() % 24));
  const mf::TetFrames frames = mf::decomposeFrames(mesh, F);
  double residual = 1;
  const mf::TetFaceMatchings recomputed = mf::matchTetFrames(mesh, frames, &residual);
  EXPECT_LT(residual, M_PI / 4); // every face's matching is well defined...
  EXPECT_GT(residual, 0.1);      // ...and the field turns across faces near the line
  // The .perm rows: faces a < b whose matching is not the identity, row i of G_ab.
  std::vector<mf::FaceMatching> rows;
  for (int a = 0; a < mesh.numberOfTets(); ++a)
    for (int k = 0; k < 4; ++k) {
      const int b = mesh.neighbors[a][k];
      if (b > a && recomputed[a][k] != 0)
        rows.push_back({a, b, mf::signedAxes(mf::octahedralElement(recomputed[a][k]).transpose())});
    }
  ASSERT_GT(rows.size(), 100u);
  EXPECT_EQ(mf::tetMatchingsFromList(mesh, rows), recomputed);
  // A row may name the face from the other side: (b, a) with the rows of G_ba = G_ab^T.
  const int a = rows[0].tetA, b = rows[0].tetB;
  int k = 0;
  while (mesh.neighbors[a][k] != b)
    ++k;
  rows[0] = {b, a, mf::signedAxes(mf::octahedralElement(recomputed[a][k]))};
  EXPECT_EQ(mf::tetMatchingsFromList(mesh, rows), recomputed);
}

TEST(TetSingularities, ConstantFieldOnARotatedMeshHasNoSingularEdge)
{
  // The Kuhn cube rotated: a constant field (in the rotated frame) is regular everywhere.
  mf::TetMesh cube = mftest::kuhnCube(4);
  const Eigen::Matrix3d Q =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 3).normalized()).toRotationMatrix();
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& p : cube.points)
    points.push_back(Q * p);
  const mf::TetMesh mesh = mf::TetMesh::create(points, cube.tets);
  const std::vector<Eigen::Matrix3d> F(static_cast<std::size_t>(mesh.numberOfTets()), Q);
  mf::TetSingularities edges;
  const mf::SingularGraph g = graphOf(mesh, F, &edges);
  EXPECT_TRUE(edges.edges.empty());
  EXPECT_TRUE(g.curves.empty());
  EXPECT_TRUE(g.nodes.empty());
  // Every interior edge is tested: E - E_b with V - E + F - T = 1 (a ball), F = (4 T + F_b) / 2
  // and E_b = 3 F_b / 2 (the boundary is a closed triangulated surface).
  const long long V = mesh.numberOfPoints(), T = mesh.numberOfTets();
  const long long Fb = static_cast<long long>(mesh.boundaryFaces.size());
  const long long E = V + (4 * T + Fb) / 2 - T - 1;
  EXPECT_EQ(edges.loopsTested, E - 3 * Fb / 2);
}

TEST(TetSingularities, BadInput)
{
  const mf::TetMesh mesh = mftest::kuhnCube(1);
  const std::vector<Eigen::Matrix3d> ok(6, Eigen::Matrix3d::Identity());
  EXPECT_THROW(mf::decomposeFrames(mesh, std::vector<Eigen::Matrix3d>(5)), mf::InputError);
  std::vector<Eigen::Matrix3d> flat = ok;
  flat[2].col(2) = flat[2].col(0);
  EXPECT_THROW(mf::decomposeFrames(mesh, flat), mf::InputError);
  std::vector<Eigen::Matrix3d> nan = ok;
  nan[1](0, 0) = std::nan("");
  EXPECT_THROW(mf::decomposeFrames(mesh, nan), mf::InputError);
  int b = -1, apart = -1; // a neighbour of tet 0 and a tet that shares no face with it
  for (int t = 1; t < mesh.numberOfTets(); ++t) {
    const bool adjacent = std::count(mesh.neighbors[0].begin(), mesh.neighbors[0].end(), t) > 0;
    (adjacent ? b : apart) = t;
  }
  ASSERT_GE(b, 0);
  ASSERT_GE(apart, 0);
  EXPECT_THROW(mf::tetMatchingsFromList(mesh, {{0, apart, {{1, 2, 3}}}}), mf::InputError);
  EXPECT_THROW(mf::tetMatchingsFromList(mesh, {{0, 9, {{1, 2, 3}}}}), mf::InputError);
  EXPECT_THROW(mf::tetMatchingsFromList(mesh, {{0, b, {{1, 2, -3}}}}), mf::InputError);
  EXPECT_THROW(mf::tetMatchingsFromList(mesh, {{0, b, {{1, 1, 3}}}}), mf::InputError);
  EXPECT_THROW(mf::tetMatchingsFromList(mesh, {{0, b, {{2, 1, -3}}}, {b, 0, {{1, 2, 3}}}}),
               mf::InputError);
  const mf::TetFrames frames = mf::decomposeFrames(mesh, ok);
  mf::TetFaceMatchings bad = mf::matchTetFrames(mesh, frames);
  for (int k = 0; k < 4; ++k)
    if (mesh.neighbors[0][k] >= 0)
      bad[0][k] = 24;
  EXPECT_THROW(mf::extractTetSingularities(mesh, frames, bad), mf::InputError);
}
