// Tests of mfSingularGraph: synthetic fields with one straight singular line in a direction that
// is not a grid axis, (1, 1, 1) and (1, 2, 0), must give one curve of the right valence (the
// staircase's jog edges must not change its type), two boundary ends, no interior end, and a
// geometric length within 2 % of the line's; plus junctions, masks, closed loops and bad input.
#include "mfError.h"
#include "mfSingularGraph.h"
#include "mfSingularities.h"

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace {
constexpr double kPi = 3.14159265358979323846;
using mf::SingularityType;

mf::VoxelGrid cubeGrid(int n, double h)
{
  mf::VoxelGrid g;
  g.dims = {n, n, n};
  g.spacing = Eigen::Vector3d::Constant(h);
  g.origin = Eigen::Vector3d::Zero();
  return g;
}

// The frame field of a straight singular line through c along d: the frame turns by
// sign * (azimuth around the line) / 4 about d, one frame axis along d. sign +1: valence 3.
struct LineField
{
  Eigen::Vector3d c, d, u, v;
  Eigen::Quaterniond base;
  double sign;

  LineField(const Eigen::Vector3d& centre, const Eigen::Vector3d& direction, double s)
    : c(centre), d(direction.normalized()), sign(s)
  {
    u = d.unitOrthogonal();
    v = d.cross(u);
    base = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d);
  }
  Eigen::Quaterniond operator()(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d r = p - c;
    const double azimuth = std::atan2(r.dot(v), r.dot(u));
    return Eigen::Quaterniond(Eigen::AngleAxisd(sign * azimuth / 4, d)) * base;
  }
  // Length of the line inside the domain the voxels cover (each voxel a cell around its centre):
  // the dual edges reach half a voxel beyond the outermost centres along their own axis.
  double lengthInside(const mf::VoxelGrid& g) const
  {
    double t0 = -1e300, t1 = 1e300;
    for (int a = 0; a < 3; ++a) {
      const double lo = g.origin[a] - 0.5 * g.spacing[a];
      const double hi = lo + g.dims[a] * g.spacing[a];
      if (std::abs(d[a]) < 1e-15)
        continue;
      double ta = (lo - c[a]) / d[a], tb = (hi - c[a]) / d[a];
      if (ta > tb)
        std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return t1 - t0;
  }
};

template<class Field>
std::vector<Eigen::Quaterniond> sample(const mf::VoxelGrid& g, const Field& f)
{
  std::vector<Eigen::Quaterniond> R(static_cast<std::size_t>(g.voxelCount()));
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        R[static_cast<std::size_t>(g.index(i, j, k))] = f(g.centre(i, j, k));
  return R;
}

mf::SingularGraph graphOf(const mf::VoxelGrid& g,
                          const std::vector<Eigen::Quaterniond>& R,
                          const std::vector<unsigned char>& mask = {})
{
  const mf::SingularityGraph edges = mf::extractSingularities(g, R, mask, {});
  return mf::buildSingularGraph(edges, g, R, mask, mf::SingularityOptions());
}

void expectOneStraightCurve(const Eigen::Vector3d& direction, const Eigen::Vector3d& centre)
{
  const mf::VoxelGrid g = cubeGrid(32, 1.0 / 32);
  for (double sign : {+1.0, -1.0}) {
    const LineField field(centre, direction, sign);
    const auto R = sample(g, field);
    const mf::SingularityGraph edges = mf::extractSingularities(g, R, {}, {});
    const mf::SingularGraph graph =
      mf::buildSingularGraph(edges, g, R, {}, mf::SingularityOptions());
    ASSERT_EQ(graph.curves.size(), 1u) << direction.transpose();
    const mf::SingularGraphCurve& curve = graph.curves[0];
    EXPECT_EQ(curve.type, sign > 0 ? SingularityType::Valence3 : SingularityType::Valence5);
    EXPECT_GT(std::abs(curve.alignment), 0.9);
    EXPECT_FALSE(curve.closed);
    EXPECT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::BoundaryEnd], 2);
    EXPECT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::InteriorEnd], 0);
    EXPECT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::Junction], 0);
    const double truth = field.lengthInside(g);
    EXPECT_NEAR(curve.length / truth, 1.0, 0.02) << "raw " << curve.rawLength / truth;
    // The staircase is longer than the line by up to the L1 / L2 ratio of the direction.
    EXPECT_GT(curve.rawLength, 1.2 * truth);
    // Every smoothed point stays within one voxel of its raw corner and near the line.
    for (std::size_t i = 0; i < curve.points.size(); ++i) {
      const Eigen::Vector3d offset =
        curve.smoothed[i] - edges.points[static_cast<std::size_t>(curve.points[i])];
      EXPECT_LE(offset.cwiseAbs().maxCoeff(), g.spacing.x() * (1 + 1e-12)) << "point " << i;
      const Eigen::Vector3d r = curve.smoothed[i] - field.c;
      const double distance = (r - r.dot(field.d) * field.d).norm();
      EXPECT_LT(distance, 1.0 * g.spacing.x()) << "point " << i;
    }
  }
}
// Singular edges written by hand on an n^3 grid of unit voxels with identity frames.
struct HandMadeEdges
{
  mf::VoxelGrid grid;
  std::vector<Eigen::Quaterniond> rotations;
  mf::SingularityGraph edges;

