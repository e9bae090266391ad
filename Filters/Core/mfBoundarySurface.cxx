#include "mfBoundarySurface.h"

#include "mfError.h"
#include "mfSphericalHarmonics.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mf {
namespace {
// Closest point of triangle (a, b, c) to p, by the Voronoi regions of its vertices, edges and face
// (barycentric tests; exact enough for a distance, which is all it is used for).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

bool lexLess(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  for (int k = 0; k < 3; ++k) {
    if (a[k] != b[k])
      return a[k] < b[k];
  }
  return false;
}

// Sign-normalised normal: the first nonzero component positive (a line, not a direction).
Eigen::Vector3d canonicalLine(Eigen::Vector3d n)
{
  for (int k = 0; k < 3; ++k) {
    if (n[k] != 0) {
      if (n[k] < 0)
        n = -n;
      break;
    }
  }
  return n;
}

// The part of triangle (a, b, c) inside the closed box (Sutherland-Hodgman against its six
// planes); its area.
double clippedArea(const std::array<Eigen::Vector3d, 3>& T, const Eigen::AlignedBox3d& box)
{
  std::vector<Eigen::Vector3d> poly(T.begin(), T.end()), next;
  for (int a = 0; a < 3 && !poly.empty(); ++a)
    for (int side = 0; side < 2 && !poly.empty(); ++side) {
      const double bound = side == 0 ? box.min()[a] : box.max()[a];
      auto inside = [&](const Eigen::Vector3d& p) {
        return side == 0 ? p[a] >= bound : p[a] <= bound;
      };
      next.clear();
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Eigen::Vector3d& p = poly[i];
        const Eigen::Vector3d& q = poly[(i + 1) % poly.size()];
        const bool pin = inside(p), qin = inside(q);
        if (pin)
          next.push_back(p);
        if (pin != qin) {
          const double t = (bound - p[a]) / (q[a] - p[a]);
          Eigen::Vector3d x = p + t * (q - p);
          x[a] = bound;
          next.push_back(x);
        }
      }
      poly.swap(next);
    }
  if (poly.size() < 3)
    return 0;
  Eigen::Vector3d twice = Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i + 1 < poly.size(); ++i)
    twice += (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]);
  return 0.5 * twice.norm();
}

// Length of the part of segment (p, q) inside the closed box (Liang-Barsky); -1 when it misses.
double clippedLength(const Eigen::Vector3d& p,
                     const Eigen::Vector3d& q,
                     const Eigen::AlignedBox3d& box)
{
  double t0 = 0, t1 = 1;
  const Eigen::Vector3d d = q - p;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (p[a] < box.min()[a] || p[a] > box.max()[a])
        return -1;
      continue;
    }
    double ta = (box.min()[a] - p[a]) / d[a], tb = (box.max()[a] - p[a]) / d[a];
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1)
      return -1;
  }
  return (t1 - t0) * d.norm();
}

} // namespace

std::vector<BoundaryNormals> maskBoundaryNormals(const VoxelGrid& g,
                                                 const std::vector<unsigned char>& mask)
{
  std::vector<BoundaryNormals> out(static_cast<std::size_t>(g.voxelCount()));
  for (long long v = 0; v < g.voxelCount(); ++v) {
    if (!mask[v])
      continue;
    const auto c = voxelIjk(g, v);
    BoundaryNormals& bn = out[v];
    for (int a = 0; a < 3; ++a) {
      const bool lo = c[a] == 0 || !mask[v - voxelStride(g, a)];
      const bool hi = c[a] + 1 == g.dims[a] || !mask[v + voxelStride(g, a)];
      if (lo || hi)
        bn.n[bn.count++] = Eigen::Vector3d::Unit(a);
    }
  }
  return out;
}

