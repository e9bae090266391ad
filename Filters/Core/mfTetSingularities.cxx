#include "mfTetSingularities.h"

#include "mfBoundarySurface.h"
#include "mfError.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

namespace mf {
namespace {
// The local face of `tet` shared with `other`, or -1.
int sharedFace(const TetMesh& mesh, int tet, int other)
{
  for (int k = 0; k < 4; ++k)
    if (mesh.neighbors[static_cast<std::size_t>(tet)][k] == other)
      return k;
  return -1;
}

// Parity of the permutation (a, b, c, d) of (0, 1, 2, 3): true if even.
bool evenPermutation(const std::array<int, 4>& p)
{
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      inversions += p[static_cast<std::size_t>(i)] > p[static_cast<std::size_t>(j)] ? 1 : 0;
  return inversions % 2 == 0;
}

// The local indices (p, q) of the two vertices of `tet` other than points u, v, ordered so that
// (u, v, p, q) is positively oriented: turning right-handed about v - u goes from p to q.
std::array<int, 2> wedge(const TetMesh& mesh, int tet, int u, int v)
{
  int lu = -1, lv = -1;
  std::array<int, 2> other{{-1, -1}};
  int n = 0;
  for (int l = 0; l < 4; ++l) {
    const int id = mesh.tets[static_cast<std::size_t>(tet)][static_cast<std::size_t>(l)];
    if (id == u)
      lu = l;
    else if (id == v)
      lv = l;
    else if (n < 2)
      other[static_cast<std::size_t>(n++)] = l;
  }
  if (lu < 0 || lv < 0 || n != 2)
    throw InputError("tet singularities: tet " + std::to_string(tet) + " does not contain edge " +
                     std::to_string(u) + "-" + std::to_string(v));
  if (!evenPermutation({{lu, lv, other[0], other[1]}}))
    std::swap(other[0], other[1]);
  return other;
}

double residualAngle(const Eigen::Matrix3d& Ra, int g, const Eigen::Matrix3d& Rb)
{
  const double c = 0.5 * ((Ra * octahedralElement(g)).transpose() * Rb).trace() - 0.5;
  return std::acos(std::clamp(c, -1.0, 1.0));
}

void checkCount(std::size_t count, const TetMesh& mesh, const char* what)
{
  if (count != static_cast<std::size_t>(mesh.numberOfTets()))
    throw InputError("tet singularities: " + std::to_string(count) + " " + what + " for " +
                     std::to_string(mesh.numberOfTets()) + " tets");
}

/// 1 for the points on a boundary face.
std::vector<unsigned char> boundaryPoints(const TetMesh& mesh)
{
  std::vector<unsigned char> boundary(static_cast<std::size_t>(mesh.numberOfPoints()), 0);
  for (const BoundaryFace& f : mesh.boundaryFaces)
    for (const int p : f.vertices)
      boundary[static_cast<std::size_t>(p)] = 1;
  return boundary;
}

/// Sets hugsBoundary and huggingEdges (the header's definition): the surface's bucket grid is
/// built only when some singular edge does not touch the boundary.
void markHuggingEdges(const TetMesh& mesh, TetSingularities& out)
{
  const std::vector<unsigned char> onBoundary = boundaryPoints(mesh);
  std::unique_ptr<BoundarySurface> surface;
  for (TetSingularEdge& e : out.edges) {
    e.hugsBoundary = onBoundary[static_cast<std::size_t>(e.points[0])] ||
                     onBoundary[static_cast<std::size_t>(e.points[1])];
    if (!e.hugsBoundary) {
      if (!surface)
        surface = std::make_unique<BoundarySurface>(meshBoundarySurface(mesh));
      const Eigen::Vector3d mid = 0.5 * (mesh.points[static_cast<std::size_t>(e.points[0])] +
                                         mesh.points[static_cast<std::size_t>(e.points[1])]);
      // Strictly closer than its length (within() is closed).
      e.hugsBoundary = surface->within(mid, std::nextafter(e.length, 0.0));
    }
    out.huggingEdges += e.hugsBoundary ? 1 : 0;
  }
}
} // namespace

TetFrames decomposeFrames(const TetMesh& mesh, const std::vector<Eigen::Matrix3d>& frames)
{
  checkCount(frames.size(), mesh, "frames");
  TetFrames out;
  out.rotations.resize(frames.size());
  out.metric.resize(frames.size());
  for (std::size_t t = 0; t < frames.size(); ++t) {
    Eigen::Matrix3d F = frames[t];
    const double det = F.allFinite() ? F.determinant() : std::nan("");
    // Relative to the column lengths: a frame of three (nearly) coplanar vectors is no frame.
    const double scale = F.col(0).norm() * F.col(1).norm() * F.col(2).norm();
    if (!(std::abs(det) > 1e-12 * scale) || !std::isfinite(det)) {
      std::ostringstream msg;
      msg << "tet " << t << ": the frame [" << F.row(0) << "; " << F.row(1) << "; " << F.row(2)
          << "] is not finite or its vectors are (nearly) coplanar";
      throw InputError(msg.str());
    }
    if (det < 0)
      F = -F;
    // A = (F F^T)^(-1/2), R = A F.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(F * F.transpose());
    const Eigen::Vector3d invSqrt = eig.eigenvalues().cwiseSqrt().cwiseInverse();
    out.metric[t] = eig.eigenvectors() * invSqrt.asDiagonal() * eig.eigenvectors().transpose();
    out.rotations[t] = out.metric[t] * F;
  }
  return out;
}

TetFaceMatchings matchTetFrames(const TetMesh& mesh,
                                const TetFrames& frames,
                                double* maxResidualAngle)
{
  checkCount(frames.rotations.size(), mesh, "rotations");
  const int n = mesh.numberOfTets();
  TetFaceMatchings out(static_cast<std::size_t>(n), {{-1, -1, -1, -1}});
  double worst = 0;
  for (int a = 0; a < n; ++a)
    for (int k = 0; k < 4; ++k) {
      const int b = mesh.neighbors[static_cast<std::size_t>(a)][k];
      if (b < a)
        continue; // boundary, or set from b
      const Eigen::Matrix3d& Ra = frames.rotations[static_cast<std::size_t>(a)];
      const Eigen::Matrix3d& Rb = frames.rotations[static_cast<std::size_t>(b)];
      const int g = nearestOctahedral(Ra.transpose() * Rb);
      out[static_cast<std::size_t>(a)][k] = g;
      out[static_cast<std::size_t>(b)][mesh.neighborLocal[static_cast<std::size_t>(a)][k]] =
        octahedralInverse(g);
      worst = std::max(worst, residualAngle(Ra, g, Rb));
    }
  if (maxResidualAngle)
    *maxResidualAngle = worst;
  return out;
}

TetFaceMatchings tetMatchingsFromList(const TetMesh& mesh, const std::vector<FaceMatching>& rows)
{
  const int n = mesh.numberOfTets();
  TetFaceMatchings out(static_cast<std::size_t>(n), {{-1, -1, -1, -1}});
  for (int a = 0; a < n; ++a)
    for (int k = 0; k < 4; ++k)
      if (mesh.neighbors[static_cast<std::size_t>(a)][k] >= 0)
        out[static_cast<std::size_t>(a)][k] = 0;
  std::vector<std::array<char, 4>> listed(static_cast<std::size_t>(n), {{0, 0, 0, 0}});
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const FaceMatching& row = rows[r];
    const std::string where = "matching " + std::to_string(r) + " (tets " +
                              std::to_string(row.tetA) + " " + std::to_string(row.tetB) + ")";
    if (row.tetA < 0 || row.tetA >= n || row.tetB < 0 || row.tetB >= n)
      throw InputError(where + ": a tet is outside [0, " + std::to_string(n) + ")");
    const int k = sharedFace(mesh, row.tetA, row.tetB);
    if (k < 0)
      throw InputError(where + ": the two tets do not share a face");
    // Row i of G_ab is sign(p_i) e_(|p_i| - 1).
    Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 3; ++i) {
      const int p = row.targetAxis[static_cast<std::size_t>(i)];
      if (p == 0 || std::abs(p) > 3)
        throw InputError(where + ": axis " + std::to_string(p) + " is not +-1..3");
      G(i, std::abs(p) - 1) = p > 0 ? 1 : -1;
    }
    double trace = 0;
    const int g = nearestOctahedral(G, &trace);
    if (trace < 3 - 1e-12)
      throw InputError(where + ": the axes are not a rotation (a signed permutation of "
                               "determinant +1)");
    const int kb = mesh.neighborLocal[static_cast<std::size_t>(row.tetA)][k];
    int& ab = out[static_cast<std::size_t>(row.tetA)][k];
    int& ba = out[static_cast<std::size_t>(row.tetB)][kb];
    char& seen = listed[static_cast<std::size_t>(row.tetA)][k];
    if (seen && ab != g)
      throw InputError(where + ": the face is listed twice with different matchings");
    seen = listed[static_cast<std::size_t>(row.tetB)][kb] = 1;
    ab = g;
    ba = octahedralInverse(g);
  }
  return out;
}

