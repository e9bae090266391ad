#include "mfOctreeSingularities.h"

#include "mfError.h"
#include "mfRotation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace mf {
namespace {
// Corner points of the network, created on first use (finest-cell corner coordinates).
class Corners
{
public:
  Corners(const Octree& tree, SingularNetwork& net) : Tree(tree), Net(net) {}
  int operator()(const std::array<int, 3>& c)
  {
    const std::uint64_t key = (static_cast<std::uint64_t>(c[2]) << 42) |
                              (static_cast<std::uint64_t>(c[1]) << 21) |
                              static_cast<std::uint64_t>(c[0]);
    const auto it = this->Index.find(key);
    if (it != this->Index.end())
      return it->second;
    const int id = static_cast<int>(this->Net.points.size());
    this->Index.emplace(key, id);
    this->Net.points.push_back(
      this->Tree.levelGrid(this->Tree.maxLevel()).corner(c[0], c[1], c[2]));
    this->Cell.push_back(c);
    return id;
  }
  const std::array<int, 3>& cell(int p) const { return this->Cell[static_cast<std::size_t>(p)]; }

private:
  const Octree& Tree;
  SingularNetwork& Net;
  std::unordered_map<std::uint64_t, int> Index;
  std::vector<std::array<int, 3>> Cell;
};

// A singular edge found by one block of leaves, before its corner points are numbered.
struct PendingEdge
{
  std::array<int, 3> from, to; // finest-cell corner coordinates
  int size = 1;                // the edge's cube size in finest cells
  SingularNetworkEdge edge;
};

struct LeafBlockEdges
{
  std::vector<PendingEdge> edges;
  OctreeSingularityCounts counts;
  double maxHolonomySin2 = 0;
};
} // namespace

