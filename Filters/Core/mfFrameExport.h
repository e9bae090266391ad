#ifndef mfFrameExport_h
#define mfFrameExport_h
// Resampling a voxel frame field onto the tets of a mesh, for the hex-meshing tools that read a
// Medit .mesh plus a .fra frame file (CubeCover and tools built on it), and the face matchings
// of a .perm file (mfFrameFiles.h).
#include "mfFeatureEdges.h"
#include "mfFrameFiles.h"
#include "mfSphericalHarmonics.h"
#include "mfTetMesh.h"
#include "mfTransport.h"
#include "mfVoxelGrid.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace mf {
class Connection;

/// A frame field on a voxel grid (the frames image: node (i, j, k) at the voxel centre
/// origin + (i, j, k) * spacing), as SH 9-vectors with a validity mask, one per voxel.
struct SHGrid : VoxelGrid
{
  std::vector<SH9> sh;
  std::vector<unsigned char> mask;
};

/// The frame rotation at x: the trilinear interpolation of the valid lattice nodes' SH vectors
/// around x (renormalised weights; the nearest valid node if none of the 8 is valid), projected
/// onto the octahedral variety. Interpolating in SH space is what makes this well defined: SH
/// vectors are invariant under the octahedral relabelling of a frame, rotations are not.
/// Throws mf::InputError if no node of the grid is valid.
Eigen::Quaterniond sampleFrameRotation(const SHGrid& grid, const Eigen::Vector3d& x);

struct TetFrameField
{
  std::vector<Eigen::Quaterniond> rotations; ///< R per tet (at its centroid)
  std::vector<Eigen::Matrix3d> frames;       ///< F = A^{-1} R per tet (columns: frame vectors)
  /// Interior faces (a < b) whose matching is not the identity: frame vector i of a corresponds
  /// to frame vector |targetAxis[i]| - 1 of b, with that sign.
  std::vector<FaceMatching> matchings;
  /// Faces left unmatched: only where W is not finite (the path below never leaves the domain).
  int invalidTransports = 0;
};

/// What resampleOntoTets() does with the tets that have faces on the boundary.
struct TetBoundaryOptions
{
  /// Snap their sampled frames onto the boundary the way the solver constrains its boundary
  /// voxels (mf::boundaryConstraint, docs/real-parts.md): a tet that touches a feature corner or
  /// edge of the mesh's boundary surface (mf::classifyFeatureEdges with featureAngle) gets the
  /// frame that feature's two face normals fix, any other tet with boundary faces the nearest
  /// frame with one axis along A^-1 n, n the area-weighted mean line of those faces. Hex meshers
  /// need the boundary aligned exactly; the trilinear sample of the voxels near the surface is
  /// aligned only to a few degrees.
  bool align = true;
  /// mf::FeatureEdgeOptions::featureAngle (the same default as the solver's).
  double featureAngle = FeatureEdgeOptions().featureAngle;
  /// mf::FeatureEdgeOptions::roundingWidth: a tet off the sharp features whose boundary faces'
  /// centroid has a rounding taken as sharp about it gets that frame, as the voxels there do.
  double roundingWidth = FeatureEdgeOptions().roundingWidth;
  /// Throws mf::InputError unless featureAngle is in [1, 89] and roundingWidth is finite and >= 0.
  void validate() const;
};

/// Samples the field at every tet centroid (A there: the mean of the tet's vertex A) and, if
/// `connection` is given, matches the frames of every pair of face-adjacent tets a, b after
/// transporting along centroid(a) -> centroid(shared face) -> centroid(b) (R_b ~ R_ab R_a G, G
/// nearest in the octahedral group). Each of the two pieces lies in its own closed tet, so every
/// interior face is matched, on non-convex domains too, with the W of those two tets only. The
/// tets with boundary faces, and those touching a sharp feature, are snapped first (`boundary`),
/// so the matchings are those of the written frames.
TetFrameField resampleOntoTets(const TetMesh& mesh,
                               const std::vector<Eigen::Matrix3d>& vertexA,
                               const SHGrid& grid,
                               const Connection* connection,
                               const TransportSettings& settings = TransportSettings(),
                               const TetBoundaryOptions& boundary = TetBoundaryOptions());
} // namespace mf

#endif
