#include "mfMeshingInput.h"

#include "mfError.h"
#include "mfPredicates.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <tuple>

namespace mf {
namespace {
using Vec = Eigen::Vector3d;

// Exact sign of the 2D orientation of (u, v, w) projected along axis k (coordinate k dropped):
// orient3d of the projections lifted into the plane x_k = 0, against u lifted to x_k = 1. The
// lifted points are exact copies of input coordinates, so the sign is exact.
int orient2d(const Vec& u, const Vec& v, const Vec& w, int k)
{
  Vec a = u, b = v, c = w;
  a[k] = b[k] = c[k] = 0.0;
  Vec d = a;
  d[k] = 1.0;
  return orient3dSign(a, b, c, d);
}

// An axis along which the (non-degenerate) triangle projects to a non-degenerate one.
int projectionAxis(const Vec& a, const Vec& b, const Vec& c)
{
  for (int k = 0; k < 3; ++k) {
    if (orient2d(a, b, c, k) != 0) {
      return k;
    }
  }
  return -1;
}

bool degenerate(const Vec& a, const Vec& b, const Vec& c)
{
  return projectionAxis(a, b, c) < 0;
}

// Collinear r on the closed segment [p, q] (projected along k).
bool onSegment(const Vec& p, const Vec& q, const Vec& r, int k)
{
  for (int i = 0; i < 3; ++i) {
    if (i != k && (r[i] < std::min(p[i], q[i]) || r[i] > std::max(p[i], q[i]))) {
      return false;
    }
  }
  return true;
}

// Closed segments [p, q] and [r, s] in the plane (projected along k) meet.
bool segmentsMeet2d(const Vec& p, const Vec& q, const Vec& r, const Vec& s, int k)
{
  const int d1 = orient2d(p, q, r, k), d2 = orient2d(p, q, s, k);
  const int d3 = orient2d(r, s, p, k), d4 = orient2d(r, s, q, k);
  if (d1 * d2 < 0 && d3 * d4 < 0) {
    return true;
  }
  return (d1 == 0 && onSegment(p, q, r, k)) || (d2 == 0 && onSegment(p, q, s, k)) ||
         (d3 == 0 && onSegment(r, s, p, k)) || (d4 == 0 && onSegment(r, s, q, k));
}

// The closed segment [p, q] meets the closed, non-degenerate triangle (a, b, c).
bool segmentMeetsTriangle(const Vec& p, const Vec& q, const Vec& a, const Vec& b, const Vec& c)
{
  const int sp = orient3dSign(a, b, c, p), sq = orient3dSign(a, b, c, q);
  if (sp == sq && sp != 0) {
    return false;
  }
  if (sp == 0 && sq == 0) {
    // In the triangle's plane: an endpoint inside, or the segment crosses an edge.
    const int k = projectionAxis(a, b, c);
    const int o = orient2d(a, b, c, k);
    auto inside = [&](const Vec& x) {
      return orient2d(a, b, x, k) * o >= 0 && orient2d(b, c, x, k) * o >= 0 &&
             orient2d(c, a, x, k) * o >= 0;
    };
    return inside(p) || inside(q) || segmentsMeet2d(p, q, a, b, k) ||
           segmentsMeet2d(p, q, b, c, k) || segmentsMeet2d(p, q, c, a, k);
  }
  // The segment meets the plane in one point; the line pq passes through the closed triangle iff
  // it passes no edge on the outer side (the three signs are not of mixed strict sign).
  const int s1 = orient3dSign(p, q, a, b), s2 = orient3dSign(p, q, b, c),
            s3 = orient3dSign(p, q, c, a);
  const bool positive = s1 > 0 || s2 > 0 || s3 > 0, negative = s1 < 0 || s2 < 0 || s3 < 0;
  return !(positive && negative);
}

struct Triangle
{
  std::array<int, 3> v; ///< canonical point ids
  int polygon;
};

// Two triangles of different polygons meet beyond what they share. Two closed triangles meet iff
// an edge of one meets the other (the ends of their intersection lie on edges). With a shared
// vertex only the opposite edges can reach further; with a shared edge only a coplanar fold onto
// the same side can.
bool trianglesIntersect(const std::vector<Vec>& x, const Triangle& s, const Triangle& t)
{
  int shared = 0;
  int sOnly[3], tOnly[3];
  int ns = 0, nt = 0;
  for (int i = 0; i < 3; ++i) {
    const bool inT = std::find(t.v.begin(), t.v.end(), s.v[i]) != t.v.end();
    shared += inT;
    if (!inT)
      sOnly[ns++] = s.v[i];
    if (std::find(s.v.begin(), s.v.end(), t.v[i]) == s.v.end())
      tOnly[nt++] = t.v[i];
  }
  const Vec &a = x[s.v[0]], &b = x[s.v[1]], &c = x[s.v[2]];
  const Vec &d = x[t.v[0]], &e = x[t.v[1]], &f = x[t.v[2]];
  if (shared == 3) {
    return true; // the same triangle twice
  }
  if (shared == 2) {
    int u = -1, w = -1;
    for (int i = 0; i < 3; ++i) {
      if (s.v[i] != sOnly[0]) {
        (u < 0 ? u : w) = s.v[i];
      }
    }
    if (orient3dSign(x[u], x[w], x[sOnly[0]], x[tOnly[0]]) != 0) {
      return false;
    }
    const int k = projectionAxis(a, b, c);
    return orient2d(x[u], x[w], x[sOnly[0]], k) == orient2d(x[u], x[w], x[tOnly[0]], k);
  }
  if (shared == 1) {
    return segmentMeetsTriangle(x[sOnly[0]], x[sOnly[1]], d, e, f) ||
           segmentMeetsTriangle(x[tOnly[0]], x[tOnly[1]], a, b, c);
  }
  return segmentMeetsTriangle(a, b, d, e, f) || segmentMeetsTriangle(b, c, d, e, f) ||
         segmentMeetsTriangle(c, a, d, e, f) || segmentMeetsTriangle(d, e, a, b, c) ||
         segmentMeetsTriangle(e, f, a, b, c) || segmentMeetsTriangle(f, d, a, b, c);
}

// Point ids with identical coordinates mapped to the smallest of them.
std::vector<int> canonicalIds(const std::vector<Vec>& points)
{
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int i, int j) {
    const Vec &p = points[i], &q = points[j];
    return std::tie(p[0], p[1], p[2], i) < std::tie(q[0], q[1], q[2], j);
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> canonical(points.size());
  for (std::size_t r = 0; r < order.size(); ++r) {
    const bool same = r > 0 && points[order[r]] == points[order[r - 1]];
    canonical[order[r]] = same ? canonical[order[r - 1]] : order[r];
  }
  return canonical;
}

// Candidate pairs from a uniform grid of cells about the size of a triangle (a sweep along one
// axis tested O(n^1.5) pairs: 13 s for a 360,000-triangle sphere). A pair is tested in the one
// cell that holds the lower corner of the intersection of its two bounding boxes.
void findIntersections(const std::vector<Vec>& x,
                       const std::vector<Triangle>& triangles,
                       std::size_t maxReported,
                       SurfaceDefects& defects)
{
  const std::size_t n = triangles.size();
  std::vector<Vec> lo(n), hi(n);
  Vec all0 = Vec::Constant(INFINITY), all1 = Vec::Constant(-INFINITY);
  double size = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = x[triangles[i].v[0]].cwiseMin(x[triangles[i].v[1]]).cwiseMin(x[triangles[i].v[2]]);
    hi[i] = x[triangles[i].v[0]].cwiseMax(x[triangles[i].v[1]]).cwiseMax(x[triangles[i].v[2]]);
    all0 = all0.cwiseMin(lo[i]);
    all1 = all1.cwiseMax(hi[i]);
    size += (hi[i] - lo[i]).maxCoeff() / static_cast<double>(n);
  }
  const Vec extent = all1 - all0;
  std::array<long long, 3> dims;
  for (double cell = std::max(size, 1e-300);; cell *= 2.0) {
    for (int k = 0; k < 3; ++k) {
      dims[k] = std::max(1LL, static_cast<long long>(std::min(1048576.0, extent[k] / cell)));
    }
    if (static_cast<double>(dims[0]) * dims[1] * dims[2] <= 4.0 * n + 64.0) {
      break;
    }
  }
  auto coordinate = [&](double v, int k) {
    if (!(extent[k] > 0.0)) {
      return 0LL; // a flat surface: one layer of cells (and no division by zero)
    }
    const double c = std::floor((v - all0[k]) / extent[k] * static_cast<double>(dims[k]));
    return static_cast<long long>(std::max(0.0, std::min(static_cast<double>(dims[k] - 1), c)));
  };
  auto cellOf = [&](const Vec& p) {
    return (coordinate(p[2], 2) * dims[1] + coordinate(p[1], 1)) * dims[0] + coordinate(p[0], 0);
  };
  // Cell lists in compressed rows: count, then fill.
  const std::size_t cells = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  std::vector<std::size_t> offsets(cells + 1, 0);
  std::vector<std::size_t> members;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    if (pass == 1) {
      members.resize(offsets[cells]);
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (long long cz = coordinate(lo[i][2], 2); cz <= coordinate(hi[i][2], 2); ++cz)
        for (long long cy = coordinate(lo[i][1], 1); cy <= coordinate(hi[i][1], 1); ++cy)
          for (long long cx = coordinate(lo[i][0], 0); cx <= coordinate(hi[i][0], 0); ++cx) {
            const std::size_t c = static_cast<std::size_t>((cz * dims[1] + cy) * dims[0] + cx);
            if (pass == 0)
              ++offsets[c + 1];
            else
              members[fill[c]++] = i;
          }
    }
    if (pass == 0) {
      std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    }
  }
  for (std::size_t c = 0; c < cells; ++c) {
    for (std::size_t a = offsets[c]; a < offsets[c + 1]; ++a) {
      for (std::size_t b = a + 1; b < offsets[c + 1]; ++b) {
        const std::size_t i = members[a], j = members[b];
        const Triangle &s = triangles[i], &t = triangles[j];
        if (s.polygon == t.polygon || (lo[j].array() > hi[i].array()).any() ||
            (lo[i].array() > hi[j].array()).any() ||
            cellOf(lo[i].cwiseMax(lo[j])) != static_cast<long long>(c) ||
            !trianglesIntersect(x, s, t)) {
          continue;
        }
        ++defects.intersectionCount;
        if (defects.intersections.size() < maxReported) {
          defects.intersections.push_back(
            {std::min(s.polygon, t.polygon), std::max(s.polygon, t.polygon)});
        }
      }
    }
  }
  std::sort(defects.intersections.begin(), defects.intersections.end());
}

