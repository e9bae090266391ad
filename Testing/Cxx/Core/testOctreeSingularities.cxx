// Tests of mfOctreeSingularities: on a uniform tree the loops and singular edges are exactly those
// of the voxel grid's extraction; across a coarse-fine interface (3-leaf loops) the line of the
// field R_z(atan2(y, x) / 4) is one valence-3 curve of the right length; on the ball with the
// octree solve, the singular graph of the uniform runs.
#include "mfOctreeSingularities.h"

#include "mfAdaptiveFrameField.h"
#include "mfMedit.h"
#include "mfOctreeOptimizer.h"
#include "mfOctreeRefinement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {
// Flat coefficients: every face coupled by the identity, every leaf inside, A = I.
mf::OctreeCoefficients flat(const mf::Octree& t, const mf::OctreeLeaves& leaves)
{
  mf::OctreeCoefficients c;
  c.faces = mf::octreeFaces(t, leaves);
  c.mask.assign(leaves.nodes.size(), 1);
  c.metricSqrt.assign(leaves.nodes.size(), Eigen::Matrix3d::Identity());
  c.transport.assign(c.faces.size(), Eigen::Quaterniond::Identity());
  c.faceValid.assign(c.faces.size(), 1);
  return c;
}

// The valence-3 field around the line x = y = 1/2 (SH-FACTS s7).
Eigen::Quaterniond lineField(const Eigen::Vector3d& x)
{
  return Eigen::Quaterniond(
    Eigen::AngleAxisd(std::atan2(x[1] - 0.5, x[0] - 0.5) / 4, Eigen::Vector3d::UnitZ()));
}

TEST(OctreeSingularities, UniformTreeIsTheVoxelExtraction)
{
  mf::Octree t({{0, 1, 0, 1, 0, 1}}, 3);
  t.refine([](int) { return true; });
  const mf::OctreeLeaves leaves = mf::octreeLeaves(t, 3);
  std::vector<Eigen::Quaterniond> rot;
  for (const int n : leaves.nodes)
    rot.push_back(lineField(t.centre(n)));
  mf::OctreeSingularityCounts counts;
  const mf::SingularNetwork net =
    mf::octreeSingularNetwork(t, leaves, flat(t, leaves), rot, 0.5, &counts);

  const mf::VoxelGrid g = t.levelGrid(3);
  std::vector<Eigen::Quaterniond> vrot(static_cast<std::size_t>(g.voxelCount()));
  for (long long v = 0; v < g.voxelCount(); ++v)
    vrot[v] = lineField(mf::voxelCentre(g, v));
  const mf::SingularityGraph ref = mf::extractSingularities(g, vrot, {}, {});
  EXPECT_EQ(counts.loopsTested, ref.loopsTested);
  EXPECT_EQ(counts.threeLeafLoops, 0);
  ASSERT_EQ(net.edges.size(), ref.edges.size());
  EXPECT_EQ(ref.edges.size(), 8u);
  std::map<std::pair<double, double>, int> refElement; // (midpoint z, axis) -> element
  for (const mf::SingularEdge& e : ref.edges) {
    const Eigen::Vector3d mid = 0.5 * (ref.points[e.points[0]] + ref.points[e.points[1]]);
    refElement[{mid[2], e.axis}] = e.loop.element;
    EXPECT_EQ(e.loop.type, mf::SingularityType::Valence3);
  }
  for (const mf::SingularNetworkEdge& e : net.edges) {
    const Eigen::Vector3d p0 = net.points[e.points[0]], p1 = net.points[e.points[1]];
    EXPECT_NEAR(p0[0], 0.5, 1e-15);
    EXPECT_NEAR(p0[1], 0.5, 1e-15);
    const Eigen::Vector3d mid = 0.5 * (p0 + p1);
    int axis = 0;
    (p1 - p0).cwiseAbs().maxCoeff(&axis);
    EXPECT_EQ(e.element, (refElement[{mid[2], axis}])) << "z " << mid[2];
    EXPECT_EQ(e.type, mf::SingularityType::Valence3);
  }
}

