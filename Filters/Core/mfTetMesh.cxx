#include "mfTetMesh.h"

#include "mfError.h"
#include "mfOrientationFilter.h"
#include "mfPredicates.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mf {
namespace {
int popcount4(std::uint8_t m)
{
  return (m & 1) + ((m >> 1) & 1) + ((m >> 2) & 1) + ((m >> 3) & 1);
}

bool lexLess(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  if (a.x() != b.x()) {
    return a.x() < b.x();
  }
  if (a.y() != b.y()) {
    return a.y() < b.y();
  }
  return a.z() < b.z();
}

// One face of one tet, keyed by its sorted point ids, for matching faces between tets.
struct FaceRecord
{
  std::array<int, 3> key;
  int tet;
  int local;
  bool operator<(const FaceRecord& o) const
  {
    return key != o.key ? key < o.key : (tet != o.tet ? tet < o.tet : local < o.local);
  }
};

void buildAdjacency(TetMesh& mesh)
{
  const int nt = mesh.numberOfTets();
  std::vector<FaceRecord> faces;
  faces.reserve(4 * static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 4; ++k) {
      FaceRecord f;
      for (int i = 0; i < 3; ++i) {
        f.key[i] = mesh.tets[t][TetMesh::faceVertices[k][i]];
      }
      std::sort(f.key.begin(), f.key.end());
      f.tet = t;
      f.local = k;
      faces.push_back(f);
    }
  }
  std::sort(faces.begin(), faces.end());
  mesh.neighbors.assign(nt, {{-1, -1, -1, -1}});
  mesh.neighborLocal.assign(nt, {{-1, -1, -1, -1}});
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) {
      ++j;
    }
    if (j - i > 2) {
      std::ostringstream msg;
      msg << "the face (points " << faces[i].key[0] << " " << faces[i].key[1] << " "
          << faces[i].key[2] << ") is shared by " << (j - i) << " cells (" << faces[i].tet << ", "
          << faces[i + 1].tet << ", " << faces[i + 2].tet << (j - i > 3 ? ", ..." : "")
          << "): the mesh is not a manifold";
      throw InputError(msg.str());
    }
    if (j - i == 2) {
      const FaceRecord& a = faces[i];
      const FaceRecord& b = faces[i + 1];
      // A conforming mesh has its two tets on opposite sides of the shared face; the opposite
      // vertex of b must lie strictly outside a's (outward oriented) face.
      const int* fv = TetMesh::faceVertices[a.local];
      const int side = orient3dSign(mesh.vertex(a.tet, fv[0]),
                                    mesh.vertex(a.tet, fv[1]),
                                    mesh.vertex(a.tet, fv[2]),
                                    mesh.vertex(b.tet, b.local));
      if (side <= 0) {
        std::ostringstream msg;
        msg << "cells " << a.tet << " and " << b.tet << " overlap: both lie on the same side of "
            << "their shared face (points " << a.key[0] << " " << a.key[1] << " " << a.key[2]
            << ")";
        throw InputError(msg.str());
      }
      mesh.neighbors[a.tet][a.local] = b.tet;
      mesh.neighbors[b.tet][b.local] = a.tet;
      mesh.neighborLocal[a.tet][a.local] = static_cast<signed char>(b.local);
      mesh.neighborLocal[b.tet][b.local] = static_cast<signed char>(a.local);
    }
    i = j;
  }

  mesh.boundaryFaces.clear();
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 4; ++k) {
      if (mesh.neighbors[t][k] >= 0) {
        continue;
      }
      BoundaryFace f;
      f.tet = t;
      f.local = k;
      for (int i = 0; i < 3; ++i) {
        f.vertices[i] = mesh.tets[t][TetMesh::faceVertices[k][i]];
      }
      const Eigen::Vector3d& a = mesh.points[f.vertices[0]];
      const Eigen::Vector3d n =
        (mesh.points[f.vertices[1]] - a).cross(mesh.points[f.vertices[2]] - a);
      f.normal = n / n.norm();
      mesh.boundaryFaces.push_back(f);
    }
  }

  const int np = mesh.numberOfPoints();
  mesh.vertexTetOffsets.assign(np + 1, 0);
  for (const auto& t : mesh.tets) {
    for (int v : t) {
      ++mesh.vertexTetOffsets[v + 1];
    }
  }
  for (int v = 0; v < np; ++v) {
    mesh.vertexTetOffsets[v + 1] += mesh.vertexTetOffsets[v];
  }
  mesh.vertexTets.assign(mesh.vertexTetOffsets[np], -1);
  std::vector<int> fill(mesh.vertexTetOffsets.begin(), mesh.vertexTetOffsets.end() - 1);
  for (int t = 0; t < nt; ++t) {
    for (int v : mesh.tets[t]) {
      mesh.vertexTets[fill[v]++] = t; // ascending because t ascends
    }
  }
}

