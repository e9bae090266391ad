#include "mfTestMeshes.h"

#include <Eigen/LU>

#include <utility>

namespace mftest {
int latticeVertexId(int n, int i, int j, int k)
{
  return (k * (n + 1) + j) * (n + 1) + i;
}

std::vector<Eigen::Vector3d> latticePoints(int n,
                                           const Eigen::Vector3d& lo,
                                           const Eigen::Vector3d& hi)
{
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(n + 1) * (n + 1) * (n + 1));
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const int c[3] = {i, j, k};
        Eigen::Vector3d x;
        for (int a = 0; a < 3; ++a)
          x[a] = c[a] == n ? hi[a] : lo[a] + (hi[a] - lo[a]) * c[a] / n;
        points.push_back(x);
      }
  return points;
}

void moveInteriorPoints(std::vector<Eigen::Vector3d>& points,
                        int n,
                        const std::function<Eigen::Vector3d()>& offset)
{
  for (int k = 1; k < n; ++k)
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n; ++i)
        points[latticeVertexId(n, i, j, k)] += offset();
}

std::vector<std::array<int, 4>> kuhnTets(int n, bool flipHalf)
{
  static const int orders[6][3] = {
    {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<std::array<int, 4>> tets;
  tets.reserve(6 * static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& order : orders) {
          int c[3] = {i, j, k};
          std::array<int, 4> t;
          t[0] = latticeVertexId(n, c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[order[s]];
            t[s + 1] = latticeVertexId(n, c[0], c[1], c[2]);
          }
          if (flipHalf && (tets.size() % 2))
            std::swap(t[0], t[1]);
          tets.push_back(t);
        }
  return tets;
}

mf::TetMesh kuhnCube(int n, bool flipHalf)
{
  return mf::TetMesh::create(latticePoints(n), kuhnTets(n, flipHalf));
}
std::vector<Eigen::Matrix3d> piecewiseAffineJacobians(
  const mf::TetMesh& mesh,
  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& phi)
{
  std::vector<Eigen::Matrix3d> jacobians;
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    Eigen::Matrix3d E, F;
    for (int k = 0; k < 3; ++k) {
      E.col(k) = mesh.vertex(t, k + 1) - mesh.vertex(t, 0);
      F.col(k) = phi(mesh.vertex(t, k + 1)) - phi(mesh.vertex(t, 0));
    }
    jacobians.push_back(F * E.inverse());
  }
  return jacobians;
}
} // namespace mftest
