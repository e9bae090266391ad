#ifndef mfMeshQuality_h
#define mfMeshQuality_h
// What a valid tet mesh may still hold that a user should hear about: several connected
// components, cavities (inner boundaries), points no tet uses. None of them is an error (each part
// is a valid domain; the voxels outside the tets are masked), so the filters warn and go on. What
// would be an error (non-manifold faces, folded or zero-volume tets) is refused by
// TetMesh::create already.
#include "mfTetMesh.h"

#include <string>
#include <vector>

namespace mf {
struct MeshQuality
{
  int components = 0;         ///< sets of tets connected through shared faces
  int boundarySurfaces = 0;   ///< sets of boundary faces connected through shared edges
  long long unusedPoints = 0; ///< points in no tet
  long long firstUnusedPoint = -1;

  /// Boundary surfaces beyond one per component: the cavities (when no two components touch).
  int cavities() const { return boundarySurfaces > components ? boundarySurfaces - components : 0; }
};

MeshQuality meshQuality(const TetMesh& mesh);

/// One line per finding worth a warning (empty for a connected mesh without cavities or unused
/// points).
std::vector<std::string> meshQualityWarnings(const MeshQuality& quality);
} // namespace mf

#endif