BoundarySurface::BoundarySurface(std::vector<std::array<Eigen::Vector3d, 3>> triangles,
                                 const FeatureEdgeOptions& featureOptions,
                                 const std::vector<Eigen::Vector3d>& insidePoints)
{
  auto d = std::make_shared<Data>();
  d->triangles = std::move(triangles);
  Eigen::AlignedBox3d box;
  d->normals.resize(d->triangles.size());
  double meanEdge = 0;
  for (std::size_t t = 0; t < d->triangles.size(); ++t) {
    const auto& T = d->triangles[t];
    const Eigen::Vector3d c = (T[1] - T[0]).cross(T[2] - T[0]);
    const double len = c.norm();
    if (!(T[0].allFinite() && T[1].allFinite() && T[2].allFinite()) || !(len > 0)) {
      std::ostringstream msg;
      msg << "boundary surface: triangle " << t << " (" << T[0].transpose() << "; "
          << T[1].transpose() << "; " << T[2].transpose() << ") is "
          << (len > 0 ? "not finite" : "degenerate (zero area)");
      throw InputError(msg.str());
    }
    d->normals[t] = canonicalLine(c / len);
    for (const auto& p : T)
      box.extend(p);
    meanEdge += (T[1] - T[0]).norm() + (T[2] - T[1]).norm() + (T[0] - T[2]).norm();
  }
  if (d->triangles.empty()) {
    this->D = std::move(d);
    return;
  }
  d->featureOptions = featureOptions; // classifyFeatureEdges validates it
  d->features = classifyFeatureEdges(d->triangles, featureOptions, insidePoints);
  meanEdge /= 3.0 * static_cast<double>(d->triangles.size());
  // Cells about two mean edges wide, at most 64 per axis.
  const Eigen::Vector3d ext = box.sizes();
  d->cell = std::max(2 * meanEdge, ext.maxCoeff() / 64);
  if (!(d->cell > 0))
    d->cell = 1;
  d->lower = box.min();
  for (int a = 0; a < 3; ++a)
    d->cells[a] = std::max(1, static_cast<int>(std::ceil(ext[a] / d->cell)) + 1);
  const long long nc = static_cast<long long>(d->cells[0]) * d->cells[1] * d->cells[2];
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(nc));
  for (std::size_t t = 0; t < d->triangles.size(); ++t) {
    Eigen::AlignedBox3d tb;
    for (const auto& p : d->triangles[t])
      tb.extend(p);
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] =
        std::clamp(static_cast<int>((tb.min()[a] - d->lower[a]) / d->cell), 0, d->cells[a] - 1);
      hi[a] =
        std::clamp(static_cast<int>((tb.max()[a] - d->lower[a]) / d->cell), 0, d->cells[a] - 1);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          lists[i + d->cells[0] * (j + static_cast<long long>(d->cells[1]) * k)].push_back(
            static_cast<int>(t));
  }
  d->cellStart.assign(static_cast<std::size_t>(nc + 1), 0);
  for (long long c = 0; c < nc; ++c)
    d->cellStart[c + 1] = d->cellStart[c] + static_cast<int>(lists[c].size());
  d->cellItems.reserve(static_cast<std::size_t>(d->cellStart[nc]));
  for (const auto& l : lists)
    d->cellItems.insert(d->cellItems.end(), l.begin(), l.end());
  this->D = std::move(d);
}

const FeatureEdges& BoundarySurface::features() const
{
  static const FeatureEdges none;
  return this->D ? this->D->features : none;
}

std::vector<std::pair<int, double>> BoundarySurface::pieces(const Eigen::AlignedBox3d& box) const
{
  std::vector<std::pair<int, double>> out;
  std::vector<int> candidates;
  if (this->empty())
    return out;
  const Data& d = *this->D;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    const double l = std::floor((box.min()[a] - d.lower[a]) / d.cell);
    const double h = std::floor((box.max()[a] - d.lower[a]) / d.cell);
    if (h < 0 || l > d.cells[a] - 1)
      return out;
    lo[a] = static_cast<int>(std::max(0.0, l));
    hi[a] = static_cast<int>(std::min<double>(d.cells[a] - 1, h));
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const long long c = i + d.cells[0] * (j + static_cast<long long>(d.cells[1]) * k);
        candidates.insert(candidates.end(),
                          d.cellItems.begin() + d.cellStart[c],
                          d.cellItems.begin() + d.cellStart[c + 1]);
      }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (int t : candidates) {
    const auto& T = d.triangles[static_cast<std::size_t>(t)];
    Eigen::AlignedBox3d tb;
    for (const auto& p : T)
      tb.extend(p);
    if (tb.intersects(box))
      out.emplace_back(t, clippedArea(T, box));
  }
  return out;
}

