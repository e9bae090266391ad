#ifndef mfMedit_h
#define mfMedit_h
// Medit .mesh files (ASCII, INRIA format): the tetrahedral meshes most public test sets use.
// Only the sections MetricFields needs are kept: Vertices, Triangles, Tetrahedra (each with its
// integer reference). Other sections (Edges, Corners, Ridges, ...) are skipped. Indices in the
// file are 1-based; in MeditMesh they are 0-based. Tet orientation is kept exactly as in the file.
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace mf {
class AtomicFile;

struct MeditMesh
{
  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> vertexRefs;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangleRefs;
  std::vector<std::array<int, 4>> tetrahedra;
  std::vector<int> tetrahedronRefs;
};

/// Reads a Medit .mesh file. Throws mf::InputError naming the file, line and problem.
MeditMesh readMedit(const std::string& path);

/// Writes Vertices, Triangles (if any) and Tetrahedra with full double precision.
/// Throws mf::InputError if the file cannot be written.
void writeMedit(const std::string& path, const MeditMesh& mesh);
/// The same into `file`, uncommitted: for a caller that commits several files together.
void writeMedit(AtomicFile& file, const MeditMesh& mesh);
} // namespace mf

#endif