TetSingularities extractTetSingularities(const TetMesh& mesh,
                                         const TetFrames& frames,
                                         const TetFaceMatchings& matchings,
                                         double alignmentThreshold)
{
  checkCount(frames.rotations.size(), mesh, "rotations");
  checkCount(frames.metric.size(), mesh, "metric tensors");
  checkCount(matchings.size(), mesh, "face matching rows");
  const int n = mesh.numberOfTets();
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < 4; ++k) {
      const int g = matchings[static_cast<std::size_t>(t)][k];
      if (mesh.neighbors[static_cast<std::size_t>(t)][k] >= 0 &&
          (g < 0 || g >= OctahedralGroupOrder))
        throw InputError("tet singularities: the matching across face " + std::to_string(k) +
                         " of tet " + std::to_string(t) + " is " + std::to_string(g) +
                         ", not an element of the octahedral group");
    }
  // Every mesh edge once, with the smallest tet that contains it.
  std::vector<std::array<int, 3>> edges; // u < v, tet
  edges.reserve(static_cast<std::size_t>(6 * n));
  for (int t = 0; t < n; ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int a = mesh.tets[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)];
        const int b = mesh.tets[static_cast<std::size_t>(t)][static_cast<std::size_t>(j)];
        edges.push_back({{std::min(a, b), std::max(a, b), t}});
      }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(),
                          edges.end(),
                          [](const std::array<int, 3>& x, const std::array<int, 3>& y) {
                            return x[0] == y[0] && x[1] == y[1];
                          }),
              edges.end());

  TetSingularities out;
  double residual = 0;
  for (int a = 0; a < n; ++a)
    for (int k = 0; k < 4; ++k) {
      const int b = mesh.neighbors[static_cast<std::size_t>(a)][k];
      if (b > a)
        residual = std::max(residual,
                            residualAngle(frames.rotations[static_cast<std::size_t>(a)],
                                          matchings[static_cast<std::size_t>(a)][k],
                                          frames.rotations[static_cast<std::size_t>(b)]));
    }
  out.maxResidualAngle = residual;
  double lengths = 0;
  for (const std::array<int, 3>& e : edges) {
    const int u = e[0], v = e[1], t0 = e[2];
    const Eigen::Vector3d d =
      mesh.points[static_cast<std::size_t>(v)] - mesh.points[static_cast<std::size_t>(u)];
    lengths += d.norm();
    // Walk the ring right-handed about v - u: from the wedge (p, q) cross the face opposite p.
    int g = 0, t = t0, ring = 0;
    bool closed = false;
    for (;;) {
      const std::array<int, 2> pq = wedge(mesh, t, u, v);
      const int next = mesh.neighbors[static_cast<std::size_t>(t)][pq[0]];
      if (next < 0 || ++ring > n)
        break;
      g = octahedralProduct(g, matchings[static_cast<std::size_t>(t)][pq[0]]);
      t = next;
      if (t == t0) {
        closed = true;
        break;
      }
    }
    if (!closed)
      continue; // a boundary edge
    ++out.loopsTested;
    if (g == 0)
      continue;
    TetSingularEdge edge;
    edge.points = {{u, v}};
    edge.tet = t0;
    edge.ringSize = ring;
    edge.length = d.norm();
    edge.loop = classifyLoop(g,
                             frames.rotations[static_cast<std::size_t>(t0)],
                             frames.metric[static_cast<std::size_t>(t0)] * d,
                             alignmentThreshold);
    ++out.edgeCounts[static_cast<int>(edge.loop.type)];
    out.totalLength += edge.length;
    out.edges.push_back(edge);
  }
  out.meanEdgeLength = edges.empty() ? 0 : lengths / static_cast<double>(edges.size());
  markHuggingEdges(mesh, out);
  return out;
}

