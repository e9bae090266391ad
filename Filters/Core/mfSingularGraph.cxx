#include "mfSingularGraph.h"

#include "mfError.h"
#include "mfRotation.h"
#include "mfSphericalHarmonics.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace mf {
namespace {
// Taubin's pair: lambda > 0 smooths, mu < -lambda re-inflates; pass band k = 1/lambda + 1/mu
// = 0.11 (of the Laplacian's [0, 2]): a staircase's one-voxel periods (k >= 1) lose about 55 %
// per pair, a curve sampled at 10 points per radius (k = 0.005) keeps its shape.
constexpr double kTaubinLambda = 0.5;
constexpr double kTaubinMu = -0.53;

// Per point: the incident edge indices.
std::vector<std::vector<int>> incidence(const SingularNetwork& g)
{
  const int P = static_cast<int>(g.points.size());
  std::vector<std::vector<int>> edgesAt(static_cast<std::size_t>(P));
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e)
    for (const int p : g.edges[static_cast<std::size_t>(e)].points) {
      if (p < 0 || p >= P)
        throw InputError("singular graph: edge " + std::to_string(e) + " refers to point " +
                         std::to_string(p) + ", outside [0, " + std::to_string(P) + ")");
      edgesAt[static_cast<std::size_t>(p)].push_back(e);
    }
  return edgesAt;
}

// Whether one of the 8 voxels around corner c is outside the grid or the mask.
bool touchesBoundary(const VoxelGrid& grid,
                     const std::vector<unsigned char>& mask,
                     const std::array<int, 3>& c)
{
  for (int dk = -1; dk <= 0; ++dk)
    for (int dj = -1; dj <= 0; ++dj)
      for (int di = -1; di <= 0; ++di) {
        const int i = c[0] + di, j = c[1] + dj, k = c[2] + dk;
        if (i < 0 || j < 0 || k < 0 || i >= grid.dims[0] || j >= grid.dims[1] || k >= grid.dims[2])
          return true;
        if (!mask.empty() && mask[static_cast<std::size_t>(grid.index(i, j, k))] == 0)
          return true;
      }
  return false;
}

// The bounds of the smoothed points of one curve (SingularNetwork::smoothingBox, smoothingRadius).
struct CurveBounds
{
  std::vector<Eigen::Vector3d> box;
  std::vector<double> radius; // empty: none
};

// One Laplacian pass with weight w over the free points, then the bounds.
void smoothingPass(std::vector<Eigen::Vector3d>& x,
                   const std::vector<Eigen::Vector3d>& raw,
                   const CurveBounds& bounds,
                   bool closed,
                   double w)
{
  const int n = static_cast<int>(x.size());
  const int count = closed ? n - 1 : n; // a closed curve repeats its first point at the end
  std::vector<Eigen::Vector3d> next = x;
  for (int i = 0; i < count; ++i) {
    if (!closed && (i == 0 || i == n - 1))
      continue;
    const int prev = i > 0 ? i - 1 : count - 1;
    const int succ = i + 1 < count ? i + 1 : 0;
    const Eigen::Vector3d target =
      0.5 * (x[static_cast<std::size_t>(prev)] + x[static_cast<std::size_t>(succ)]);
    const std::size_t si = static_cast<std::size_t>(i);
    Eigen::Vector3d p = x[si] + w * (target - x[si]);
    p = p.cwiseMax(raw[si] - bounds.box[si]).cwiseMin(raw[si] + bounds.box[si]);
    if (!bounds.radius.empty()) {
      const double d = (p - raw[si]).norm();
      if (d > bounds.radius[si])
        p = raw[si] + (bounds.radius[si] / d) * (p - raw[si]);
    }
    next[si] = p;
  }
  if (closed)
    next[static_cast<std::size_t>(n - 1)] = next[0];
  x.swap(next);
}

std::vector<Eigen::Vector3d> smoothCurve(const std::vector<Eigen::Vector3d>& raw,
                                         const CurveBounds& bounds,
                                         bool closed,
                                         int iterations)
{
  std::vector<Eigen::Vector3d> x = raw;
  if (raw.size() < 3)
    return x;
  for (int it = 0; it < iterations; ++it) {
    smoothingPass(x, raw, bounds, closed, kTaubinLambda);
    smoothingPass(x, raw, bounds, closed, kTaubinMu);
  }
  return x;
}

double polylineLength(const std::vector<Eigen::Vector3d>& x)
{
  double length = 0;
  for (std::size_t i = 1; i < x.size(); ++i)
    length += (x[i] - x[i - 1]).norm();
  return length;
}