std::string point(const Vec& p)
{
  std::ostringstream s;
  s.precision(6);
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}
} // namespace

void requireMeshableExtent(const Vec& lower, const Vec& upper, const std::string& what)
{
  const double scale = std::max(lower.cwiseAbs().maxCoeff(), upper.cwiseAbs().maxCoeff());
  const Vec side = upper - lower;
  for (int k = 0; k < 3; ++k) {
    std::ostringstream msg;
    msg << what << ": axis " << k << " has [" << lower[k] << ", " << upper[k] << "]";
    if (!std::isfinite(lower[k]) || !std::isfinite(upper[k])) {
      throw InputError(msg.str() + ", not finite");
    }
    if (!(side[k] > 0.0)) {
      throw InputError(msg.str() + "; every side must have a positive length");
    }
    if (side[k] < 1e-30 || side[k] > 1e30 || scale > 1e30) {
      throw InputError(msg.str() + "; sides and coordinates must lie within [1e-30, 1e30] (the "
                                   "exact predicates under- or overflow beyond)");
    }
    if (side[k] < 1e-9 * scale) {
      throw InputError(msg.str() + ", a side below 1e-9 of its coordinates' magnitude " +
                       std::to_string(scale) + ": too few distinct doubles inside to mesh it");
    }
    if (side[k] < 1e-6 * side.maxCoeff()) {
      throw InputError(msg.str() + ", a side below 1e-6 of the longest (" +
                       std::to_string(side.maxCoeff()) + "): too thin to mesh");
    }
  }
}