TEST(OctreeSingularities, NonConformingLoopsFindTheLine)
{
  // Level 5 where x < 1/2, level 3 elsewhere (balanced in between): the line x = y = 1/2 runs
  // along coarse-fine edges.
  mf::Octree t({{0, 1, 0, 1, 0, 1}}, 5);
  t.refine([&](int n) {
    return t.node(n).level < 3 ||
           t.centre(n)[0] < 0.5 - 0.5 * t.cellSize(t.node(n).level)[0] + 1e-12;
  });
  t.balance();
  const mf::OctreeLeaves leaves = mf::octreeLeaves(t, 5);
  std::vector<Eigen::Quaterniond> rot;
  for (const int n : leaves.nodes)
    rot.push_back(lineField(t.centre(n)));
  mf::OctreeSingularityCounts counts;
  const mf::SingularNetwork net =
    mf::octreeSingularNetwork(t, leaves, flat(t, leaves), rot, 0.5, &counts);
  EXPECT_GT(counts.threeLeafLoops, 0);
  EXPECT_EQ(counts.edgeCounts[static_cast<int>(mf::SingularityType::Valence3)],
            static_cast<int>(net.edges.size()));
  double length = 0;
  for (const mf::SingularNetworkEdge& e : net.edges) {
    length += e.length;
    EXPECT_EQ(e.direction, Eigen::Vector3d::UnitZ());
  }
  EXPECT_NEAR(length, 1, 1e-14);
  // Scanned in blocks by two threads: the same network, edge for edge.
  ASSERT_GT(leaves.size(), 4 * mf::kBlockSize);
  mf::OctreeSingularityCounts threaded;
  const mf::SingularNetwork net2 = mf::octreeSingularNetwork(
    t, leaves, flat(t, leaves), rot, 0.5, &threaded, mf::threadParallelFor(2));
  EXPECT_EQ(threaded.loopsTested, counts.loopsTested);
  EXPECT_EQ(threaded.threeLeafLoops, counts.threeLeafLoops);
  EXPECT_EQ(net2.points, net.points);
  ASSERT_EQ(net2.edges.size(), net.edges.size());
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    EXPECT_EQ(net2.edges[e].points, net.edges[e].points);
    EXPECT_EQ(net2.edges[e].element, net.edges[e].element);
  }
  const mf::SingularGraph graph = mf::buildSingularGraph(net);
  ASSERT_EQ(graph.curves.size(), 1u);
  EXPECT_EQ(graph.curves[0].type, mf::SingularityType::Valence3);
  EXPECT_EQ(graph.nodeCounts[static_cast<int>(mf::SingularNodeType::BoundaryEnd)], 2);
  EXPECT_NEAR(graph.totalLength, 1, 1e-12);
}

TEST(OctreeSingularities, BallHasTheSingularGraphOfTheUniformRuns)
{
  // Constant metric, boundary leaves at depth 5, interior depth 2: the graph of the uniform
  // runs (docs/singular-graph.md): 8 junctions, 8 boundary ends, 20 valence-3 curves.
  const mf::MeditMesh medit =
    mf::readMedit(std::string(METRICFIELDS_DATA_DIR) + "/sphere_r0.17.mesh");
  const mf::TetMesh mesh = mf::TetMesh::create(medit.vertices, medit.tetrahedra);
  const mf::Connection conn(
    mesh,
    std::vector<Eigen::Matrix3d>(mesh.points.size(), Eigen::Matrix3d::Identity()),
    mf::ConnectionScheme::Recovered);
  mf::AdaptiveFrameFieldOptions o;
  o.finestLevel = 6;
  o.refinement.minimumLevel = 3;
  o.refinement.boundaryLevel = 6;
  const mf::AdaptiveFrameField r =
    mf::adaptiveFrameField(mesh, conn, mf::meshBoundarySurface(mesh), o);
  EXPECT_GT(r.counts.threeLeafLoops, 0);
  EXPECT_EQ(r.graph.nodeCounts[static_cast<int>(mf::SingularNodeType::Junction)], 8);
  EXPECT_EQ(r.graph.nodeCounts[static_cast<int>(mf::SingularNodeType::BoundaryEnd)], 8);
  EXPECT_EQ(r.graph.nodeCounts[static_cast<int>(mf::SingularNodeType::InteriorEnd)], 0);
  EXPECT_EQ(r.graph.curves.size(), 20u);
  EXPECT_EQ(r.graph.curveCounts[static_cast<int>(mf::SingularityType::Valence3)], 20);
  // The uniform runs' lengths are 13.28 .. 13.45 (depths 4 .. 6).
  EXPECT_NEAR(r.graph.totalLength, 13.35, 0.4);
  // Fewer leaves inside than the uniform depth-5 grid has voxels inside (its 52 %).
  long long inside = 0;
  for (unsigned char m : r.solve.coefficients.mask)
    inside += m;
  EXPECT_LT(inside, 64 * 64 * 64 / 2);
}
} // namespace
