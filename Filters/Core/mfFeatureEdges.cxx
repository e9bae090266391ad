#include "mfFeatureEdges.h"

#include "mfError.h"
#include "mfPredicates.h"
#include "mfSingularities.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

namespace mf {
namespace {
constexpr double kPi = 3.14159265358979323846;

bool lexLess(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  for (int k = 0; k < 3; ++k) {
    if (a[k] != b[k])
      return a[k] < b[k];
  }
  return false;
}

std::string pointText(const Eigen::Vector3d& p)
{
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

// Welds the soup's points by exact equality; ids follow the lexicographic order of the points, so
// they do not depend on the triangle order.
void weld(const std::vector<std::array<Eigen::Vector3d, 3>>& soup, FeatureEdges& out)
{
  std::vector<std::pair<int, int>> refs; // (triangle, corner)
  refs.reserve(3 * soup.size());
  for (std::size_t t = 0; t < soup.size(); ++t)
    for (int k = 0; k < 3; ++k)
      refs.emplace_back(static_cast<int>(t), k);
  auto at = [&](const std::pair<int, int>& r) -> const Eigen::Vector3d& {
    return soup[static_cast<std::size_t>(r.first)][r.second];
  };
  std::sort(
    refs.begin(), refs.end(), [&](const auto& a, const auto& b) { return lexLess(at(a), at(b)); });
  out.triangles.assign(soup.size(), {{-1, -1, -1}});
  for (std::size_t i = 0; i < refs.size(); ++i) {
    if (i == 0 || at(refs[i - 1]) != at(refs[i]))
      out.points.push_back(at(refs[i]));
    out.triangles[static_cast<std::size_t>(refs[i].first)][refs[i].second] =
      static_cast<int>(out.points.size()) - 1;
  }
}

// Orients every triangle outward: by its inside point when given, else by propagation across
// manifold edges and the sign of each component's volume.
void orient(const std::vector<Eigen::Vector3d>& inside,
            const std::vector<std::vector<std::pair<int, bool>>>& edgeFaces,
            FeatureEdges& out)
{
  const std::size_t nt = out.triangles.size();
  auto P = [&](int v) -> const Eigen::Vector3d& { return out.points[static_cast<std::size_t>(v)]; };
  if (!inside.empty()) {
    for (std::size_t t = 0; t < nt; ++t) {
      auto& T = out.triangles[t];
      const int s = orient3dSign(P(T[0]), P(T[1]), P(T[2]), inside[t]);
      if (s == 0) {
        throw InputError("boundary surface: the inside point " + pointText(inside[t]) +
                         " of triangle " + std::to_string(t) + " lies on its plane");
      }
      if (s > 0) // the normal points into the solid
        std::swap(T[1], T[2]);
    }
    return;
  }
  // Faces across each manifold edge; flip[t] relative to its component's first face.
  std::vector<std::vector<int>> adjacent(nt);
  for (const auto& faces : edgeFaces) {
    if (faces.size() != 2)
      continue;
    adjacent[static_cast<std::size_t>(faces[0].first)].push_back(faces[1].first);
    adjacent[static_cast<std::size_t>(faces[1].first)].push_back(faces[0].first);
  }
  // Whether triangle t runs along edge (a, b) as a -> b.
  auto runs = [&](int t, int a, int b) {
    const auto& T = out.triangles[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k)
      if (T[k] == a && T[(k + 1) % 3] == b)
        return true;
    return false;
  };
  std::vector<int> component(nt, -1);
  for (std::size_t seed = 0; seed < nt; ++seed) {
    if (component[seed] >= 0)
      continue;
    std::vector<int> members{static_cast<int>(seed)}, stack{static_cast<int>(seed)};
    component[seed] = static_cast<int>(seed);
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      const auto& T = out.triangles[static_cast<std::size_t>(t)];
      for (int u : adjacent[static_cast<std::size_t>(t)]) {
        // The shared edge, as t runs it; u must run it the other way.
        int a = -1, b = -1;
        for (int k = 0; k < 3; ++k) {
          const int x = T[k], y = T[(k + 1) % 3];
          const auto& U = out.triangles[static_cast<std::size_t>(u)];
          if (std::count(U.begin(), U.end(), x) && std::count(U.begin(), U.end(), y)) {
            a = x;
            b = y;
          }
        }
        const bool consistent = runs(u, b, a);
        if (component[static_cast<std::size_t>(u)] >= 0) {
          if (!consistent) {
            throw InputError("boundary surface: not orientable across the edge " + pointText(P(a)) +
                             " - " + pointText(P(b)));
          }
          continue;
        }
        if (!consistent)
          std::swap(out.triangles[static_cast<std::size_t>(u)][1],
                    out.triangles[static_cast<std::size_t>(u)][2]);
        component[static_cast<std::size_t>(u)] = static_cast<int>(seed);
        members.push_back(u);
        stack.push_back(u);
      }
    }
    // Outward: positive enclosed volume (sum of a . (b x c) relative to the component's first
    // point).
    const Eigen::Vector3d o = P(out.triangles[seed][0]);
    double volume = 0;
    for (int t : members) {
      const auto& T = out.triangles[static_cast<std::size_t>(t)];
      volume += (P(T[0]) - o).dot((P(T[1]) - o).cross(P(T[2]) - o));
    }
    if (volume < 0)
      for (int t : members)
        std::swap(out.triangles[static_cast<std::size_t>(t)][1],
                  out.triangles[static_cast<std::size_t>(t)][2]);
  }
}
} // namespace

void FeatureEdgeOptions::validate() const
{
  if (!(this->featureAngle >= 1 && this->featureAngle <= 89)) {
    std::ostringstream msg;
    msg << "feature angle must be in [1, 89] degrees; got " << this->featureAngle;
    throw InputError(msg.str());
  }
  if (!(std::isfinite(this->roundingWidth) && this->roundingWidth >= 0)) {
    std::ostringstream msg;
    msg << "rounding width must be a finite length >= 0; got " << this->roundingWidth;
    throw InputError(msg.str());
  }
}

int FeatureEdges::count(FeatureKind kind) const
{
  return static_cast<int>(std::count_if(this->edges.begin(),
                                        this->edges.end(),
                                        [kind](const SurfaceEdge& e) { return e.kind == kind; }));
}

int FeatureEdges::pointId(const Eigen::Vector3d& p) const
{
  const auto it = std::lower_bound(this->points.begin(), this->points.end(), p, lexLess);
  return it != this->points.end() && *it == p ? static_cast<int>(it - this->points.begin()) : -1;
}

int FeatureEdges::edgeId(int a, int b) const
{
  const std::array<int, 2> key{{std::min(a, b), std::max(a, b)}};
  const auto it = std::lower_bound(
    this->edges.begin(), this->edges.end(), key, [](const SurfaceEdge& e, const auto& k) {
      return e.vertices < k;
    });
  return it != this->edges.end() && it->vertices == key ? static_cast<int>(it - this->edges.begin())
                                                        : -1;
}

int FeatureEdges::cornerIndex(int v) const
{
  const auto it = std::lower_bound(this->corners.begin(), this->corners.end(), v);
  return it != this->corners.end() && *it == v ? static_cast<int>(it - this->corners.begin()) : -1;
}

std::array<Eigen::Vector3d, 2> orthonormalPair(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  // (a + b) and (a - b) are orthogonal for unit a, b; rotating them by 45 degrees back gives the
  // pair nearest to (a, b) in the Frobenius norm (the polar factor of [a b]).
  if (a.dot(b) == 0)
    return {{a, b}}; // exactly, rather than rounded through the bisectors
  const Eigen::Vector3d u = (a + b).normalized(), w = (a - b).normalized();
  const double s = std::sqrt(0.5);
  return {{s * (u + w), s * (u - w)}};
}

Eigen::Matrix3d orthonormalFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const auto pair = orthonormalPair(a, b);
  Eigen::Matrix3d R;
  R << pair[0], pair[1], pair[0].cross(pair[1]);
  return R;
}

