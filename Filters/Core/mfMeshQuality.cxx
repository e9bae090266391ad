#include "mfMeshQuality.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <sstream>

namespace mf {
namespace {
struct UnionFind
{
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i)
  {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
  int sets()
  {
    int n = 0;
    for (std::size_t i = 0; i < parent.size(); ++i)
      n += find(static_cast<int>(i)) == static_cast<int>(i);
    return n;
  }
};
} // namespace

MeshQuality meshQuality(const TetMesh& mesh)
{
  MeshQuality q;
  UnionFind tets(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (int n : mesh.neighbors[t]) {
      if (n >= 0)
        tets.join(static_cast<int>(t), n);
    }
  }
  q.components = tets.sets();
  // Boundary faces sharing an edge belong to one surface.
  const std::size_t nf = mesh.boundaryFaces.size();
  UnionFind faces(nf);
  std::vector<std::array<int, 3>> edges; // (smaller point, larger point, face)
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& v = mesh.boundaryFaces[f].vertices;
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f)});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 1; i < edges.size(); ++i) {
    if (edges[i][0] == edges[i - 1][0] && edges[i][1] == edges[i - 1][1])
      faces.join(edges[i][2], edges[i - 1][2]);
  }
  q.boundarySurfaces = faces.sets();
  std::vector<char> used(mesh.points.size(), 0);
  for (const auto& t : mesh.tets) {
    for (int v : t)
      used[v] = 1;
  }
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (!used[i]) {
      q.firstUnusedPoint = q.unusedPoints == 0 ? static_cast<long long>(i) : q.firstUnusedPoint;
      ++q.unusedPoints;
    }
  }
  return q;
}

std::vector<std::string> meshQualityWarnings(const MeshQuality& q)
{
  std::vector<std::string> lines;
  if (q.components > 1) {
    std::ostringstream s;
    s << "the mesh has " << q.components
      << " connected components (tets joined through faces); each is a domain of its own";
    lines.push_back(s.str());
  }
  if (q.cavities() > 0) {
    std::ostringstream s;
    s << "the mesh has " << q.cavities()
      << " cavities (inner boundary surfaces); the frames align to them as to the outer boundary";
    lines.push_back(s.str());
  }
  if (q.unusedPoints > 0) {
    std::ostringstream s;
    s << q.unusedPoints << " points are used by no tet (the first is point " << q.firstUnusedPoint
      << ")";
    lines.push_back(s.str());
  }
  return lines;
}
} // namespace mf