SingularNetwork tetSingularNetwork(const TetMesh& mesh,
                                   const TetFrames& frames,
                                   const TetSingularities& edges)
{
  SingularNetwork net;
  net.lengthUnit = edges.meanEdgeLength;
  const std::vector<unsigned char> boundary = boundaryPoints(mesh);
  std::vector<int> index(static_cast<std::size_t>(mesh.numberOfPoints()), -1);
  const auto pointOf = [&](int p) {
    int& i = index[static_cast<std::size_t>(p)];
    if (i >= 0)
      return i;
    i = static_cast<int>(net.points.size());
    const Eigen::Vector3d& x = mesh.points[static_cast<std::size_t>(p)];
    // The mean length of the mesh edges at p (its neighbours: the other vertices of its tets).
    std::vector<int> around;
    for (int s = mesh.vertexTetOffsets[static_cast<std::size_t>(p)];
         s < mesh.vertexTetOffsets[static_cast<std::size_t>(p) + 1];
         ++s)
      for (const int q :
           mesh.tets[static_cast<std::size_t>(mesh.vertexTets[static_cast<std::size_t>(s)])])
        if (q != p)
          around.push_back(q);
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    double radius = 0;
    for (const int q : around)
      radius += (mesh.points[static_cast<std::size_t>(q)] - x).norm();
    radius /= static_cast<double>(std::max<std::size_t>(around.size(), 1));
    net.points.push_back(x);
    net.onBoundary.push_back(boundary[static_cast<std::size_t>(p)]);
    net.smoothingBox.push_back(Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()));
    net.smoothingRadius.push_back(radius);
    return i;
  };
  for (const TetSingularEdge& e : edges.edges) {
    SingularNetworkEdge out;
    out.points = {{pointOf(e.points[0]), pointOf(e.points[1])}};
    out.element = e.loop.element;
    out.type = e.loop.type;
    out.length = e.length;
    out.direction = (mesh.points[static_cast<std::size_t>(e.points[1])] -
                     mesh.points[static_cast<std::size_t>(e.points[0])])
                      .normalized();
    out.axis = frames.rotations[static_cast<std::size_t>(e.tet)] * octahedralAxis(e.loop.element);
    out.toLocal = frames.metric[static_cast<std::size_t>(e.tet)];
    net.edges.push_back(out);
  }
  return net;
}
} // namespace mf
