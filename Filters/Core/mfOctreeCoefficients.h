#ifndef mfOctreeCoefficients_h
#define mfOctreeCoefficients_h
// Rotation coefficients between face-neighbouring leaves of an octree (docs/adaptive.md): for
// every face of octreeFaces() the transport R_qp from the centre q of its lower leaf to the centre
// p of its upper leaf, by the same exact segment walk and transport as the uniform grid
// (mfRotationCoefficients.h: R(p) = R_qp R(q); a pair is valid when both centres and the whole
// segment lie in the closed domain).
//
// Coarse-fine faces: one coefficient per fine neighbour, centre to centre. A coarse leaf of a 2:1
// tree meets four fine leaves through one face; each fine leaf is coupled to it by its own
// transport along the segment between the two centres (oblique, a quarter of the coarse size off
// the axis), never by a shared one: every transport is then exact for the path it is used on, the
// loops of the singular-curve extraction (mfOctreeSingularities.h) close over exactly these
// segments, and a same-level pair gets bit for bit the coefficient of the uniform grid.
#include "mfConnection.h"
#include "mfOctree.h"
#include "mfRotationCoefficients.h"
#include "mfTetMesh.h"

#include <Eigen/Geometry>

#include <vector>

namespace mf {
struct OctreeCoefficients : RotationCoefficientCounts
{
  /// The faces of octreeFaces() whose two leaf centres lie in the domain (invalidPairs: those
  /// of them whose segment leaves it).
  std::vector<OctreeFace> faces;
  /// Per leaf: 1 where its centre lies in the closed domain (exact location, as the voxel mask).
  std::vector<unsigned char> mask;
  /// Per leaf: A at the centre as the scheme sees it (zero outside the domain).
  std::vector<Eigen::Matrix3d> metricSqrt;
  /// Per face: R_qp from the lower leaf's centre to the upper one's as a unit quaternion
  /// (w >= 0); the identity where the pair is not valid.
  std::vector<Eigen::Quaterniond> transport;
  std::vector<unsigned char> faceValid;
};

/// The coefficients of the cut `leaves` of `tree` (options as for the uniform grid: epsilon,
/// subdivision depth, threads, progress). Throws mf::InputError for invalid options.
OctreeCoefficients computeOctreeCoefficients(
  const TetMesh& mesh,
  const Connection& connection,
  const Octree& tree,
  const OctreeLeaves& leaves,
  const RotationCoefficientOptions& options = RotationCoefficientOptions());
} // namespace mf

#endif