  explicit HandMadeEdges(int n)
    : grid(cubeGrid(n, 1)),
      rotations(static_cast<std::size_t>(n) * n * n, Eigen::Quaterniond::Identity())
  {
  }
  int corner(int i, int j, int k)
  {
    edges.points.push_back(grid.corner(i, j, k));
    return static_cast<int>(edges.points.size()) - 1;
  }
  // The dual edge along `axis` from corner lo (point p0) to lo + e_axis (point p1).
  void edge(int axis, std::array<int, 3> lo, int p0, int p1, int element)
  {
    mf::SingularEdge e;
    e.axis = axis;
    e.voxel = lo;
    e.voxel[(axis + 1) % 3] -= 1;
    e.voxel[(axis + 2) % 3] -= 1;
    e.points = {p0, p1};
    e.loop.element = element;
    e.length = 1;
    edges.edges.push_back(e);
  }
  mf::SingularGraph graph(const mf::SingularGraphOptions& options = {}) const
  {
    return mf::buildSingularGraph(edges, grid, rotations, {}, mf::SingularityOptions(), options);
  }
};

// G_loop = R_axis(-90 degrees): valence 3 for the loop normal +axis.
int quarterTurn(const Eigen::Vector3d& axis)
{
  return mf::nearestOctahedral(Eigen::AngleAxisd(-kPi / 2, axis).toRotationMatrix());
}
} // namespace

TEST(SingularGraph, DiagonalLineIsOneValenceCurveOfTheTrueLength)
{
  expectOneStraightCurve(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0.49, 0.5, 0.51));
}

TEST(SingularGraph, LineAlong120IsOneValenceCurveOfTheTrueLength)
{
  expectOneStraightCurve(Eigen::Vector3d(1, 2, 0), Eigen::Vector3d(0.5, 0.49, 0.52));
}

TEST(SingularGraph, AxisLineHasExactLength)
{
  // A line along z between voxel corners: the staircase is straight, nothing to smooth.
  const mf::VoxelGrid g = cubeGrid(8, 1);
  const LineField field(Eigen::Vector3d(3.5, 3.5, 0), Eigen::Vector3d(0, 0, 1), 1);
  const mf::SingularGraph graph = graphOf(g, sample(g, field));
  ASSERT_EQ(graph.curves.size(), 1u);
  EXPECT_EQ(graph.curves[0].type, SingularityType::Valence3);
  EXPECT_NEAR(graph.curves[0].length, 8, 1e-12);
  EXPECT_NEAR(graph.curves[0].rawLength, 8, 1e-12);
  EXPECT_NEAR(graph.curves[0].alignment, -1, 1e-12);
  for (const Eigen::Vector3d& p : graph.curves[0].smoothed) {
    EXPECT_NEAR(p.x(), 3.5, 1e-12);
    EXPECT_NEAR(p.y(), 3.5, 1e-12);
  }
}