const FeatureEdgeOptions& BoundarySurface::featureOptions() const
{
  static const FeatureEdgeOptions defaults;
  return this->D ? this->D->featureOptions : defaults;
}

BoundaryNormals BoundarySurface::roundedNormals(const Eigen::Vector3d& centre) const
{
  BoundaryNormals out;
  if (this->empty() || !(this->D->featureOptions.roundingWidth > 0))
    return out;
  const Data& d = *this->D;
  const double half = 0.5 * d.featureOptions.roundingWidth;
  const Eigen::AlignedBox3d box(centre.array() - half, centre.array() + half);
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  SH9 target = SH9::Zero();
  double totalArea = 0;
  std::vector<int> inside; // the triangles with area in the box
  for (const auto& [t, area] : this->pieces(box)) {
    if (!(area > 0))
      continue;
    const Eigen::Vector3d& n = d.normals[static_cast<std::size_t>(t)];
    tensor += area * n * n.transpose();
    target += area * shBasis(n);
    totalArea += area;
    inside.push_back(t);
  }
  if (inside.empty())
    return out;
  // Normals that nearly cancel in band 4 (a small ball inside the box) fix no frame: their sum is
  // a small fraction of what one line's harmonics would give (|Y(n)| = sqrt(9 / (4 pi)) for every
  // n; a fillet between two faces keeps about half of it, a ball almost none).
  constexpr double kMinimumAlignment = 0.3;
  if (target.norm() < kMinimumAlignment * totalArea * std::sqrt(9 / (4 * 3.14159265358979323846)))
    return out;
  // The turn: the largest angle between two of the lines, from the one farthest from their mean
  // line (the diameter of an arc of normals, as a feature edge's two faces' angle).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor);
  const Eigen::Vector3d mean = eig.eigenvectors().col(2).normalized();
  auto farthestFrom = [&](const Eigen::Vector3d& n, double* cosine) {
    int far = inside.front();
    *cosine = 1;
    for (int t : inside) {
      const double c = std::abs(n.dot(d.normals[static_cast<std::size_t>(t)]));
      if (c < *cosine) {
        *cosine = c;
        far = t;
      }
    }
    return d.normals[static_cast<std::size_t>(far)];
  };
  double turn = 1;
  farthestFrom(farthestFrom(mean, &turn), &turn);
  const double minCos = std::cos(d.featureOptions.featureAngle * 3.14159265358979323846 / 180);
  if (turn > minCos + kFeatureCosineTie)
    return out; // one smooth normal
  // Three seeds: the sum of a few lines' harmonics is far from the variety (SH-FACTS s4).
  const Eigen::Matrix3d R = projectOctahedral(target, 3).rotation.toRotationMatrix();
  out.count = 2;
  out.n[0] = R.col(0);
  out.n[1] = R.col(1);
  out.n[2] = R.col(2);
  return out;
}

