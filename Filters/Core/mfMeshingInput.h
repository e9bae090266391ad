#ifndef mfMeshingInput_h
#define mfMeshingInput_h
// What TetGen must not be given: it crashed (segfault, no error code) on a self-intersecting
// surface and on a box of side 1e-100, and answered an open surface with no tets at all. These
// checks run before the mesher and name the defect: the box or surface extent, zero-area
// polygons, boundary edges of an open surface, and pairs of faces that intersect. Every
// geometric decision is an exact orient3d sign (mfPredicates); two faces may share a vertex or
// an edge, anything more is an intersection (touching and coplanar overlap included).
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace mf {
/// Throws InputError unless the axis-aligned box [lower, upper] (of a box to mesh, or the bounds
/// of a surface, named by `what`) can be meshed: finite coordinates, every side positive, sides
/// within [1e-30, 1e30] (the exact predicates' products stay inside double range), every side at
/// least 1e-9 of the largest coordinate magnitude (points inside stay distinguishable) and at
/// least 1e-6 of the longest side (TetGen's tolerance is 1e-8 of it).
void requireMeshableExtent(const Eigen::Vector3d& lower,
                           const Eigen::Vector3d& upper,
                           const std::string& what);

struct SurfaceDefects
{
  /// Polygons of zero area (all their vertices on one line, exactly), or with a repeated vertex.
  std::vector<int> degeneratePolygons;
  /// Edges (point ids) on an odd number of polygons: the boundary of an open surface.
  std::vector<std::array<int, 2>> openEdges;
  /// Pairs of polygon ids that meet beyond a shared vertex or edge (the first maxReported).
  std::vector<std::array<int, 2>> intersections;
  /// All intersecting pairs found (intersections holds at most maxReported of them).
  long long intersectionCount = 0;
};

/// The defects of a polygon surface (point ids index `points`; points with identical coordinates
/// count as one). The intersection search runs only on a surface with no degenerate polygon and
/// no open edge. Polygons with more than three vertices are split into a fan of triangles.
SurfaceDefects findSurfaceDefects(const std::vector<Eigen::Vector3d>& points,
                                  const std::vector<std::vector<int>>& polygons,
                                  std::size_t maxReported = 5);

/// Throws InputError describing the defects (with point and polygon ids and coordinates) unless
/// the surface is closed and free of self-intersections.
void requireClosedSurface(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<std::vector<int>>& polygons);
} // namespace mf

#endif
