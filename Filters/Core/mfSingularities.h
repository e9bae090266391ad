#ifndef mfSingularities_h
#define mfSingularities_h
// Singularities of an octahedral frame field on a voxel grid (MATH.md s6, SH-FACTS s7).
//
// Frames are rotations R (axes = columns, R ~ R G for G in the chiral octahedral group O), the
// transport between voxels satisfies R(p) = R_qp R(q) for parallel frames, reverse R_pq = R_qp^T.
// Consecutive frames of a loop a -> b -> c -> d -> a are matched by
//   G_ab = argmax_{G in O} tr(G^T M_ab),  M_ab = R_a^T R_ab^T R_b  (the Frobenius-nearest element),
// and the loop element is G_loop = G_ab G_bc G_cd G_da (in this order; it is the INVERSE
// monodromy). Classification by the rotation angle of G_loop (exact: G_loop is an integer matrix):
//   0 deg -> regular; 90 deg -> with k the axis of G_loop as a +90-degree rotation (frame-a
//   coordinates), w = R_a k and nu the loop normal (right-hand rule for a -> b -> c -> d, in the
//   coordinates of R_a): w.nu < 0 -> valence 3 (index +1/4), w.nu > 0 -> valence 5 (index -1/4),
//   |w.nu| below a threshold -> misaligned (the frame axis is not along the edge);
//   180 deg -> index +-1/2 (valence 2 or 6; the sign is not recoverable); 120 deg -> other.
//
// Holonomy. With curved transports the loop holonomy H = R_da R_cd R_bc R_ab is not I. Exactly,
// M_ab M_bc M_cd M_da = R_a^T H^T R_a, and writing M_xy = G_xy E_xy (E the matching residual),
// G_loop = R_a^T H^T R_a E~^T with E~ the product of the four (conjugated) residuals. G_loop is in
// O by construction, so no rounding of the loop product is needed: H only adds to the residuals
// (about angle(H)/4 per edge, O(curvature h^2)), and the classification stays correct as long as
// every residual stays inside its matching cell (< 45 degrees is always safe). The extraction
// reports the largest holonomy angle and the largest matching residual so that callers can check
// this; the tests cover a synthetic field with nonzero holonomy.
#include "mfVoxelGrid.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <functional>
#include <vector>