BoundaryNormals BoundarySurface::boxNormals(const Eigen::AlignedBox3d& box) const
{
  BoundaryNormals out;
  if (this->empty())
    return out;
  const Data& d = *this->D;
  const FeatureEdges& f = d.features;
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  int corner = -1, edge = -1;
  double edgeLength = -1;
  // Whether every piece inside has the same normal (a planar face: then it is the normal, exactly).
  bool planar = true;
  int first = -1;
  for (const auto& [t, area] : this->pieces(box)) {
    const Eigen::Vector3d& n = d.normals[static_cast<std::size_t>(t)];
    tensor += area * n * n.transpose();
    if (area > 0) {
      planar = planar && (first < 0 || n == d.normals[static_cast<std::size_t>(first)]);
      first = first < 0 ? t : first;
    }
    for (int k = 0; k < 3; ++k) {
      const int v = f.triangles[static_cast<std::size_t>(t)][k];
      const int c = f.cornerIndex(v);
      if (c >= 0 && box.contains(f.points[static_cast<std::size_t>(v)]) &&
          (corner < 0 || v < f.corners[corner]))
        corner = c;
      const int e = f.triangleEdges[static_cast<std::size_t>(t)][k];
      if (!f.edges[static_cast<std::size_t>(e)].isFeature())
        continue;
      const auto& ev = f.edges[static_cast<std::size_t>(e)].vertices;
      const double len = clippedLength(
        f.points[static_cast<std::size_t>(ev[0])], f.points[static_cast<std::size_t>(ev[1])], box);
      if (len >= 0 && (len > edgeLength || (len == edgeLength && e < edge))) {
        edgeLength = len;
        edge = e;
      }
    }
  }
  if (corner >= 0)
    edge = f.cornerEdges[static_cast<std::size_t>(corner)];
  if (edge >= 0) {
    const auto& faces = f.edges[static_cast<std::size_t>(edge)].faces;
    out.count = 2;
    out.n[0] = d.normals[static_cast<std::size_t>(faces[0])];
    out.n[1] = d.normals[static_cast<std::size_t>(faces[1])];
    if (lexLess(out.n[1], out.n[0])) // an order independent of the triangle ids
      std::swap(out.n[0], out.n[1]);
    return out;
  }
  if (tensor.trace() > 0) {
    out.count = 1;
    if (planar) {
      out.n[0] = d.normals[static_cast<std::size_t>(first)];
    } else {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor);
      out.n[0] = canonicalLine(eig.eigenvectors().col(2).normalized());
    }
  }
  return out;
}

BoundarySurface meshBoundarySurface(const TetMesh& mesh, const FeatureEdgeOptions& features)
{
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  std::vector<Eigen::Vector3d> inside;
  triangles.reserve(mesh.boundaryFaces.size());
  inside.reserve(mesh.boundaryFaces.size());
  for (const BoundaryFace& f : mesh.boundaryFaces) {
    triangles.push_back({{mesh.points[static_cast<std::size_t>(f.vertices[0])],
                          mesh.points[static_cast<std::size_t>(f.vertices[1])],
                          mesh.points[static_cast<std::size_t>(f.vertices[2])]}});
    inside.push_back(mesh.vertex(f.tet, f.local));
  }
  return BoundarySurface(std::move(triangles), features, inside);
}

Eigen::AlignedBox3d voxelBox(const VoxelGrid& g, long long v)
{
  const Eigen::Vector3d c = voxelCentre(g, v);
  const Eigen::Vector3d half = (0.5 + 1e-6) * g.spacing;
  return Eigen::AlignedBox3d(c - half, c + half);
}