void buildGrid(TetMesh& mesh)
{
  TetMesh::LocatorGrid& g = mesh.grid;
  const int nt = mesh.numberOfTets();
  g.lower = mesh.points.front();
  g.upper = mesh.points.front();
  for (const auto& x : mesh.points) {
    g.lower = g.lower.cwiseMin(x);
    g.upper = g.upper.cwiseMax(x);
  }
  // About one cell per tet: a tet's box then meets a handful of cells and a cell lists a handful
  // of tets, so a query costs a few exact tests. Degenerate extents get a single layer.
  const Eigen::Vector3d extent = g.upper - g.lower;
  double volume = 1.0;
  int spanned = 0;
  for (int a = 0; a < 3; ++a) {
    if (extent[a] > 0.0) {
      volume *= extent[a];
      ++spanned;
    }
  }
  const double target = std::max(1, nt);
  const double h = spanned > 0 ? std::pow(volume / target, 1.0 / spanned) : 1.0;
  for (int a = 0; a < 3; ++a) {
    if (extent[a] > 0.0 && h > 0.0) {
      const double n = std::ceil(extent[a] / h);
      g.dims[a] = static_cast<int>(std::min(512.0, std::max(1.0, n)));
      g.inverseCellSize[a] = g.dims[a] / extent[a];
    } else {
      g.dims[a] = 1;
      g.inverseCellSize[a] = 0.0;
    }
  }
  const std::size_t ncells = static_cast<std::size_t>(g.dims[0]) * g.dims[1] * g.dims[2];
  std::vector<std::array<int, 6>> ranges(nt);
  g.cellOffsets.assign(ncells + 1, 0);
  for (int t = 0; t < nt; ++t) {
    Eigen::Vector3d lo = mesh.vertex(t, 0), hi = lo;
    for (int k = 1; k < 4; ++k) {
      lo = lo.cwiseMin(mesh.vertex(t, k));
      hi = hi.cwiseMax(mesh.vertex(t, k));
    }
    auto& r = ranges[t];
    for (int a = 0; a < 3; ++a) {
      r[a] = g.cellCoordinate(lo[a], a);
      r[a + 3] = g.cellCoordinate(hi[a], a);
    }
    for (int k = r[2]; k <= r[5]; ++k) {
      for (int j = r[1]; j <= r[4]; ++j) {
        for (int i = r[0]; i <= r[3]; ++i) {
          ++g.cellOffsets[g.cellIndex(i, j, k) + 1];
        }
      }
    }
  }
  for (std::size_t c = 0; c < ncells; ++c) {
    g.cellOffsets[c + 1] += g.cellOffsets[c];
  }
  g.cellTets.assign(g.cellOffsets[ncells], -1);
  std::vector<int> fill(g.cellOffsets.begin(), g.cellOffsets.end() - 1);
  for (int t = 0; t < nt; ++t) {
    const auto& r = ranges[t];
    for (int k = r[2]; k <= r[5]; ++k) {
      for (int j = r[1]; j <= r[4]; ++j) {
        for (int i = r[0]; i <= r[3]; ++i) {
          g.cellTets[fill[g.cellIndex(i, j, k)]++] = t;
        }
      }
    }
  }
}
} // namespace