TEST(SingularGraph, MaskedHoleGivesBoundaryEndsNotInteriorEnds)
{
  // The z line cut by a slab of masked-out voxels: two curves, four ends, all on the boundary.
  const mf::VoxelGrid g = cubeGrid(8, 1);
  const LineField field(Eigen::Vector3d(3.5, 3.5, 0), Eigen::Vector3d(0, 0, 1), 1);
  std::vector<unsigned char> mask(static_cast<std::size_t>(g.voxelCount()), 1);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i)
      mask[static_cast<std::size_t>(g.index(i, j, 4))] = 0;
  const mf::SingularGraph graph = graphOf(g, sample(g, field), mask);
  EXPECT_EQ(graph.curves.size(), 2u);
  EXPECT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::BoundaryEnd], 4);
  EXPECT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::InteriorEnd], 0);
}

TEST(SingularGraph, JunctionSplitsCurvesAndTypesAreKept)
{
  // Three valence-3 edges meeting at one corner: one junction, three curves, three ends.
  HandMadeEdges h(6);
  const int c = h.corner(3, 3, 3);
  h.edge(0, {3, 3, 3}, c, h.corner(4, 3, 3), quarterTurn(Eigen::Vector3d::UnitX()));
  h.edge(1, {3, 3, 3}, c, h.corner(3, 4, 3), quarterTurn(Eigen::Vector3d::UnitY()));
  h.edge(2, {3, 3, 3}, c, h.corner(3, 3, 4), quarterTurn(Eigen::Vector3d::UnitZ()));
  const mf::SingularGraph graph = h.graph();
  EXPECT_EQ(graph.curves.size(), 3u);
  EXPECT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::Junction], 1);
  EXPECT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::InteriorEnd], 3);
  for (const auto& curve : graph.curves)
    EXPECT_EQ(curve.type, SingularityType::Valence3);
}

TEST(SingularGraph, JunctionCoreIsContracted)
{
  // Two degree-3 corners joined by one dual edge whose loop is a 120-degree turn (the product of
  // two quarter turns): one junction of degree 4 at their midpoint, four curves.
  HandMadeEdges h(8);
  const int quarterX = quarterTurn(Eigen::Vector3d::UnitX());
  const int third = mf::nearestOctahedral(
    Eigen::AngleAxisd(2 * kPi / 3, Eigen::Vector3d(1, 1, 1).normalized()).toRotationMatrix());
  ASSERT_EQ(mf::octahedralAngleDegrees(third), 120);
  const int a = h.corner(4, 4, 4), b = h.corner(4, 4, 5);
  h.edge(2, {4, 4, 4}, a, b, third);
  h.edge(0, {4, 4, 4}, a, h.corner(5, 4, 4), quarterX);
  h.edge(0, {3, 4, 4}, h.corner(3, 4, 4), a, quarterX);
  h.edge(0, {4, 4, 5}, b, h.corner(5, 4, 5), quarterX);
  h.edge(0, {3, 4, 5}, h.corner(3, 4, 5), b, quarterX);
  const mf::SingularGraph graph = h.graph();
  EXPECT_EQ(graph.curves.size(), 4u);
  ASSERT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::Junction], 1);
  EXPECT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::InteriorEnd], 4);
  EXPECT_EQ(graph.curveCounts[(int)SingularityType::Other], 0);
  for (const mf::SingularNode& node : graph.nodes)
    if (node.type == mf::SingularNodeType::Junction) {
      EXPECT_EQ(node.degree, 4);
      const Eigen::Vector3d middle = 0.5 * (h.grid.corner(4, 4, 4) + h.grid.corner(4, 4, 5));
      EXPECT_NEAR((node.position - middle).norm(), 0, 1e-15);
    }
  // Without contraction: two degree-3 junctions and the link, typed Other.
  mf::SingularGraphOptions keep;
  keep.junctionCoreLength = 0;
  const mf::SingularGraph raw = h.graph(keep);
  EXPECT_EQ(raw.nodeCounts[(int)mf::SingularNodeType::Junction], 2);
  EXPECT_EQ(raw.curveCounts[(int)SingularityType::Other], 1);
}

