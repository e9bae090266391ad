#ifndef mfTestMeshes_h
#define mfTestMeshes_h
// Test meshes with known vertex positions (VTK-free, for the kernel tests and the benchmarks):
// the box [lo, hi] as an n^3 lattice of cubes, each cut into the 6 Kuhn (Freudenthal) tets around
// its main diagonal. Every cube is cut the same way, so the star of each interior vertex is
// point-symmetric and segments along lattice lines meet faces and edges exactly. The VTK version
// of the same mesh is mftest::latticeGrid (mfLatticeGrid.h).
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace mftest {
/// Id of the lattice vertex (i, j, k), 0 <= i, j, k <= n: x runs fastest, then y, then z.
int latticeVertexId(int n, int i, int j, int k);

/// The (n + 1)^3 vertices of the box [lo, hi] in latticeVertexId order; vertex (i, j, k) is
/// lo + (hi - lo) * (i, j, k) / n, and the last plane is hi exactly.
std::vector<Eigen::Vector3d> latticePoints(int n,
                                           const Eigen::Vector3d& lo = Eigen::Vector3d::Zero(),
                                           const Eigen::Vector3d& hi = Eigen::Vector3d::Ones());

/// Adds offset() to every interior vertex of latticePoints(n), in id order (one call each, so a
/// seeded generator gives the same mesh every time); the boundary stays the box.
void moveInteriorPoints(std::vector<Eigen::Vector3d>& points,
                        int n,
                        const std::function<Eigen::Vector3d()>& offset);

/// The 6 n^3 Kuhn tets of the lattice, cube by cube in vertex-id order: the tet of the axis order
/// (a, b, c) is (x0, x0 + e_a, x0 + e_a + e_b, x0 + 1). With flipHalf the first two vertices of
/// every other tet are swapped (negatively oriented, as Medit files often are).
std::vector<std::array<int, 4>> kuhnTets(int n, bool flipHalf = false);

/// Per tet, the Jacobian of the map that sends the tet's vertices x_i to phi(x_i) (the
/// piecewise-affine interpolant of phi): the exact test case of the piecewise-constant metric.
std::vector<Eigen::Matrix3d> piecewiseAffineJacobians(
  const mf::TetMesh& mesh,
  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& phi);

/// The unit cube [0, 1]^3 cut into kuhnTets(n, flipHalf).
mf::TetMesh kuhnCube(int n, bool flipHalf = false);
} // namespace mftest

#endif