int TetMesh::LocatorGrid::cellCoordinate(double x, int axis) const
{
  const double f = (x - lower[axis]) * inverseCellSize[axis];
  if (!(f > 0.0)) {
    return 0;
  }
  if (f >= dims[axis]) {
    return dims[axis] - 1;
  }
  return static_cast<int>(f);
}

TetMesh TetMesh::create(std::vector<Eigen::Vector3d> points, std::vector<std::array<int, 4>> tets)
{
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      std::ostringstream msg;
      msg << "point " << i << " has a non-finite coordinate (" << points[i].x() << ", "
          << points[i].y() << ", " << points[i].z() << ")";
      throw InputError(msg.str());
    }
  }
  TetMesh mesh;
  mesh.inputOrientation.resize(tets.size());
  const int n = static_cast<int>(points.size());
  for (std::size_t c = 0; c < tets.size(); ++c) {
    auto& t = tets[c];
    for (int k = 0; k < 4; ++k) {
      if (t[k] < 0 || t[k] >= n) {
        std::ostringstream msg;
        msg << "cell " << c << " refers to point " << t[k] << ", outside [0, " << n << ")";
        throw InputError(msg.str());
      }
    }
    const int sign = orient3dSign(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
    if (sign == 0) {
      std::ostringstream msg;
      msg << "cell " << c << " (points " << t[0] << " " << t[1] << " " << t[2] << " " << t[3]
          << ") is a degenerate tetrahedron: its volume is exactly zero";
      throw InputError(msg.str());
    }
    if (sign < 0) {
      std::swap(t[2], t[3]);
    }
    mesh.inputOrientation[c] = static_cast<signed char>(sign);
  }
  mesh.points = std::move(points);
  mesh.tets = std::move(tets);
  buildAdjacency(mesh);
  if (!mesh.points.empty()) {
    buildGrid(mesh);
  }
  return mesh;
}

double TetMesh::volume(int tet) const
{
  const Eigen::Vector3d& a = vertex(tet, 0);
  return (vertex(tet, 1) - a).cross(vertex(tet, 2) - a).dot(vertex(tet, 3) - a) / 6.0;
}

Eigen::Matrix<double, 3, 4> TetMesh::barycentricGradients(int tet) const
{
  Eigen::Matrix3d edges;
  const Eigen::Vector3d& a = vertex(tet, 0);
  edges.col(0) = vertex(tet, 1) - a;
  edges.col(1) = vertex(tet, 2) - a;
  edges.col(2) = vertex(tet, 3) - a;
  // lambda_{1..3} = rows of edges^{-1} applied to (x - a); lambda_0 = 1 - sum.
  const Eigen::Matrix3d inv = edges.inverse();
  Eigen::Matrix<double, 3, 4> grads;
  grads.col(1) = inv.row(0).transpose();
  grads.col(2) = inv.row(1).transpose();
  grads.col(3) = inv.row(2).transpose();
  grads.col(0) = -(grads.col(1) + grads.col(2) + grads.col(3));
  return grads;
}

Eigen::Vector4d TetMesh::barycentric(int tet, const Eigen::Vector3d& x) const
{
  const Eigen::Matrix<double, 3, 4> grads = barycentricGradients(tet);
  Eigen::Vector4d lambda;
  const Eigen::Vector3d d = x - vertex(tet, 0);
  for (int k = 1; k < 4; ++k) {
    lambda[k] = grads.col(k).dot(d);
  }
  lambda[0] = 1.0 - lambda[1] - lambda[2] - lambda[3];
  return lambda;
}

