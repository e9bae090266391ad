#include "mfBoundarySurface.h"

#include "mfError.h"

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

BoundarySurface::BoundarySurface(std::vector<std::array<Eigen::Vector3d, 3>> triangles)
  : Triangles(std::move(triangles))
{
  Eigen::AlignedBox3d box;
  this->Normals.resize(this->Triangles.size());
  double meanEdge = 0;
  for (std::size_t t = 0; t < this->Triangles.size(); ++t) {
    const auto& T = this->Triangles[t];
    const Eigen::Vector3d c = (T[1] - T[0]).cross(T[2] - T[0]);
    const double len = c.norm();
    if (!(T[0].allFinite() && T[1].allFinite() && T[2].allFinite()) || !(len > 0)) {
      std::ostringstream msg;
      msg << "boundary surface: triangle " << t << " (" << T[0].transpose() << "; "
          << T[1].transpose() << "; " << T[2].transpose() << ") is "
          << (len > 0 ? "not finite" : "degenerate (zero area)");
      throw InputError(msg.str());
    }
    this->Normals[t] = canonicalLine(c / len);
    for (const auto& p : T)
      box.extend(p);
    meanEdge += (T[1] - T[0]).norm() + (T[2] - T[1]).norm() + (T[0] - T[2]).norm();
  }
  if (this->Triangles.empty())
    return;
  meanEdge /= 3.0 * static_cast<double>(this->Triangles.size());
  // Cells about two mean edges wide, at most 64 per axis.
  const Eigen::Vector3d ext = box.sizes();
  this->Cell = std::max(2 * meanEdge, ext.maxCoeff() / 64);
  if (!(this->Cell > 0))
    this->Cell = 1;
  this->Lower = box.min();
  for (int a = 0; a < 3; ++a)
    this->Cells[a] = std::max(1, static_cast<int>(std::ceil(ext[a] / this->Cell)) + 1);
  const long long nc = static_cast<long long>(this->Cells[0]) * this->Cells[1] * this->Cells[2];
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(nc));
  for (std::size_t t = 0; t < this->Triangles.size(); ++t) {
    Eigen::AlignedBox3d tb;
    for (const auto& p : this->Triangles[t])
      tb.extend(p);
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::clamp(
        static_cast<int>((tb.min()[a] - this->Lower[a]) / this->Cell), 0, this->Cells[a] - 1);
      hi[a] = std::clamp(
        static_cast<int>((tb.max()[a] - this->Lower[a]) / this->Cell), 0, this->Cells[a] - 1);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          lists[i + this->Cells[0] * (j + static_cast<long long>(this->Cells[1]) * k)].push_back(
            static_cast<int>(t));
  }
  this->CellStart.assign(static_cast<std::size_t>(nc + 1), 0);
  for (long long c = 0; c < nc; ++c)
    this->CellStart[c + 1] = this->CellStart[c] + static_cast<int>(lists[c].size());
  this->CellItems.reserve(static_cast<std::size_t>(this->CellStart[nc]));
  for (const auto& l : lists)
    this->CellItems.insert(this->CellItems.end(), l.begin(), l.end());
}

BoundaryNormals BoundarySurface::nearestNormals(const Eigen::Vector3d& x,
                                                double tieTolerance,
                                                double* distance) const
{
  BoundaryNormals out;
  if (this->Triangles.empty())
    return out;
  // Search shells of cells around x's (clamped) cell. After shell k, every unvisited triangle
  // lies entirely in cells at Chebyshev index > k, hence farther than k * Cell - (distance from x
  // to its cell, which is 0 inside the grid or measured by `outside`).
  int home[3];
  double outside = 0;
  for (int a = 0; a < 3; ++a) {
    const double u = (x[a] - this->Lower[a]) / this->Cell;
    const int c = static_cast<int>(std::floor(u));
    home[a] = std::clamp(c, 0, this->Cells[a] - 1);
    if (u < 0)
      outside = std::max(outside, -u * this->Cell);
    if (u > this->Cells[a])
      outside = std::max(outside, (u - this->Cells[a]) * this->Cell);
  }
  struct Hit
  {
    double d;
    int t;
  };
  std::vector<Hit> hits;
  double best = std::numeric_limits<double>::infinity();
  const int maxShell = std::max({this->Cells[0], this->Cells[1], this->Cells[2]});
  for (int k = 0; k <= maxShell; ++k) {
    for (int dk = -k; dk <= k; ++dk)
      for (int dj = -k; dj <= k; ++dj)
        for (int di = -k; di <= k; ++di) {
          if (std::max({std::abs(di), std::abs(dj), std::abs(dk)}) != k)
            continue;
          const int i = home[0] + di, j = home[1] + dj, l = home[2] + dk;
          if (i < 0 || j < 0 || l < 0 || i >= this->Cells[0] || j >= this->Cells[1] ||
              l >= this->Cells[2])
            continue;
          const long long c = i + this->Cells[0] * (j + static_cast<long long>(this->Cells[1]) * l);
          for (int s = this->CellStart[c]; s < this->CellStart[c + 1]; ++s) {
            const int t = this->CellItems[s];
            const auto& T = this->Triangles[t];
            const double d = (closestOnTriangle(x, T[0], T[1], T[2]) - x).norm();
            if (d <= best + tieTolerance) {
              hits.push_back({d, t});
              best = std::min(best, d);
            }
          }
        }
    if (best + tieTolerance < k * this->Cell - outside)
      break;
  }
  // Keep ties, order them independently of the triangle order, merge near-parallel normals.
  std::vector<Hit> ties;
  for (const Hit& h : hits) {
    if (h.d <= best + tieTolerance)
      ties.push_back(h);
  }
  std::sort(ties.begin(), ties.end(), [&](const Hit& a, const Hit& b) {
    if (a.d != b.d)
      return a.d < b.d;
    return lexLess(this->Normals[a.t], this->Normals[b.t]);
  });
  const double cos30 = 0.86602540378443864676;
  for (const Hit& h : ties) {
    const Eigen::Vector3d& n = this->Normals[h.t];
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

std::vector<BoundaryNormals> surfaceBoundaryNormals(const VoxelGrid& g,
                                                    const std::vector<unsigned char>& mask,
                                                    const BoundarySurface& surface,
                                                    const ParallelFor& parallelFor)
{
  std::vector<BoundaryNormals> out(static_cast<std::size_t>(g.voxelCount()));
  const double tie = 1e-6 * g.spacing.minCoeff();
  const ParallelFor pf = parallelFor ? parallelFor : threadParallelFor();
  BlockLoop blocks(pf, g.voxelCount());
  blocks.run([&](long long b, long long e) {
    for (long long v = b; v < e; ++v) {
      if (isBoundaryVoxel(g, mask, v))
        out[v] = surface.nearestNormals(voxelCentre(g, v), tie);
    }
  });
  // A boundary voxel must get a normal even if the surface is degenerate around it.
  for (long long v = 0; v < g.voxelCount(); ++v) {
    if (isBoundaryVoxel(g, mask, v) && out[v].count == 0)
      throw InputError("boundary surface: no triangle found near boundary " + voxelName(g, v));
  }
  return out;
}

} // namespace mf