// The type of a curve from its edges, each quarter turn classified against the curve tangent.
void classifyCurve(SingularGraphCurve& curve, const SingularNetwork& g, double alignmentThreshold)
{
  const int n = static_cast<int>(curve.smoothed.size());
  double quarter = 0, half = 0, other = 0, alignment = 0;
  for (int s = 0; s < static_cast<int>(curve.edges.size()); ++s) {
    const SingularNetworkEdge& edge =
      g.edges[static_cast<std::size_t>(curve.edges[static_cast<std::size_t>(s)])];
    const int degrees = octahedralAngleDegrees(edge.element);
    if (degrees == 180) {
      half += edge.length;
      continue;
    }
    if (degrees != 90) {
      other += edge.length;
      continue;
    }
    quarter += edge.length;
    // Tangent over a window of the smoothed curve, oriented like the edge's own loop normal.
    const int i0 = std::max(0, s - 1), i1 = std::min(n - 1, s + 2);
    Eigen::Vector3d t =
      curve.smoothed[static_cast<std::size_t>(i1)] - curve.smoothed[static_cast<std::size_t>(i0)];
    const bool forward = curve.points[static_cast<std::size_t>(s)] == edge.points[0];
    if (!forward)
      t = -t;
    if (!(t.norm() > 0))
      t = edge.direction;
    const Eigen::Vector3d nu = edge.toLocal * t;
    const Eigen::Vector3d& w = edge.axis;
    const double norms = nu.norm() * w.norm();
    if (norms > 0)
      alignment += edge.length * w.dot(nu) / norms;
  }
  curve.alignment = quarter > 0 ? alignment / quarter : 0;
  if (quarter >= half && quarter >= other && quarter > 0) {
    if (std::abs(curve.alignment) < alignmentThreshold)
      curve.type = SingularityType::Other;
    else
      curve.type = curve.alignment < 0 ? SingularityType::Valence3 : SingularityType::Valence5;
  } else if (half >= other && half > 0) {
    curve.type = SingularityType::HalfTurn;
  } else {
    curve.type = SingularityType::Other;
  }
}
bool isJunctionCore(const SingularGraphCurve& c,
                    const std::vector<SingularNode>& nodes,
                    double maxLength)
{
  return c.type == SingularityType::Other && !c.closed && c.nodes[0] >= 0 && c.nodes[1] >= 0 &&
         c.nodes[0] != c.nodes[1] &&
         nodes[static_cast<std::size_t>(c.nodes[0])].type == SingularNodeType::Junction &&
         nodes[static_cast<std::size_t>(c.nodes[1])].type == SingularNodeType::Junction &&
         c.rawLength <= maxLength * (1 + 1e-12);
}

// Contracts the junction cores (isJunctionCore): their junctions merge (union-find) into clusters
// at most maxLength wide, the merged node sits at the mean of its corners, and the curves that
// end there are re-ended at it.
void contractJunctionCores(SingularGraph& graph, double maxLength)
{
  const int N = static_cast<int>(graph.nodes.size());
  std::vector<int> parent(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i)
    parent[static_cast<std::size_t>(i)] = i;
  const auto root = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i)
      i = parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  };
  // Each cluster's bounding box: a merge that would make a cluster wider than maxLength is
  // refused, so chains of links (fields with many junctions) cannot snowball into one node.
  std::vector<Eigen::AlignedBox3d> box(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i)
    box[static_cast<std::size_t>(i)].extend(graph.nodes[static_cast<std::size_t>(i)].position);
  std::vector<SingularGraphCurve> kept;
  bool contracted = false;
  for (SingularGraphCurve& c : graph.curves) {
    if (isJunctionCore(c, graph.nodes, maxLength)) {
      const int a = root(c.nodes[0]), b = root(c.nodes[1]);
      Eigen::AlignedBox3d merged = box[static_cast<std::size_t>(a)];
      merged.extend(box[static_cast<std::size_t>(b)]);
      if (a == b || merged.sizes().maxCoeff() <= maxLength * (1 + 1e-12)) {
        parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
        box[static_cast<std::size_t>(std::min(a, b))] = merged;
        contracted = true;
        continue;
      }
    }
    kept.push_back(std::move(c));
  }
  graph.curves.swap(kept);
  if (!contracted)
    return;
  // New node list: one per root, in the order of the first member.
  std::vector<int> newIndex(static_cast<std::size_t>(N), -1);
  std::vector<SingularNode> nodes;
  std::vector<int> members;
  for (int i = 0; i < N; ++i) {
    const int r = root(i);
    if (newIndex[static_cast<std::size_t>(r)] < 0) {
      newIndex[static_cast<std::size_t>(r)] = static_cast<int>(nodes.size());
      nodes.push_back(graph.nodes[static_cast<std::size_t>(i)]);
      nodes.back().position.setZero();
      nodes.back().degree = 0;
      members.push_back(0);
    }
    const int n = newIndex[static_cast<std::size_t>(r)];
    nodes[static_cast<std::size_t>(n)].position +=
      graph.nodes[static_cast<std::size_t>(i)].position;
    ++members[static_cast<std::size_t>(n)];
  }
  for (std::size_t n = 0; n < nodes.size(); ++n)
    nodes[n].position /= members[n];
  for (SingularGraphCurve& c : graph.curves) {
    for (int end = 0; end < 2; ++end) {
      if (c.nodes[end] < 0)
        continue;
      const int n = newIndex[static_cast<std::size_t>(root(c.nodes[end]))];
      c.nodes[end] = n;
      ++nodes[static_cast<std::size_t>(n)].degree;
      (end == 0 ? c.smoothed.front() : c.smoothed.back()) =
        nodes[static_cast<std::size_t>(n)].position;
    }
    c.length = polylineLength(c.smoothed);
  }
  graph.nodes.swap(nodes);
}
} // namespace

