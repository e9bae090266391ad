#ifndef mfTetMesh_h
#define mfTetMesh_h
// The tetrahedral domain as the kernel sees it: double-precision points and tets whose vertex
// order has been normalised to positive orientation (orient3d(v0, v1, v2, v3) > 0, i.e. the
// positive VTK_TETRA convention). Input tets of either orientation are accepted; a tet of exactly
// zero volume (by the exact predicate) is rejected. Cell ids are preserved: tets[i] is input cell
// i.
#include <Eigen/Core>

#include <array>
#include <vector>

namespace mf {
struct TetMesh
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 4>> tets;
  /// +1 where the input cell was positively oriented, -1 where two vertices were swapped.
  std::vector<signed char> inputOrientation;

  /// Validates and normalises: every coordinate finite, every index in range, no repeated vertex,
  /// no exactly degenerate tet. Throws mf::InputError naming the first bad point or cell.
  static TetMesh create(std::vector<Eigen::Vector3d> points, std::vector<std::array<int, 4>> tets);

  int numberOfPoints() const { return static_cast<int>(points.size()); }
  int numberOfTets() const { return static_cast<int>(tets.size()); }
  const Eigen::Vector3d& vertex(int tet, int local) const { return points[tets[tet][local]]; }

  /// Signed volume of a (normalised, hence positive) tet.
  double volume(int tet) const;
  /// Barycentric coordinates of x in a tet (floating point; sum to 1).
  Eigen::Vector4d barycentric(int tet, const Eigen::Vector3d& x) const;
  /// Gradients of the four barycentric coordinates (constant in the tet), as columns.
  Eigen::Matrix<double, 3, 4> barycentricGradients(int tet) const;
};
} // namespace mf

#endif