FeatureEdges classifyFeatureEdges(const std::vector<std::array<Eigen::Vector3d, 3>>& triangles,
                                  const FeatureEdgeOptions& options,
                                  const std::vector<Eigen::Vector3d>& insidePoints)
{
  options.validate();
  if (!insidePoints.empty() && insidePoints.size() != triangles.size()) {
    throw InputError("boundary surface: " + std::to_string(insidePoints.size()) +
                     " inside points for " + std::to_string(triangles.size()) + " triangles");
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& T = triangles[t];
    const bool finite = T[0].allFinite() && T[1].allFinite() && T[2].allFinite() &&
                        (insidePoints.empty() || insidePoints[t].allFinite());
    if (!finite || !((T[1] - T[0]).cross(T[2] - T[0]).norm() > 0)) {
      throw InputError("boundary surface: triangle " + std::to_string(t) + " " + pointText(T[0]) +
                       " " + pointText(T[1]) + " " + pointText(T[2]) + " is " +
                       (finite ? "degenerate (zero area)" : "not finite"));
    }
  }
  FeatureEdges out;
  weld(triangles, out);
  const std::size_t nt = out.triangles.size();
  // Edges, sorted by vertex pair; the faces of each with their direction along it.
  std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> edgeMap;
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = out.triangles[t][k], b = out.triangles[t][(k + 1) % 3];
      edgeMap[{std::min(a, b), std::max(a, b)}].emplace_back(static_cast<int>(t), a < b);
    }
  std::vector<std::vector<std::pair<int, bool>>> edgeFaces;
  edgeFaces.reserve(edgeMap.size());
  for (const auto& e : edgeMap)
    edgeFaces.push_back(e.second);
  orient(insidePoints, edgeFaces, out);
  auto P = [&](int v) -> const Eigen::Vector3d& { return out.points[static_cast<std::size_t>(v)]; };
  out.faceNormals.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& T = out.triangles[t];
    out.faceNormals[t] = (P(T[1]) - P(T[0])).cross(P(T[2]) - P(T[0])).normalized();
  }
  out.triangleEdges.assign(nt, {{-1, -1, -1}});
  const double cosFeature = std::cos(options.featureAngle * kPi / 180);
  const double cosKnife = std::cos(135 * kPi / 180);
  int id = 0;
  for (const auto& entry : edgeMap) {
    SurfaceEdge e;
    e.vertices = {{entry.first.first, entry.first.second}};
    const auto& faces = entry.second;
    for (const auto& f : faces) {
      const auto& T = out.triangles[static_cast<std::size_t>(f.first)];
      for (int k = 0; k < 3; ++k) {
        const int a = T[k], b = T[(k + 1) % 3];
        if (std::min(a, b) == e.vertices[0] && std::max(a, b) == e.vertices[1])
          out.triangleEdges[static_cast<std::size_t>(f.first)][k] = id;
      }
    }
    if (faces.size() != 2) {
      e.kind = FeatureKind::Irregular;
      e.faces = {{faces[0].first, faces.size() > 1 ? faces[1].first : -1}};
    } else {
      e.faces = {
        {std::min(faces[0].first, faces[1].first), std::max(faces[0].first, faces[1].first)}};
      const Eigen::Vector3d& n1 = out.faceNormals[static_cast<std::size_t>(e.faces[0])];
      const Eigen::Vector3d& n2 = out.faceNormals[static_cast<std::size_t>(e.faces[1])];
      const double theta = std::atan2(n1.cross(n2).norm(), n1.dot(n2));
      // Exact side of the second face's far vertex relative to the first face's plane: behind it
      // (inside the solid) means a convex edge.
      const auto& T1 = out.triangles[static_cast<std::size_t>(e.faces[0])];
      const auto& T2 = out.triangles[static_cast<std::size_t>(e.faces[1])];
      int far = -1;
      for (int v : T2)
        if (v != e.vertices[0] && v != e.vertices[1])
          far = v;
      const int side = orient3dSign(P(T1[0]), P(T1[1]), P(T1[2]), P(far));
      const double c = n1.dot(n2);
      // Coplanar faces: flat (same normal) or folded onto each other (opposite normals).
      e.dihedral = side < 0   ? 180 - theta * 180 / kPi
                   : side > 0 ? 180 + theta * 180 / kPi
                   : c > 0    ? 180
                              : 0;
      if (side == 0)
        e.kind = c > 0 ? FeatureKind::Smooth : FeatureKind::Knife;
      else if (c > cosFeature + kFeatureCosineTie)
        e.kind = FeatureKind::Smooth;
      else if (c < cosKnife)
        e.kind = FeatureKind::Knife;
      else
        e.kind = side < 0 ? FeatureKind::Convex : FeatureKind::Concave;
    }
    if (e.isFeature())
      out.featureEdges.push_back(id);
    out.edges.push_back(e);
    ++id;
  }
  // Corners: three or more feature edges at a point.
  std::vector<std::vector<int>> incident(out.points.size());
  for (int f : out.featureEdges)
    for (int v : out.edges[static_cast<std::size_t>(f)].vertices)
      incident[static_cast<std::size_t>(v)].push_back(f);
  for (std::size_t v = 0; v < incident.size(); ++v) {
    if (incident[v].size() < 3)
      continue;
    out.corners.push_back(static_cast<int>(v));
    // The corner takes the frame of one of its edges; the tets or voxels along each of its edges
    // take that edge's frame. Where one edge is in between (a 135-degree chamfer meeting a cap at
    // 90), the cap edges' frames are 45 degrees apart and the chamfer's halfway: a corner fixed by
    // a cap edge would meet the other cap edge's frames at 45 degrees, a tie between two
    // matchings, and shed curves there. So the edge whose frame is nearest to all the others' (the
    // largest worst trace); among equals (every edge at a corner of right angles) the one whose
    // dihedral is nearest to 90 or 270, then the lowest id.
    std::vector<Eigen::Matrix3d> frames;
    for (int f : incident[v]) {
      const SurfaceEdge& e = out.edges[static_cast<std::size_t>(f)];
      frames.push_back(orthonormalFrame(out.faceNormals[static_cast<std::size_t>(e.faces[0])],
                                        out.faceNormals[static_cast<std::size_t>(e.faces[1])]));
    }
    auto worstTrace = [&](std::size_t i) {
      double worst = 3;
      for (const Eigen::Matrix3d& other : frames) {
        double trace = 3;
        nearestOctahedral(frames[i].transpose() * other, &trace);
        worst = std::min(worst, trace);
      }
      return worst;
    };
    auto offRight = [&](int f) {
      const double d = out.edges[static_cast<std::size_t>(f)].dihedral;
      return std::min(std::abs(d - 90), std::abs(d - 270));
    };
    int best = incident[v][0];
    double bestTrace = worstTrace(0);
    for (std::size_t i = 0; i < incident[v].size(); ++i) {
      const int f = incident[v][i];
      const double trace = worstTrace(i);
      if (trace > bestTrace + 1e-12 ||
          (std::abs(trace - bestTrace) <= 1e-12 && offRight(f) < offRight(best))) {
        best = f;
        bestTrace = std::max(bestTrace, trace); // the running maximum: ties do not drift down
      }
    }
    out.cornerEdges.push_back(best);
  }
  return out;
}
} // namespace mf
