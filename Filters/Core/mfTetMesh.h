#ifndef mfTetMesh_h
#define mfTetMesh_h
// The tetrahedral domain as the kernel sees it: double-precision points and tets whose vertex
// order has been normalised to positive orientation (orient3d(v0, v1, v2, v3) > 0, i.e. the
// positive VTK_TETRA convention). Input tets of either orientation are accepted; a tet of exactly
// zero volume (by the exact predicate) is rejected. Cell ids are preserved: tets[i] is input cell
// i.
//
// create() also builds the combinatorial structure the walk and the transport need: face
// adjacency, the boundary faces with outward normals, the tets around every point, and a uniform
// grid of tet bounding boxes for point location. Every containment decision is an exact orient3d
// sign; the grid only narrows down the candidates.
//
// Simplices inside a tet are given as a 4-bit mask of its local vertices ("local mask"): 15 is the
// tet itself, three bits a face, two an edge, one a vertex. A point x lies in the relative interior
// of exactly one simplex of a tet whose closure contains it: the one spanned by the local vertices
// whose barycentric coordinate at x is positive (pointSimplex()).
//
// Tie-break rule (MATH.md section 3: results must not depend on cell order). Where a point, or a
// piece of a segment, lies on a face, edge or vertex shared by several tets, the preferred tet is
// the one that contains the point (piece) translated by eps * d for all small enough eps > 0, with
// the symbolic direction d = (1, delta, delta^2), 0 < delta << 1 infinitesimal. Such a translate
// lies in the interior of exactly one tet when the simplex is inside the domain, because no face
// normal n can have n . d = 0 (lexicographic sign of n: sign(n_x), else sign(n_y), else sign(n_z),
// each an exact orient3d). Only on the domain boundary can the translate leave the mesh; then the
// preferred tet is the smallest one in a geometric order: compare the tets' vertex coordinates,
// each tet's four vertices sorted lexicographically by (x, y, z), as sequences (ties, possible only
// with duplicated points, go to the smaller cell id). Neither rule looks at cell ids or at the
// order of vertices inside a cell.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace mf {
/// A face of exactly one tet: part of the domain boundary.
struct BoundaryFace
{
  int tet = -1;   ///< the tet that owns the face
  int local = -1; ///< the face is opposite local vertex `local` of `tet`
  /// Point ids ordered so that (v1 - v0) x (v2 - v0) points out of the domain.
  std::array<int, 3> vertices{{-1, -1, -1}};
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(); ///< unit outward normal
};