TEST(SingularGraph, ChainingBranchesClosesAndKeepsOneCurveAcrossTypeChanges)
{
  // A closed square in the plane z = corner 2, and a straight chain along x whose third edge's
  // own loop is a half turn: still one curve (typed by the majority of its length), between two
  // interior ends.
  HandMadeEdges h(8);
  const int half =
    mf::nearestOctahedral(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix());
  // The square, listed out of order.
  const int a = h.corner(2, 2, 2), b = h.corner(3, 2, 2), c = h.corner(3, 3, 2),
            d = h.corner(2, 3, 2);
  h.edge(0, {2, 3, 2}, d, c, quarterTurn(Eigen::Vector3d::UnitX()));
  h.edge(0, {2, 2, 2}, a, b, quarterTurn(Eigen::Vector3d::UnitX()));
  h.edge(1, {2, 2, 2}, a, d, quarterTurn(Eigen::Vector3d::UnitY()));
  h.edge(1, {3, 2, 2}, b, c, quarterTurn(Eigen::Vector3d::UnitY()));
  int p = h.corner(1, 5, 5);
  for (int i = 1; i <= 4; ++i) {
    const int q = h.corner(i + 1, 5, 5);
    h.edge(0, {i, 5, 5}, p, q, i == 3 ? half : quarterTurn(Eigen::Vector3d::UnitX()));
    p = q;
  }
  const mf::SingularGraph graph = h.graph();
  ASSERT_EQ(graph.curves.size(), 2u);
  EXPECT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::InteriorEnd], 2);
  EXPECT_EQ(graph.nodeCounts[(int)mf::SingularNodeType::Junction], 0);
  const mf::SingularGraphCurve& chain = graph.curves[0];
  EXPECT_FALSE(chain.closed);
  EXPECT_EQ(chain.edges.size(), 4u);
  EXPECT_NEAR(chain.rawLength, 4, 1e-15);
  EXPECT_EQ(chain.type, SingularityType::Valence3);
  const mf::SingularGraphCurve& square = graph.curves[1];
  EXPECT_TRUE(square.closed);
  EXPECT_EQ(square.points.size(), 5u);
  EXPECT_EQ(square.points.front(), square.points.back());
  EXPECT_EQ(std::set<int>(square.points.begin(), square.points.end()), (std::set<int>{a, b, c, d}));
  EXPECT_NEAR(square.rawLength, 4, 1e-15);
  EXPECT_EQ(square.nodes[0], -1);
  // Every edge in exactly one curve.
  std::vector<int> seen(h.edges.edges.size(), 0);
  for (const auto& curve : graph.curves)
    for (int e : curve.edges)
      ++seen[static_cast<std::size_t>(e)];
  EXPECT_EQ(seen, std::vector<int>(h.edges.edges.size(), 1));
}

TEST(SingularGraph, BadInput)
{
  const mf::VoxelGrid g = cubeGrid(4, 1);
  mf::SingularityGraph s;
  std::vector<Eigen::Quaterniond> R(64, Eigen::Quaterniond::Identity());
  EXPECT_THROW(mf::buildSingularGraph(s, g, {}, {}, mf::SingularityOptions()), mf::InputError);
  EXPECT_THROW(
    mf::buildSingularGraph(s, g, R, std::vector<unsigned char>(3, 1), mf::SingularityOptions()),
    mf::InputError);
  mf::SingularGraphOptions bad;
  bad.smoothingIterations = -1;
  EXPECT_THROW(mf::buildSingularGraph(s, g, R, {}, mf::SingularityOptions(), bad), mf::InputError);
  mf::SingularEdge e;
  e.points = {0, 5};
  s.edges.push_back(e);
  EXPECT_THROW(mf::buildSingularGraph(s, g, R, {}, mf::SingularityOptions()), mf::InputError);
}