namespace mf {
// ---------------------------------------------------------------------------------------------
// The chiral octahedral group O: the 24 signed permutation matrices of determinant +1.

constexpr int OctahedralGroupOrder = 24;
/// Element k (0 = identity): column i is sign_i e_{perm_i}.
const Eigen::Matrix3d& octahedralElement(int k);
/// Index of G_a G_b, and of G_a^-1 = G_a^T (table lookups).
int octahedralProduct(int a, int b);
int octahedralInverse(int a);
/// Rotation angle of element k in degrees: exactly 0, 90, 120 or 180 (from its integer trace).
int octahedralAngleDegrees(int k);
/// Unit rotation axis k of element k: G is the rotation by +90 (resp. +120) degrees about k for
/// the quarter (third) turns, by 180 degrees for the half turns (coordinate axis or face diagonal,
/// sign: first nonzero component positive); zero for the identity.
Eigen::Vector3d octahedralAxis(int k);
/// argmax_G tr(G^T M) over the 24 elements (first maximum in index order on exact ties).
/// If trace is not null it receives the maximal tr(G^T M) (= 1 + 2 cos(residual angle) for a
/// rotation M).
int nearestOctahedral(const Eigen::Matrix3d& M, double* trace = nullptr);
/// G_ab: nearest element to R_a^T R_ab^T R_b.
int matchFrames(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rab, const Eigen::Matrix3d& Rb);
/// G_loop = G_ab G_bc G_cd G_da.
int loopElement(int gab, int gbc, int gcd, int gda);

// ---------------------------------------------------------------------------------------------
enum class SingularityType : int
{
  Regular = 0,    ///< G_loop = I
  Valence3 = 1,   ///< 90 degrees, axis along the edge, w.nu < 0: index +1/4
  Valence5 = 2,   ///< 90 degrees, axis along the edge, w.nu > 0: index -1/4
  HalfTurn = 3,   ///< 180 degrees: index +-1/2 (valence 2 or 6)
  Misaligned = 4, ///< 90 degrees with the rotation axis not along the edge
  Other = 5       ///< 120 degrees (cube-diagonal axis): not an edge singularity
};
constexpr int SingularityTypeCount = 6;
/// 3 or 5 for the two edge valences, 0 for every other type.
int singularityValence(SingularityType type);

struct LoopClassification
{
  SingularityType type = SingularityType::Regular;
  int element = 0;      ///< G_loop
  double alignment = 0; ///< w.nu for a 90-degree G_loop (in [-1, 1]), else 0
};

/// Classifies G_loop for a loop whose first frame is Ra and whose right-hand normal is `normal`
/// (any nonzero length; same coordinates as Ra). 90-degree loops with |w.nu| < alignmentThreshold
/// (cosine of the angle between the frame axis and the edge) are Misaligned.
LoopClassification classifyLoop(int loopElement,
                                const Eigen::Matrix3d& Ra,
                                const Eigen::Vector3d& normal,
                                double alignmentThreshold = 0.5);

// ---------------------------------------------------------------------------------------------
// Loops on a voxel grid (mfVoxelGrid.h): the loops are the squares of 4 neighbouring voxel
// centres; the edge dual to the square (i,j,k), (i+1,j,k), (i+1,j+1,k), (i,j+1,k) is the piece of
// the grid line x = i + 1/2, y = j + 1/2 (index units) from z = k - 1/2 to k + 1/2, i.e. between
// two voxel corners, of length spacing_z (and cyclically for the other axes).

struct SingularityOptions
{
  /// |w.nu| below this marks a 90-degree loop Misaligned (0.5: axis more than 60 degrees off the
  /// edge; a staircase approximating a curve along (1,1,1) still has |w.nu| = 0.577).
  double alignmentThreshold = 0.5;
  /// Maps a world direction d to the coordinates in which voxel v's rotation is expressed. Empty
  /// = identity (R in world coordinates). For frames F = A^-1 R in a metric A = g^(1/2), the
  /// coordinates of d in the g-orthonormal basis A^-1 e_i are A d; for local gauges R'_v = Q_v R_v
  /// (with transports Q_b R_ab Q_a^T) they are Q_v d. Only the sign and size of w.nu depend on it.
  std::function<Eigen::Vector3d(int voxel, const Eigen::Vector3d& direction)> localDirection;
};

struct SingularEdge
{
  int axis = 0;                  ///< direction of the edge (0 = x, 1 = y, 2 = z)
  std::array<int, 3> voxel{{}};  ///< (i, j, k) of the loop's first voxel a
  std::array<int, 2> points{{}}; ///< indices into SingularityGraph::points (lower, upper corner)
  LoopClassification loop;       ///< type, G_loop, alignment
  double holonomyAngle = 0;      ///< rotation angle of H around this loop (radians)
  double length = 0;             ///< spacing[axis]
};

struct SingularityGraph
{
  std::vector<Eigen::Vector3d> points; ///< world positions of the corners used by the edges
  std::vector<SingularEdge> edges;     ///< ordered by axis, then loop voxel index
  long long loopsTested = 0;           ///< interior edges whose 4 voxels are masked in
  std::array<int, SingularityTypeCount> edgeCounts{{}}; ///< per SingularityType (Regular: 0)
  double totalLength = 0;                               ///< of all singular edges
  double maxHolonomyAngle = 0; ///< over all tested loops (0 without transports)
  double maxResidualAngle = 0; ///< largest matching residual over the matched pairs
};

/// The transports read in place from the caller's arrays instead of a vector of quaternions:
/// R_{v, v + e_a} is the quaternion (w, x, y, z) at axis[a] + 4 v (vtkMFSingularities reads the
/// coefficients image's RotationXPlus/YPlus/ZPlus double arrays there, which saves a copy of 96
/// bytes per voxel). Each array holds 4 values per voxel of the grid; all null = flat grid.
struct TransportArrays
{
  std::array<const double*, 3> axis{{nullptr, nullptr, nullptr}};
  bool flat() const { return !axis[0] && !axis[1] && !axis[2]; }
};

/// Finds the singular edges of a voxel frame field (their curves and nodes: mfSingularGraph.h).
///  rotations:  one unit (or any nonzero) quaternion per voxel (only masked-in ones are read);
///  mask:       one entry per voxel, nonzero = in the domain; empty = every voxel;
///  transports: empty (flat grid, R_qp = I) or 3 per voxel, [3 v + axis] = R_{v, v + e_axis}
///              (R(v + e_axis) = R_{v,v+e_axis} R(v)); entries leaving the grid are not read.
/// A loop is tested when its 4 voxels are masked in. Throws mf::InputError on inconsistent sizes,
/// non-positive or non-finite spacing, or a zero / non-finite quaternion that would be read.
SingularityGraph extractSingularities(const VoxelGrid& grid,
                                      const std::vector<Eigen::Quaterniond>& rotations,
                                      const std::vector<unsigned char>& mask,
                                      const std::vector<Eigen::Quaterniond>& transports,
                                      const SingularityOptions& options = SingularityOptions());
/// The same with the transports read in place (all three arrays set, or none: flat); the values
/// and the result are those of the vector form.
SingularityGraph extractSingularitiesInPlace(
  const VoxelGrid& grid,
  const std::vector<Eigen::Quaterniond>& rotations,
  const std::vector<unsigned char>& mask,
  const TransportArrays& transports,
  const SingularityOptions& options = SingularityOptions());
} // namespace mf

#endif