SingularNetwork voxelSingularNetwork(const SingularityGraph& g,
                                     const VoxelGrid& grid,
                                     const std::vector<Eigen::Quaterniond>& rotations,
                                     const std::vector<unsigned char>& mask,
                                     const SingularityOptions& extraction)
{
  if (static_cast<long long>(rotations.size()) != grid.voxelCount())
    throw InputError("singular graph: " + std::to_string(rotations.size()) + " rotations for " +
                     std::to_string(grid.voxelCount()) + " voxels");
  if (!mask.empty() && static_cast<long long>(mask.size()) != grid.voxelCount())
    throw InputError("singular graph: the mask has " + std::to_string(mask.size()) +
                     " entries for " + std::to_string(grid.voxelCount()) + " voxels");
  const int P = static_cast<int>(g.points.size());
  SingularNetwork net;
  net.points = g.points;
  net.onBoundary.assign(static_cast<std::size_t>(P), 0);
  net.smoothingBox.assign(static_cast<std::size_t>(P), grid.spacing);
  net.lengthUnit = grid.spacing.maxCoeff();
  net.edges.reserve(g.edges.size());
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    const SingularEdge& edge = g.edges[static_cast<std::size_t>(e)];
    // The corners of the dual edge: the loop's first voxel + (0, 1, 1) (axis first), then +e_a.
    const int a = edge.axis, b = (a + 1) % 3, c = (a + 2) % 3;
    std::array<int, 3> corner = edge.voxel;
    corner[b] += 1;
    corner[c] += 1;
    for (int end = 0; end < 2; ++end) {
      const int p = edge.points[end];
      if (p < 0 || p >= P)
        throw InputError("singular graph: edge " + std::to_string(e) + " refers to point " +
                         std::to_string(p) + ", outside [0, " + std::to_string(P) + ")");
      corner[a] = edge.voxel[a] + end;
      if (touchesBoundary(grid, mask, corner))
        net.onBoundary[static_cast<std::size_t>(p)] = 1;
    }
    SingularNetworkEdge out;
    out.points = edge.points;
    out.element = edge.loop.element;
    out.type = edge.loop.type;
    out.length = edge.length;
    out.direction = Eigen::Vector3d::Unit(a);
    const int v0 = grid.index(edge.voxel[0], edge.voxel[1], edge.voxel[2]);
    out.axis =
      rotationMatrix(rotations[static_cast<std::size_t>(v0)]) * octahedralAxis(edge.loop.element);
    if (extraction.localDirection)
      for (int i = 0; i < 3; ++i)
        out.toLocal.col(i) = extraction.localDirection(v0, Eigen::Vector3d::Unit(i));
    net.edges.push_back(out);
  }
  return net;
}

SingularGraph buildSingularGraph(const SingularityGraph& edges,
                                 const VoxelGrid& grid,
                                 const std::vector<Eigen::Quaterniond>& rotations,
                                 const std::vector<unsigned char>& mask,
                                 const SingularityOptions& extraction,
                                 const SingularGraphOptions& options)
{
  return buildSingularGraph(voxelSingularNetwork(edges, grid, rotations, mask, extraction),
                            options);
}