template<class Visit, class Limit>
void BoundarySurface::searchShells(const Eigen::Vector3d& x, Visit visit, Limit limit) const
{
  const Data& d = *this->D;
  // Every unvisited triangle lies in cells at Chebyshev index > k after shell k, hence farther
  // than k * cell - (distance from x to its cell: 0 inside the grid, else `outside`). The
  // triangles were bucketed by truncating (p - lower) / cell, which can put a vertex an ulp
  // outside its cell's box: the bounds are loosened by `slack` so that a tie is never pruned.
  const double slack = 1e-9 * d.cell;
  int home[3];
  double outside = 0;
  for (int a = 0; a < 3; ++a) {
    const double u = (x[a] - d.lower[a]) / d.cell;
    const int c = static_cast<int>(std::floor(u));
    home[a] = std::clamp(c, 0, d.cells[a] - 1);
    if (u < 0)
      outside = std::max(outside, -u * d.cell);
    if (u > d.cells[a])
      outside = std::max(outside, (u - d.cells[a]) * d.cell);
  }
  auto visitCell = [&](int i, int j, int l) {
    const long long c = i + d.cells[0] * (j + static_cast<long long>(d.cells[1]) * l);
    if (d.cellStart[c] == d.cellStart[c + 1])
      return;
    const double bound = limit();
    if (bound < 0)
      return;
    // A cell whose box is farther than the limit holds no triangle within it.
    const int ijl[3] = {i, j, l};
    double gap2 = 0;
    for (int a = 0; a < 3; ++a) {
      const double lo = d.lower[a] + ijl[a] * d.cell;
      const double gap = std::max({0.0, lo - x[a], x[a] - lo - d.cell});
      gap2 += gap * gap;
    }
    if (std::sqrt(gap2) > bound + slack)
      return;
    for (int s = d.cellStart[c]; s < d.cellStart[c + 1]; ++s)
      visit(d.cellItems[s]);
  };
  const int maxShell = std::max({d.cells[0], d.cells[1], d.cells[2]});
  for (int k = 0; k <= maxShell; ++k) {
    // The shell's cells inside the grid, O(k^2) of them: a row off the shell's j and l faces
    // has only its two end cells on it.
    const int l0 = std::max(0, home[2] - k), l1 = std::min(d.cells[2] - 1, home[2] + k);
    const int j0 = std::max(0, home[1] - k), j1 = std::min(d.cells[1] - 1, home[1] + k);
    const int i0 = std::max(0, home[0] - k), i1 = std::min(d.cells[0] - 1, home[0] + k);
    for (int l = l0; l <= l1; ++l)
      for (int j = j0; j <= j1; ++j) {
        if (std::abs(l - home[2]) == k || std::abs(j - home[1]) == k) {
          for (int i = i0; i <= i1; ++i)
            visitCell(i, j, l);
        } else {
          if (home[0] - k >= 0)
            visitCell(home[0] - k, j, l);
          if (home[0] + k < d.cells[0])
            visitCell(home[0] + k, j, l);
        }
      }
    if (limit() + slack < k * d.cell - outside)
      return;
  }
}

BoundaryNormals BoundarySurface::nearestNormals(const Eigen::Vector3d& x,
                                                double tieTolerance,
                                                double* distance) const
{
  BoundaryNormals out;
  if (this->empty())
    return out;
  const Data& d = *this->D;
  struct Hit
  {
    double d;
    int t;
  };
  std::vector<Hit> hits;
  double best = std::numeric_limits<double>::infinity();
  searchShells(
    x,
    [&](int t) {
      const auto& T = d.triangles[t];
      const double e = (closestOnTriangle(x, T[0], T[1], T[2]) - x).norm();
      if (e <= best + tieTolerance) {
        hits.push_back({e, t});
        best = std::min(best, e);
      }
    },
    [&] { return best + tieTolerance; });
  // Keep ties, order them independently of the triangle order, merge near-parallel normals.
  std::vector<Hit> ties;
  for (const Hit& h : hits) {
    if (h.d <= best + tieTolerance)
      ties.push_back(h);
  }
  std::sort(ties.begin(), ties.end(), [&](const Hit& a, const Hit& b) {
    if (a.d != b.d)
      return a.d < b.d;
    return lexLess(d.normals[a.t], d.normals[b.t]);
  });
  const double cos30 = 0.86602540378443864676;
  for (const Hit& h : ties) {
    const Eigen::Vector3d& n = d.normals[h.t];
    bool merged = false;
    for (int k = 0; k < out.count; ++k)
      merged = merged || std::abs(out.n[k].dot(n)) > cos30;
    if (!merged && out.count < 3)
      out.n[out.count++] = n;
  }
  if (distance)
    *distance = best;
  return out;
}

