#ifndef mfFeatureEdges_h
#define mfFeatureEdges_h
// Sharp features of a closed triangulated boundary surface, classified the way hex meshers do
// (docs/sharp-features.md): every mesh edge gets its interior dihedral angle phi (measured inside
// the solid, in (0, 360) degrees), and phi rounded to the nearest multiple of 90 decides what a
// hex mesh does there:
//   about 90  convex feature edge: both faces' normals are frame axes,
//   about 270 concave feature edge: likewise,
//   about 180 smooth: one (averaged) normal,
//   about 0 or 360 knife edge (faces folded onto each other): no frame has both normals as axes;
//             treated like a smooth edge.
// "About 180" is the band |phi - 180| < featureAngle (the angle between the two faces' normals);
// featureAngle = 45 is plain rounding, a smaller one also makes the in-between dihedrals (around
// 135 and 225) features, a larger one leaves them smooth; an edge exactly at the bound is a
// feature.
// Feature corners are the vertices where three or more feature edges meet.
//
// Convex or concave is an exact decision: the sign of orient3d of one face and the far vertex of
// the other, with faces oriented outward (from a point inside the solid per face, or consistently
// by propagation and the sign of each component's volume). Points are welded by exact equality,
// so a triangle soup (the boundary faces of a tet mesh as separate triangles) has the same
// connectivity as its indexed form.
#include <Eigen/Core>

#include <array>
#include <vector>

namespace mf {
enum class FeatureKind : unsigned char
{
  Smooth = 0,
  Convex = 1,
  Concave = 2,
  Knife = 3,    ///< dihedral rounds to 0 or 360: not a feature
  Irregular = 4 ///< not exactly two incident faces (open or non-manifold): not a feature
};

struct SurfaceEdge
{
  std::array<int, 2> vertices{{-1, -1}}; ///< welded point ids, ascending
  std::array<int, 2> faces{{-1, -1}};    ///< the two incident triangles (-1: none)
  double dihedral = 180;                 ///< interior dihedral angle in degrees
  FeatureKind kind = FeatureKind::Smooth;
  bool isFeature() const { return kind == FeatureKind::Convex || kind == FeatureKind::Concave; }
};

/// Normals exactly featureAngle apart count as a feature (|phi - 180| < featureAngle is smooth),
/// to this margin in the cosine (about 1e-7 degrees at 45). A mesher's points lie off their planes
/// by rounding, which moves the dihedral of an exact CAD chamfer at the bound by 1e-14 degrees
/// either way, edge by edge: without the margin the chamfer line would break into pieces, each
/// piece end shedding curves.
constexpr double kFeatureCosineTie = 1e-9;

struct FeatureEdgeOptions
{
  /// An edge is a feature when its faces' normals are at least this many degrees apart (to 1e-9
  /// in the cosine, about 1e-7 degrees at 45: an exact chamfer at the bound is one feature line,
  /// not pieces split by rounding) and its dihedral does not round to 0 or 360 (in [1, 89]; 45:
  /// rounding to the nearest multiple of 90, an exact 135 or 225 a feature).
  double featureAngle = 45;
  /// Roundings narrower than this (world units) count as sharp. A boundary voxel, or a boundary
  /// tet on export, whose own box holds no sharp feature (the feature rule fixes those) looks at
  /// the surface within the box of this side about its centre. When that surface turns by
  /// featureAngle or more (two of its normals that far apart), it takes the frame best aligned
  /// with all of its normals (BoundarySurface::roundedNormals): a fillet narrower than this meets
  /// the solver as the sharp edge it rounds, and forces no curve along it (docs/sharp-features.md,
  /// "Roundings taken as sharp"). The width must hold the whole rounding, corners included (more
  /// than twice a fillet's radius: 2.4 r on the rounded cube) and a few voxels; the cost grows
  /// with the triangles inside the box. 0: off.
  double roundingWidth = 0;
  /// Throws mf::InputError unless featureAngle is in [1, 89] and roundingWidth is finite and >= 0.
  void validate() const;
};

struct FeatureEdges
{
  std::vector<Eigen::Vector3d> points;           ///< welded points, in lexicographic order
  std::vector<std::array<int, 3>> triangles;     ///< welded ids, oriented outward
  std::vector<Eigen::Vector3d> faceNormals;      ///< unit, outward
  std::vector<SurfaceEdge> edges;                ///< every edge, sorted by its vertex pair
  std::vector<std::array<int, 3>> triangleEdges; ///< edge ids of triangle t: (v0 v1, v1 v2, v2 v0)
  std::vector<int> featureEdges;                 ///< ids of the convex and concave edges, ascending
  std::vector<int> corners; ///< point ids where >= 3 feature edges meet, ascending
  /// For each corner (same order): the feature edge whose two normals fix the corner's frame: the
  /// one whose frame is nearest (modulo the octahedral group) to the frames of all the corner's
  /// feature edges (the largest worst residual is the smallest; where a chamfer meets a cap, the
  /// chamfer, 22.5 degrees from either cap edge's frame, not a cap edge, 45 from the other's);
  /// among equals (a corner of right angles) the one whose dihedral is nearest
  /// to 90 or 270, then the lowest id.
  std::vector<int> cornerEdges;
  int count(FeatureKind kind) const;
  /// The welded id of p (exact equality), -1 when p is no point of the surface.
  int pointId(const Eigen::Vector3d& p) const;
  /// The edge between welded points a and b (either order), -1 when there is none.
  int edgeId(int a, int b) const;
  /// The index of welded point v in corners, -1 when v is no corner.
  int cornerIndex(int v) const;
};

/// Classifies the edges of a closed triangle surface given as a soup (three points per triangle).
/// insidePoints (optional, one per triangle): a point strictly inside the solid on the side of
/// that triangle (for a tet mesh's boundary face: the opposite vertex of its tet); it orients the
/// triangle exactly and lets cavities be told from the outer boundary. Without it, triangles are
/// oriented consistently with their first triangle across every manifold edge, each connected
/// component outward by the sign of its volume (cavities then count as solids). Throws
/// mf::InputError on non-finite or zero-area triangles, an inside point on its triangle's plane,
/// a non-orientable component, or insidePoints of the wrong size.
FeatureEdges classifyFeatureEdges(const std::vector<std::array<Eigen::Vector3d, 3>>& triangles,
                                  const FeatureEdgeOptions& options = FeatureEdgeOptions(),
                                  const std::vector<Eigen::Vector3d>& insidePoints = {});

/// Symmetric orthonormalisation of two non-parallel unit vectors: the orthonormal pair nearest to
/// (a, b), symmetric about their bisector (equal to (a, b) when they are orthogonal).
std::array<Eigen::Vector3d, 2> orthonormalPair(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// The frame two non-parallel unit normals fix: the rotation whose columns are orthonormalPair(a,
/// b) and their cross product (a feature edge's frame; mf::boundaryConstraint's in a metric).
Eigen::Matrix3d orthonormalFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
} // namespace mf

#endif