SurfaceDefects findSurfaceDefects(const std::vector<Vec>& points,
                                  const std::vector<std::vector<int>>& polygons,
                                  std::size_t maxReported)
{
  SurfaceDefects defects;
  const std::vector<int> id = canonicalIds(points);
  std::vector<Triangle> triangles;
  std::vector<std::array<int, 2>> edges;
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const std::vector<int>& poly = polygons[f];
    const int n = static_cast<int>(poly.size());
    bool area = false, repeated = false;
    for (int k = 0; k < n; ++k) {
      const int a = id.at(poly[k]), b = id.at(poly[(k + 1) % n]);
      repeated = repeated || a == b;
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
    for (int k = 1; k + 1 < n; ++k) {
      const Triangle t{{id[poly[0]], id[poly[k]], id[poly[k + 1]]}, static_cast<int>(f)};
      // A fan of a polygon with collinear vertices has flat triangles: they cover nothing.
      if (!degenerate(points[t.v[0]], points[t.v[1]], points[t.v[2]])) {
        triangles.push_back(t);
        area = true;
      }
    }
    if (!area || repeated) {
      defects.degeneratePolygons.push_back(static_cast<int>(f));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
      ++j;
    if ((j - i) % 2 == 1 && edges[i][0] != edges[i][1]) {
      defects.openEdges.push_back(edges[i]);
    }
    i = j;
  }
  if (defects.degeneratePolygons.empty() && defects.openEdges.empty()) {
    findIntersections(points, triangles, maxReported, defects);
  }
  return defects;
}

void requireClosedSurface(const std::vector<Vec>& points,
                          const std::vector<std::vector<int>>& polygons)
{
  const SurfaceDefects d = findSurfaceDefects(points, polygons);
  std::ostringstream msg;
  if (!d.degeneratePolygons.empty()) {
    msg << "the surface has zero-area polygons (collinear or repeated vertices): "
        << d.degeneratePolygons.size() << ", e.g. polygon " << d.degeneratePolygons[0] << " at "
        << point(points[polygons[d.degeneratePolygons[0]][0]]);
    throw InputError(msg.str());
  }
  if (!d.openEdges.empty()) {
    Vec lo = Vec::Constant(INFINITY), hi = Vec::Constant(-INFINITY);
    for (const auto& e : d.openEdges) {
      for (int v : e) {
        lo = lo.cwiseMin(points[v]);
        hi = hi.cwiseMax(points[v]);
      }
    }
    msg << "the surface is not closed: " << d.openEdges.size()
        << " boundary edges (on one polygon only) within " << point(lo) << " - " << point(hi)
        << ", e.g. the edge from point " << d.openEdges[0][0] << " "
        << point(points[d.openEdges[0][0]]) << " to point " << d.openEdges[0][1] << " "
        << point(points[d.openEdges[0][1]]);
    throw InputError(msg.str());
  }
  if (d.intersectionCount > 0) {
    msg << "the surface intersects itself: " << d.intersectionCount
        << " pairs of faces meet beyond a shared vertex or edge, e.g.";
    for (std::size_t i = 0; i < d.intersections.size(); ++i) {
      const auto& p = d.intersections[i];
      msg << (i ? "," : "") << " faces " << p[0] << " and " << p[1] << " near "
          << point(points[polygons[p[0]][0]]);
    }
    throw InputError(msg.str());
  }
}
} // namespace mf