std::uint8_t TetMesh::pointSimplex(int tet, const Eigen::Vector3d& x) const
{
  std::uint8_t mask = 0;
  for (int k = 0; k < 4; ++k) {
    const int* fv = faceVertices[k];
    // orient3d > 0: x is on the outer side of face k; < 0: the barycentric coordinate of local
    // vertex k is positive; 0: x lies on the plane of face k.
    const int s =
      orient3dSignFiltered(vertex(tet, fv[0]), vertex(tet, fv[1]), vertex(tet, fv[2]), x);
    if (s > 0) {
      return 0;
    }
    if (s < 0) {
      mask = static_cast<std::uint8_t>(mask | (1u << k));
    }
  }
  return mask;
}

int TetMesh::locate(const Eigen::Vector3d& x, std::uint8_t* simplex) const
{
  if (tets.empty()) {
    return -1;
  }
  for (int a = 0; a < 3; ++a) {
    // Exact: every tet lies in the box, so a point outside it is outside the domain.
    if (!(x[a] >= grid.lower[a] && x[a] <= grid.upper[a])) {
      return -1;
    }
  }
  const int c = grid.cellIndex(
    grid.cellCoordinate(x.x(), 0), grid.cellCoordinate(x.y(), 1), grid.cellCoordinate(x.z(), 2));
  for (int i = grid.cellOffsets[c]; i < grid.cellOffsets[c + 1]; ++i) {
    const int t = grid.cellTets[i];
    const std::uint8_t m = pointSimplex(t, x);
    if (m != 0) {
      if (simplex) {
        *simplex = m;
      }
      return t;
    }
  }
  return -1;
}

int TetMesh::findTet(const Eigen::Vector3d& x) const
{
  std::uint8_t mask = 0;
  const int t = locate(x, &mask);
  return t < 0 ? -1 : preferredTet(t, mask);
}

void TetMesh::locateAll(const Eigen::Vector3d& x, std::vector<int>& result) const
{
  result.clear();
  const int t = locate(x, nullptr);
  if (t < 0) {
    return;
  }
  // Every tet containing x lies in the same grid cell as the one found; the cell lists ascend.
  const int c = grid.cellIndex(
    grid.cellCoordinate(x.x(), 0), grid.cellCoordinate(x.y(), 1), grid.cellCoordinate(x.z(), 2));
  for (int i = grid.cellOffsets[c]; i < grid.cellOffsets[c + 1]; ++i) {
    if (pointSimplex(grid.cellTets[i], x) != 0) {
      result.push_back(grid.cellTets[i]);
    }
  }
}

std::uint8_t TetMesh::translateMask(int tet, std::uint8_t mask, int other) const
{
  std::uint8_t out = 0;
  for (int k = 0; k < 4; ++k) {
    if (mask & (1u << k)) {
      const int g = tets[tet][k];
      for (int j = 0; j < 4; ++j) {
        if (tets[other][j] == g) {
          out = static_cast<std::uint8_t>(out | (1u << j));
        }
      }
    }
  }
  return out;
}

void TetMesh::incidentTets(int tet, std::uint8_t mask, std::vector<int>& result) const
{
  result.clear();
  const int n = popcount4(mask);
  if (n == 4) {
    result.push_back(tet);
    return;
  }
  if (n == 3) {
    const int m = mask == 14 ? 0 : mask == 13 ? 1 : mask == 11 ? 2 : 3;
    result.push_back(tet);
    const int nb = neighbors[tet][m];
    if (nb >= 0) {
      result.push_back(nb);
      std::sort(result.begin(), result.end());
    }
    return;
  }
  int v[2] = {-1, -1};
  int c = 0;
  for (int k = 0; k < 4 && c < 2; ++k) {
    if (mask & (1u << k)) {
      v[c++] = tets[tet][k];
    }
  }
  if (n == 1) {
    result.assign(vertexTets.begin() + vertexTetOffsets[v[0]],
                  vertexTets.begin() + vertexTetOffsets[v[0] + 1]);
    return;
  }
  std::set_intersection(vertexTets.begin() + vertexTetOffsets[v[0]],
                        vertexTets.begin() + vertexTetOffsets[v[0] + 1],
                        vertexTets.begin() + vertexTetOffsets[v[1]],
                        vertexTets.begin() + vertexTetOffsets[v[1] + 1],
                        std::back_inserter(result));
}

