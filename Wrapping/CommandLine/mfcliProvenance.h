#ifndef mfcliProvenance_h
#define mfcliProvenance_h
// Provenance stamps: every image and curve file the CLI derives from a tet mesh carries, as field
// data, a hash of that mesh (SourceMeshGeometry: the points and tets; SourceMeshMetric: its
// MetricSqrt). A stage that combines a derived file with a mesh (frames COEFFS.vti --mesh MESH,
// export FRAMES.vti MESH) compares them and refuses files that do not belong together, e.g. a
// frames.vti of one run beside the mesh.vtu of another.
#include <string>

class vtkDataObject;
class vtkUnstructuredGrid;

namespace mfcli {
struct MeshStamp
{
  std::string geometry; ///< BLAKE2b-128 of the point coordinates and the tets (vertex ids sorted)
  std::string metric;   ///< BLAKE2b-128 of MetricSqrt, or "none" without one
  bool empty() const { return geometry.empty(); }
};

/// The stamp of a tet mesh. Tet vertex ids are hashed in sorted order so that a copy of the mesh
/// with reoriented tets (export's .mesh) has the same stamp; other cells are ignored.
MeshStamp stampOf(vtkUnstructuredGrid* mesh);
/// The metric hash stampOf gives a mesh of `points` points whose MetricSqrt is I everywhere (the
/// constant preset): frames with it are exact on the same tets without a MetricSqrt.
std::string identityMetricHash(long long points);
/// Adds the stamp to `data`'s field data (replacing an older one).
void stamp(vtkDataObject* data, const MeshStamp& s);
/// The stamp `data` carries; empty if none (files of older versions or other programs).
MeshStamp stampIn(vtkDataObject* data);

/// Failure unless `data` (read from dataPath) was computed from `mesh` (read from meshPath). The
/// metric is compared only if the mesh has one. Without a stamp in `data` it warns that it cannot
/// check, and accepts.
void requireSameMesh(vtkDataObject* data,
                     const std::string& dataPath,
                     vtkUnstructuredGrid* mesh,
                     const std::string& meshPath);
} // namespace mfcli

#endif
