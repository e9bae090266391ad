#ifndef mfPiecewiseConstant_h
#define mfPiecewiseConstant_h
// The piecewise-constant metric (Fang et al. 2023's "constant discretisation"; MATH.md section 3):
// one A = g^(1/2) per tet. Each tet is flat, so parallel frames keep their coordinates inside it
// (R constant, W = 0) and the whole connection sits on the faces, as in Regge calculus: crossing
// the face from tet a to tet b maps a g_a-orthonormal frame onto a g_b-orthonormal one, and the
// curvature is concentrated on the edges (the holonomy around an interior edge is the rotation by
// its deficit angle about it).
//
// Face rule. P is the linear map of tangent vectors from a to b that
//   - maps the face plane onto itself by the isometry (plane, g_a) -> (plane, g_b) closest to the
//     identity, U = (G_b^-1 G_a)^(1/2) in any basis of the plane (G = the 2x2 Gram matrices); it is
//     the identity when a and b induce the same metric on the face (a Regge metric, e.g. a flat
//     metric pulled back through a piecewise-affine map), and never depends on which basis or
//     vertex order is used, so it is also defined when the face metrics disagree (the mean of the
//     vertex values, or any user-given cell metric);
//   - maps the g_a-unit normal that points into b onto the g_b-unit normal that points into b.
// Then P is an isometry g_a -> g_b, and the frame rotation is R_b = R_ab R_a with
// R_ab = A_b P A_a^-1, a rotation (R = A F, F^T g F = I). With equal face metrics this is exactly
// "the face's tangent plane and normal, orthonormalised in a's metric, mapped onto the same in
// b's". R_ba = R_ab^T exactly: each face's rotation is computed once in the direction of the
// symbolic translation d = (1, delta, delta^2) of mfTetMesh.h and transposed for the other.
//
// Crossing through an edge or a vertex (tets a and c share only that simplex s): the transport is
// the mean of the face-rotation products over all shortest face-to-face paths from a to c in the
// star of s, projected to the nearest rotation. Justification: every path around s is the limit of
// a generic nearby segment; where the star is flat (no deficit at its edges, as for every
// pulled-back flat metric) all paths give the same rotation, so the rule is exact; around a curved
// edge the two ways differ by its deficit rotation and the mean takes half of it on each side, the
// symmetric choice. The mean is reversal symmetric (transition(c, a) = transition(a, c)^T) and
// independent of cell ids (paths are summed in the mesh's geometric tet order).
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <vector>

namespace mf {
/// The rotations between tets of a piecewise-constant metric. Holds scratch buffers: one object
/// per thread. The mesh and the per-tet metric must outlive it.
class PiecewiseConstantTransitions
{
public:
  PiecewiseConstantTransitions(const TetMesh& mesh, const std::vector<Eigen::Matrix3d>& tetA);

  /// R from tet a to its neighbour across face k (opposite local vertex k); k must be interior.
  Eigen::Matrix3d acrossFace(int a, int k) const;

  /// R from tet a to tet c, which share at least a vertex: identity for a == c, acrossFace for a
  /// shared face, the path mean above through an edge or a vertex. Returns false (R untouched)
  /// when c cannot be reached from a through the star of their shared simplex (a pinched vertex)
  /// or when they share nothing.
  bool transition(int a, int c, Eigen::Matrix3d& R);

private:
  const TetMesh* Mesh;
  const std::vector<Eigen::Matrix3d>* TetA;
  std::vector<int> Star, Distance, Order;
  std::vector<Eigen::Matrix3d> PathSum;
  std::vector<double> PathCount;
};

/// R_ab for the face (x0, x1, x2) shared by tets with metric square roots Aa and Ab; `intoB` is a
/// vector transverse to the face pointing from a to b. A rotation (up to round-off).
Eigen::Matrix3d faceRotation(const Eigen::Matrix3d& Aa,
                             const Eigen::Matrix3d& Ab,
                             const Eigen::Vector3d& x0,
                             const Eigen::Vector3d& x1,
                             const Eigen::Vector3d& x2,
                             const Eigen::Vector3d& intoB);

/// Per tet, the mean of its four vertex values (the per-tet metric when no cell array is given).
std::vector<Eigen::Matrix3d> tetMeanMetricSqrt(const TetMesh& mesh,
                                               const std::vector<Eigen::Matrix3d>& vertexA);

/// Per tet, the metric whose edge lengths are those of the vertex metric (squared length of edge
/// (i, j) = e^T (g_i + g_j) / 2 e, trapezoid rule on g = A^2): shared faces then have the same
/// induced metric (a Regge metric), unlike tetMeanMetricSqrt. A tet whose six lengths fit no
/// positive definite metric (a coarse tet in a strongly varying metric) keeps the mean;
/// `fallbacks` (if given) counts them.
std::vector<Eigen::Matrix3d> tetEdgeLengthMetricSqrt(const TetMesh& mesh,
                                                     const std::vector<Eigen::Matrix3d>& vertexA,
                                                     int* fallbacks = nullptr);

/// Per point, the volume-weighted mean of the metric of the tets around it (vertex values for a
/// metric given per tet only; zero at unused points).
std::vector<Eigen::Matrix3d> vertexMeanMetricSqrt(const TetMesh& mesh,
                                                  const std::vector<Eigen::Matrix3d>& tetA);
} // namespace mf

#endif