SingularGraph buildSingularGraph(const SingularNetwork& g, const SingularGraphOptions& options)
{
  const int P = static_cast<int>(g.points.size());
  if (g.onBoundary.size() != g.points.size() || g.smoothingBox.size() != g.points.size() ||
      (!g.smoothingRadius.empty() && g.smoothingRadius.size() != g.points.size()))
    throw InputError("singular graph: the per-point arrays do not have one entry per point (" +
                     std::to_string(P) + ")");
  if (!(options.alignmentThreshold >= 0 && options.alignmentThreshold <= 1))
    throw InputError("singular graph: alignmentThreshold " +
                     std::to_string(options.alignmentThreshold) + " is outside [0, 1]");
  if (options.smoothingIterations < 0)
    throw InputError("singular graph: smoothingIterations " +
                     std::to_string(options.smoothingIterations) + " is negative");

  const std::vector<std::vector<int>> edgesAt = incidence(g);
  SingularGraph out;
  std::vector<int> nodeOf(static_cast<std::size_t>(P), -1);
  for (int p = 0; p < P; ++p) {
    const int degree = static_cast<int>(edgesAt[static_cast<std::size_t>(p)].size());
    if (degree == 0 || degree == 2)
      continue;
    SingularNode node;
    node.point = p;
    node.position = g.points[static_cast<std::size_t>(p)];
    node.degree = degree;
    node.type = degree >= 3                                 ? SingularNodeType::Junction
                : g.onBoundary[static_cast<std::size_t>(p)] ? SingularNodeType::BoundaryEnd
                                                            : SingularNodeType::InteriorEnd;
    nodeOf[static_cast<std::size_t>(p)] = static_cast<int>(out.nodes.size());
    out.nodes.push_back(node);
  }

  std::vector<char> used(g.edges.size(), 0);
  const auto walk = [&](int startPoint, int firstEdge) {
    SingularGraphCurve curve;
    curve.points.push_back(startPoint);
    int p = startPoint, e = firstEdge;
    for (;;) {
      used[static_cast<std::size_t>(e)] = 1;
      curve.edges.push_back(e);
      const SingularNetworkEdge& edge = g.edges[static_cast<std::size_t>(e)];
      curve.rawLength += edge.length;
      p = edge.points[0] == p ? edge.points[1] : edge.points[0];
      curve.points.push_back(p);
      if (nodeOf[static_cast<std::size_t>(p)] >= 0 || p == startPoint)
        break;
      const auto& at = edgesAt[static_cast<std::size_t>(p)];
      const int next = at[0] == e ? at[1] : at[0];
      if (used[static_cast<std::size_t>(next)])
        break;
      e = next;
    }
    const int first = nodeOf[static_cast<std::size_t>(startPoint)];
    const int last = nodeOf[static_cast<std::size_t>(p)];
    curve.closed = first < 0 && p == startPoint;
    curve.nodes = {first, last};
    std::vector<Eigen::Vector3d> raw;
    CurveBounds bounds;
    raw.reserve(curve.points.size());
    for (int q : curve.points) {
      raw.push_back(g.points[static_cast<std::size_t>(q)]);
      bounds.box.push_back(g.smoothingBox[static_cast<std::size_t>(q)]);
      if (!g.smoothingRadius.empty())
        bounds.radius.push_back(g.smoothingRadius[static_cast<std::size_t>(q)]);
    }
    curve.smoothed = smoothCurve(raw, bounds, curve.closed, options.smoothingIterations);
    curve.length = polylineLength(curve.smoothed);
    classifyCurve(curve, g, options.alignmentThreshold);
    out.curves.push_back(std::move(curve));
  };
  for (const SingularNode& node : out.nodes)
    for (int e : edgesAt[static_cast<std::size_t>(node.point)])
      if (!used[static_cast<std::size_t>(e)])
        walk(node.point, e);
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e)
    if (!used[static_cast<std::size_t>(e)])
      walk(g.edges[static_cast<std::size_t>(e)].points[0], e);
  contractJunctionCores(out, options.junctionCoreLength * g.lengthUnit);
  for (const SingularNode& node : out.nodes)
    ++out.nodeCounts[static_cast<int>(node.type)];
  for (const SingularGraphCurve& curve : out.curves) {
    ++out.curveCounts[static_cast<int>(curve.type)];
    out.curveLengths[static_cast<int>(curve.type)] += curve.length;
    out.totalLength += curve.length;
    out.totalRawLength += curve.rawLength;
  }
  return out;
}

} // namespace mf