struct TetMesh
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 4>> tets;
  /// +1 where the input cell was positively oriented, -1 where two vertices were swapped.
  std::vector<signed char> inputOrientation;

  /// neighbors[t][k]: the tet sharing the face opposite local vertex k of tet t; -1 on the
  /// boundary.
  std::vector<std::array<int, 4>> neighbors;
  /// neighborLocal[t][k]: the local index, in neighbors[t][k], of the vertex opposite the shared
  /// face (so neighbors[n][neighborLocal[t][k]] == t); -1 on the boundary.
  std::vector<std::array<signed char, 4>> neighborLocal;
  /// Faces with no neighbour, in the order (tet, local) ascending.
  std::vector<BoundaryFace> boundaryFaces;
  /// The tets incident to point v are vertexTets[vertexTetOffsets[v] .. vertexTetOffsets[v + 1]),
  /// ascending.
  std::vector<int> vertexTetOffsets;
  std::vector<int> vertexTets;

  /// Uniform grid over the bounding box of the points; cell c lists (ascending) every tet whose
  /// bounding box meets it. Internal to location, exposed for the walk and for diagnostics.
  struct LocatorGrid
  {
    Eigen::Vector3d lower = Eigen::Vector3d::Zero(); ///< bounding box of all points
    Eigen::Vector3d upper = Eigen::Vector3d::Zero();
    Eigen::Vector3d inverseCellSize = Eigen::Vector3d::Zero();
    std::array<int, 3> dims{{0, 0, 0}};
    std::vector<int> cellOffsets; ///< size dims[0] * dims[1] * dims[2] + 1
    std::vector<int> cellTets;

    /// Cell coordinate of x along an axis, clamped to the grid. Monotone in x (IEEE rounding is),
    /// which is what makes the bounding-box registration conservative.
    int cellCoordinate(double x, int axis) const;
    int cellIndex(int i, int j, int k) const { return (k * dims[1] + j) * dims[0] + i; }
  };
  LocatorGrid grid;

  /// Outward-oriented faces: face k (opposite local vertex k) is (faceVertices[k][0..2]) with
  /// (v1 - v0) x (v2 - v0) pointing away from local vertex k.
  static constexpr int faceVertices[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

  /// Validates and normalises: every coordinate finite, every index in range, no repeated vertex,
  /// no exactly degenerate tet; then builds the adjacency and the locator. Throws mf::InputError
  /// naming the first bad point or cell, also for a face shared by more than two tets and for two
  /// tets on the same side of their shared face (overlapping cells).
  static TetMesh create(std::vector<Eigen::Vector3d> points, std::vector<std::array<int, 4>> tets);

  int numberOfPoints() const { return static_cast<int>(points.size()); }
  int numberOfTets() const { return static_cast<int>(tets.size()); }
  const Eigen::Vector3d& vertex(int tet, int local) const { return points[tets[tet][local]]; }

  /// Signed volume of a (normalised, hence positive) tet.
  double volume(int tet) const;
  /// Barycentric coordinates of x in a tet (floating point; sum to 1).
  Eigen::Vector4d barycentric(int tet, const Eigen::Vector3d& x) const;
  /// Gradients of the four barycentric coordinates (constant in the tet), as columns.
  Eigen::Matrix<double, 3, 4> barycentricGradients(int tet) const;

  // ---- exact point location -----------------------------------------------------------------
  /// The local mask of the simplex of `tet` whose relative interior contains x (exact), or 0 if x
  /// is outside the closed tet.
  std::uint8_t pointSimplex(int tet, const Eigen::Vector3d& x) const;
  /// Whether the closed tet contains x (exact).
  bool contains(int tet, const Eigen::Vector3d& x) const { return pointSimplex(tet, x) != 0; }
  /// Some tet whose closure contains x, or -1 if x is outside the domain; if `simplex` is given it
  /// receives pointSimplex(result, x). Fast (grid cell + exact tests); WHICH tet is returned for a
  /// point on a shared face, edge or vertex depends on cell ids: use findTet() where it matters.
  int locate(const Eigen::Vector3d& x, std::uint8_t* simplex = nullptr) const;
  /// The preferred tet containing x by the tie-break rule above (cell-order independent), or -1.
  int findTet(const Eigen::Vector3d& x) const;
  /// All tets whose closure contains x, ascending ids (empty outside the domain).
  void locateAll(const Eigen::Vector3d& x, std::vector<int>& result) const;

  // ---- simplices shared by several tets -----------------------------------------------------
  /// All tets incident to the simplex spanned by the local vertices `mask` of `tet`, ascending
  /// (mask 15: just `tet`; a face: one or two tets; an edge or a vertex: its star).
  void incidentTets(int tet, std::uint8_t mask, std::vector<int>& result) const;
  /// The preferred tet (tie-break rule) among those incident to the simplex (tet, mask).
  int preferredTet(int tet, std::uint8_t mask) const;
  /// The same simplex expressed in another tet that contains it: the local mask in `other`.
  std::uint8_t translateMask(int tet, std::uint8_t mask, int other) const;
  /// Lexicographic sign (+1 / -1, never 0) of n . d for the outward normal n of face k of tet,
  /// d = (1, delta, delta^2): the side of face k into which the symbolic translation moves.
  int faceNormalLexSign(int tet, int k) const;
  /// The geometric order of the fallback rule: true if tet a precedes tet b.
  bool geometricallyPrecedes(int a, int b) const;
};
} // namespace mf

#endif