bool BoundarySurface::within(const Eigen::Vector3d& x, double r) const
{
  if (this->empty())
    return false;
  const Data& d = *this->D;
  bool found = false;
  searchShells(
    x,
    [&](int t) {
      if (!found) {
        const auto& T = d.triangles[t];
        found = (closestOnTriangle(x, T[0], T[1], T[2]) - x).norm() <= r;
      }
    },
    [&] { return found ? -1.0 : r; }); // a negative limit: found, nothing more to visit
  return found;
}

const char* layerName(BoundaryVoxelOptions::Layer layer)
{
  return layer == BoundaryVoxelOptions::Layer::SurfaceCrossing ? "crossing" : "neighbour";
}

BoundaryVoxelOptions::Layer layerFromName(const std::string& name)
{
  if (name == "crossing")
    return BoundaryVoxelOptions::Layer::SurfaceCrossing;
  if (name == "neighbour")
    return BoundaryVoxelOptions::Layer::MaskedNeighbour;
  throw InputError("boundary voxels: '" + name + "' is neither 'crossing' nor 'neighbour'");
}

void BoundaryVoxelOptions::validate() const
{
  if (!(this->maxBlend >= 0 && this->maxBlend <= 90)) {
    std::ostringstream msg;
    msg << "boundary normals: the largest blend angle must be in [0, 90] degrees, got "
        << this->maxBlend;
    throw InputError(msg.str());
  }
}

BoundaryNormals blendedBoundaryNormals(const BoundarySurface& surface,
                                       const Eigen::AlignedBox3d& box,
                                       const Eigen::Vector3d& centre,
                                       double maxBlend,
                                       bool nearestWhenMissed,
                                       double tieTolerance)
{
  BoundaryNormals bn = surface.boxNormals(box);
  if (bn.count == 1) {
    const BoundaryNormals rounded = surface.roundedNormals(centre);
    if (rounded.count == 2)
      return rounded;
  }
  const bool crossed = bn.count > 0;
  if (bn.count >= 2 || (!crossed && !nearestWhenMissed) || (crossed && maxBlend >= 90))
    return bn; // a feature, no boundary, or the mean whatever it blends
  const BoundaryNormals near = surface.nearestNormals(centre, tieTolerance);
  // |cos| of the largest blend angle: below it the mean is too far from the nearest face.
  const double minCos = std::cos(maxBlend * 3.14159265358979323846 / 180);
  if (!crossed || std::abs(bn.n[0].dot(near.n[0])) < minCos) {
    bn.count = std::min(near.count, 1);
    bn.n[0] = near.n[0];
  }
  return bn;
}

std::vector<BoundaryNormals> surfaceBoundaryNormals(const VoxelGrid& g,
                                                    const std::vector<unsigned char>& mask,
                                                    const BoundarySurface& surface,
                                                    const BoundaryVoxelOptions& options,
                                                    const ParallelFor& parallelFor)
{
  std::vector<BoundaryNormals> out(static_cast<std::size_t>(g.voxelCount()));
  options.validate();
  const bool neighbour = options.layer == BoundaryVoxelOptions::Layer::MaskedNeighbour;
  const double tie = 1e-6 * g.spacing.minCoeff();
  const ParallelFor pf = parallelFor ? parallelFor : threadParallelFor();
  BlockLoop blocks(pf, g.voxelCount());
  blocks.run([&](long long b, long long e) {
    for (long long v = b; v < e; ++v) {
      if (!mask[static_cast<std::size_t>(v)] || (neighbour && !isBoundaryVoxel(g, mask, v)))
        continue;
      out[static_cast<std::size_t>(v)] = blendedBoundaryNormals(
        surface, voxelBox(g, v), voxelCentre(g, v), options.maxBlend, neighbour, tie);
    }
  });
  // A MaskedNeighbour voxel must get a normal even if the surface is degenerate around it.
  for (long long v = 0; neighbour && v < g.voxelCount(); ++v) {
    if (isBoundaryVoxel(g, mask, v) && out[static_cast<std::size_t>(v)].count == 0)
      throw InputError("boundary surface: no triangle found near boundary " + voxelName(g, v));
  }
  return out;
}

} // namespace mf