SingularNetwork octreeSingularNetwork(const Octree& tree,
                                      const OctreeLeaves& leaves,
                                      const OctreeCoefficients& c,
                                      const std::vector<Eigen::Quaterniond>& rotation,
                                      double alignmentThreshold,
                                      OctreeSingularityCounts* countsOut,
                                      const ParallelFor& parallelFor)
{
  const std::size_t n = leaves.nodes.size();
  if (rotation.size() != n || c.mask.size() != n || c.metricSqrt.size() != n ||
      c.transport.size() != c.faces.size() || c.faceValid.size() != c.faces.size())
    throw InputError("octree singularities: " + std::to_string(rotation.size()) +
                     " rotations and coefficients of " + std::to_string(c.mask.size()) +
                     " leaves for a cut of " + std::to_string(n) + " leaves");
  for (std::size_t l = 0; l < n; ++l) {
    const double q2 = rotation[l].coeffs().squaredNorm();
    if (c.mask[l] && !(q2 > 0 && q2 < std::numeric_limits<double>::infinity()))
      throw InputError("octree singularities: the rotation of leaf " + std::to_string(l) +
                       " is zero or not finite");
  }
  const ParallelFor pf = parallelFor ? parallelFor : threadParallelFor(1);
  // The match G of every coupled face, lower -> upper, and each leaf's coupled faces (CSR).
  std::vector<signed char> match(c.faces.size(), -1);
  std::vector<int> faceStart(n + 1, 0), faceList;
  auto coupled = [&](std::size_t f) {
    return c.faceValid[f] && c.mask[c.faces[f].lower] && c.mask[c.faces[f].upper];
  };
  for (std::size_t f = 0; f < c.faces.size(); ++f)
    if (coupled(f)) {
      ++faceStart[c.faces[f].lower + 1];
      ++faceStart[c.faces[f].upper + 1];
    }
  for (std::size_t l = 0; l < n; ++l)
    faceStart[l + 1] += faceStart[l];
  faceList.resize(static_cast<std::size_t>(faceStart[n]));
  std::vector<int> fill(faceStart.begin(), faceStart.end() - 1);
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    const OctreeFace& face = c.faces[f];
    if (!coupled(f))
      continue;
    faceList[fill[face.lower]++] = static_cast<int>(f);
    faceList[fill[face.upper]++] = static_cast<int>(f);
  }
  BlockLoop(pf, static_cast<long long>(c.faces.size())).run([&](long long begin, long long end) {
    for (long long f = begin; f < end; ++f) {
      const OctreeFace& face = c.faces[static_cast<std::size_t>(f)];
      if (!coupled(static_cast<std::size_t>(f)))
        continue;
      const Eigen::Quaterniond m = rotation[face.lower].conjugate() *
                                   c.transport[static_cast<std::size_t>(f)].conjugate() *
                                   rotation[face.upper];
      match[static_cast<std::size_t>(f)] =
        static_cast<signed char>(nearestOctahedral(rotationMatrix(m)));
    }
  });
  const int m = tree.maxLevel();
  const int cells = 1 << m;
  const Eigen::Vector3d h = tree.cellSize(m);
  // The leaf of the cut holding a finest cell, found from a node near it.
  auto leafAt = [&](int near, const std::array<int, 3>& cell) {
    for (int a = 0; a < 3; ++a)
      if (cell[a] < 0 || cell[a] >= cells)
        return -1;
    return leaves
      .leafOfNode[static_cast<std::size_t>(tree.findFrom(near, m, cell, leaves.cutLevel))];
  };
  // Blocks of leaves scanned concurrently; their edges are merged in leaf order, so the network
  // does not depend on the thread count.
  const BlockLoop blocks(pf, static_cast<long long>(n));
  std::vector<LeafBlockEdges> found(static_cast<std::size_t>((n + kBlockSize - 1) / kBlockSize));
  blocks.run([&](long long begin, long long end) {
    LeafBlockEdges& out = found[static_cast<std::size_t>(begin / kBlockSize)];
    for (int leaf = static_cast<int>(begin); leaf < static_cast<int>(end); ++leaf) {
      // A loop through a leaf outside the domain is never tested, whichever leaf generates it.
      if (!c.mask[static_cast<std::size_t>(leaf)])
        continue;
      const int node = leaves.nodes[static_cast<std::size_t>(leaf)];
      const OctreeNode& d = tree.node(node);
      const int s = 1 << (m - d.level);
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, cc = (a + 2) % 3;
        for (int ob = 0; ob <= s; ob += s)
          for (int oc = 0; oc <= s; oc += s) {
            std::array<int, 3> P{{d.ijk[0] * s, d.ijk[1] * s, d.ijk[2] * s}};
            P[b] += ob;
            P[cc] += oc;
            // Quadrants in right-hand order about +a: (-,-), (+,-), (+,+), (-,+).
            static const int qb[4] = {-1, 0, 0, -1}, qc[4] = {-1, -1, 0, 0};
            int quad[4];
            bool usable = true, canonical = false, first = true;
            for (int q = 0; q < 4 && usable; ++q) {
              std::array<int, 3> cell = P;
              cell[b] += qb[q];
              cell[cc] += qc[q];
              quad[q] = leafAt(node, cell);
              if (quad[q] < 0) {
                usable = false;
                break;
              }
              const int ql = tree.node(leaves.nodes[static_cast<std::size_t>(quad[q])]).level;
              if (ql > d.level)
                usable = false; // a finer leaf splits the edge; its own edges are tested
              // The edge is tested once: from the first quadrant holding a leaf of its level.
              if (ql == d.level && first) {
                canonical = quad[q] == leaf;
                first = false;
              }
            }
            if (!usable || !canonical)
              continue;
            int loop[4], k = 0;
            for (int q = 0; q < 4; ++q)
              if (k == 0 || loop[k - 1] != quad[q])
                loop[k++] = quad[q];
            if (k > 1 && loop[k - 1] == loop[0])
              --k;
            bool linked = k >= 3;
            int g = 0;
            Eigen::Quaterniond H = Eigen::Quaterniond::Identity();
            for (int i = 0; i < k && linked; ++i) {
              const int x = loop[i], y = loop[(i + 1) % k];
              if (!c.mask[x] || !c.mask[y]) {
                linked = false;
                break;
              }
              int f = -1;
              for (int k = faceStart[x]; k < faceStart[x + 1] && f < 0; ++k) {
                const OctreeFace& face = c.faces[faceList[k]];
                if (face.lower == y || face.upper == y)
                  f = faceList[k];
              }
              if (f < 0) {
                linked = false;
                break;
              }
              const bool forward = c.faces[f].lower == x;
              g = octahedralProduct(g, forward ? match[f] : octahedralInverse(match[f]));
              H = (forward ? c.transport[f] : c.transport[f].conjugate()) * H;
            }
            if (!linked)
              continue;
            ++out.counts.loopsTested;
            if (k == 3)
              ++out.counts.threeLeafLoops;
            const double n2 = H.coeffs().squaredNorm();
            if (n2 > 0)
              out.maxHolonomySin2 = std::max(out.maxHolonomySin2, H.vec().squaredNorm() / n2);
            if (g == 0)
              continue;
            const Eigen::Matrix3d Ra = rotationMatrix(rotation[loop[0]]);
            const Eigen::Matrix3d& A = c.metricSqrt[loop[0]];
            const LoopClassification cls =
              classifyLoop(g, Ra, A * Eigen::Vector3d::Unit(a), alignmentThreshold);
            PendingEdge e;
            e.from = P;
            e.to = P;
            e.to[a] += s;
            e.size = s;
            e.edge.element = g;
            e.edge.type = cls.type;
            e.edge.length = s * h[a];
            e.edge.direction = Eigen::Vector3d::Unit(a);
            e.edge.axis = Ra * octahedralAxis(g);
            e.edge.toLocal = A;
            out.edges.push_back(e);
            ++out.counts.edgeCounts[static_cast<int>(cls.type)];
          }
      }
    }
  });
  SingularNetwork net;
  Corners corner(tree, net);
  std::vector<double> pointSize; // smallest edge cube size at each point
  OctreeSingularityCounts counts;
  double maxHolonomySin2 = 0, largest = 0;
  for (LeafBlockEdges& block : found) {
    counts.loopsTested += block.counts.loopsTested;
    counts.threeLeafLoops += block.counts.threeLeafLoops;
    for (int t = 0; t < SingularityTypeCount; ++t)
      counts.edgeCounts[static_cast<std::size_t>(t)] +=
        block.counts.edgeCounts[static_cast<std::size_t>(t)];
    maxHolonomySin2 = std::max(maxHolonomySin2, block.maxHolonomySin2);
    for (PendingEdge& e : block.edges) {
      e.edge.points = {{corner(e.from), corner(e.to)}};
      net.edges.push_back(std::move(e.edge));
      pointSize.resize(net.points.size(), std::numeric_limits<double>::infinity());
      for (const int p : net.edges.back().points)
        pointSize[p] = std::min(pointSize[p], static_cast<double>(e.size));
      largest = std::max(largest, static_cast<double>(e.size));
    }
    std::vector<PendingEdge>().swap(block.edges);
  }
  counts.maxHolonomyAngle = 2 * std::asin(std::sqrt(std::min(1.0, maxHolonomySin2)));
  const std::size_t P = net.points.size();
  net.onBoundary.assign(P, 0);
  net.smoothingBox.resize(P);
  for (std::size_t p = 0; p < P; ++p) {
    net.smoothingBox[p] = pointSize[p] * h;
    const std::array<int, 3>& x = corner.cell(static_cast<int>(p));
    for (int o = 0; o < 8; ++o) {
      const std::array<int, 3> cell{{x[0] - (o & 1), x[1] - ((o >> 1) & 1), x[2] - ((o >> 2) & 1)}};
      const int l = leafAt(0, cell);
      if (l < 0 || !c.mask[static_cast<std::size_t>(l)])
        net.onBoundary[p] = 1;
    }
  }
  net.lengthUnit = (largest > 0 ? largest : 1) * h.maxCoeff();
  if (countsOut)
    *countsOut = counts;
  return net;
}
} // namespace mf