int TetMesh::faceNormalLexSign(int tet, int k) const
{
  const int* fv = faceVertices[k];
  const Eigen::Vector3d& a = vertex(tet, fv[0]);
  const Eigen::Vector3d& b = vertex(tet, fv[1]);
  const Eigen::Vector3d& c = vertex(tet, fv[2]);
  // n = (b - a) x (c - a). Its component along axis i is the 2D orientation of the face
  // projected on the other two axes (j, l) = (i+1, i+2), evaluated exactly.
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const int l = (i + 2) % 3;
    const int s = orient2dSign(a[j], a[l], b[j], b[l], c[j], c[l]);
    if (s != 0) {
      return s;
    }
  }
  return 1; // unreachable for a non-degenerate face
}

bool TetMesh::geometricallyPrecedes(int a, int b) const
{
  std::array<Eigen::Vector3d, 4> pa, pb;
  for (int k = 0; k < 4; ++k) {
    pa[k] = vertex(a, k);
    pb[k] = vertex(b, k);
  }
  std::sort(pa.begin(), pa.end(), lexLess);
  std::sort(pb.begin(), pb.end(), lexLess);
  for (int k = 0; k < 4; ++k) {
    if (lexLess(pa[k], pb[k])) {
      return true;
    }
    if (lexLess(pb[k], pa[k])) {
      return false;
    }
  }
  return a < b;
}

int TetMesh::preferredTet(int tet, std::uint8_t mask) const
{
  const int n = popcount4(mask);
  if (n == 4) {
    return tet;
  }
  if (n == 3) {
    const int m = mask == 14 ? 0 : mask == 13 ? 1 : mask == 11 ? 2 : 3;
    if (faceNormalLexSign(tet, m) < 0) {
      return tet;
    }
    const int nb = neighbors[tet][m];
    return nb >= 0 ? nb : tet;
  }
  // An edge or a vertex: test its star (without allocating: merge the sorted vertex stars).
  int v[2] = {-1, -1};
  int c = 0;
  for (int k = 0; k < 4 && c < 2; ++k) {
    if (mask & (1u << k)) {
      v[c++] = tets[tet][k];
    }
  }
  const int* a = vertexTets.data() + vertexTetOffsets[v[0]];
  const int* aEnd = vertexTets.data() + vertexTetOffsets[v[0] + 1];
  const int* b = n == 2 ? vertexTets.data() + vertexTetOffsets[v[1]] : nullptr;
  const int* bEnd = n == 2 ? vertexTets.data() + vertexTetOffsets[v[1] + 1] : nullptr;
  int fallback = -1;
  while (a != aEnd) {
    if (b) {
      if (b == bEnd) {
        break;
      }
      if (*b < *a) {
        ++b;
        continue;
      }
      if (*a < *b) {
        ++a;
        continue;
      }
    }
    const int r = *a++;
    const std::uint8_t rm = translateMask(tet, mask, r);
    bool inside = true;
    for (int k = 0; k < 4 && inside; ++k) {
      // Faces of r containing the simplex are those opposite the vertices not in it.
      if (!(rm & (1u << k)) && faceNormalLexSign(r, k) > 0) {
        inside = false;
      }
    }
    if (inside) {
      return r;
    }
    if (fallback < 0 || geometricallyPrecedes(r, fallback)) {
      fallback = r;
    }
  }
  return fallback >= 0 ? fallback : tet;
}
} // namespace mf
