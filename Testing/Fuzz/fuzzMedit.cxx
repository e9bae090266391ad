// libFuzzer target: mf::readMedit on arbitrary bytes. Either it throws mf::InputError, or the
// mesh it returns is one the rest of MetricFields can index safely (every triangle and tet vertex
// index inside the vertex list, finite coordinates, one reference per element) and that
// writeMedit then readMedit reproduces exactly.
#include "mfFuzzInput.h"

#include "mfError.h"
#include "mfMedit.h"

namespace {
bool sameMesh(const mf::MeditMesh& a, const mf::MeditMesh& b)
{
  return a.vertices == b.vertices && a.vertexRefs == b.vertexRefs && a.triangles == b.triangles &&
         a.triangleRefs == b.triangleRefs && a.tetrahedra == b.tetrahedra &&
         a.tetrahedronRefs == b.tetrahedronRefs;
}

template<typename Elements>
void checkIndices(const Elements& elements, std::size_t numberOfVertices)
{
  for (const auto& element : elements) {
    for (int v : element) {
      if (v < 0 || static_cast<std::size_t>(v) >= numberOfVertices) {
        mffuzz::fail("element vertex index outside the vertex list");
      }
    }
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  mf::MeditMesh mesh;
  try {
    mesh = mf::readMedit(mffuzz::writeInput(data, size, ".mesh"));
  } catch (const mf::InputError&) {
    return 0;
  }
  if (mesh.vertexRefs.size() != mesh.vertices.size() ||
      mesh.triangleRefs.size() != mesh.triangles.size() ||
      mesh.tetrahedronRefs.size() != mesh.tetrahedra.size()) {
    mffuzz::fail("reference count differs from element count");
  }
  for (const Eigen::Vector3d& x : mesh.vertices) {
    if (!x.allFinite()) {
      mffuzz::fail("non-finite vertex accepted");
    }
  }
  checkIndices(mesh.triangles, mesh.vertices.size());
  checkIndices(mesh.tetrahedra, mesh.vertices.size());

  const std::string copy = mffuzz::scratchPath(".mesh") + ".copy.mesh";
  mf::writeMedit(copy, mesh);
  const mf::MeditMesh again = mf::readMedit(copy);
  std::remove(copy.c_str());
  if (!sameMesh(mesh, again)) {
    mffuzz::fail("writeMedit + readMedit does not reproduce the mesh");
  }
  return 0;
}
