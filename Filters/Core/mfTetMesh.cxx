#include "mfTetMesh.h"

#include "mfError.h"
#include "mfPredicates.h"

#include <Eigen/Dense>

#include <cmath>
#include <sstream>

namespace mf {
TetMesh TetMesh::create(std::vector<Eigen::Vector3d> points, std::vector<std::array<int, 4>> tets)
{
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      std::ostringstream msg;
      msg << "point " << i << " has a non-finite coordinate (" << points[i].x() << ", "
          << points[i].y() << ", " << points[i].z() << ")";
      throw InputError(msg.str());
    }
  }
  TetMesh mesh;
  mesh.inputOrientation.resize(tets.size());
  const int n = static_cast<int>(points.size());
  for (std::size_t c = 0; c < tets.size(); ++c) {
    auto& t = tets[c];
    for (int k = 0; k < 4; ++k) {
      if (t[k] < 0 || t[k] >= n) {
        std::ostringstream msg;
        msg << "cell " << c << " refers to point " << t[k] << ", outside [0, " << n << ")";
        throw InputError(msg.str());
      }
    }
    const int sign = orient3dSign(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
    if (sign == 0) {
      std::ostringstream msg;
      msg << "cell " << c << " (points " << t[0] << " " << t[1] << " " << t[2] << " " << t[3]
          << ") is a degenerate tetrahedron: its volume is exactly zero";
      throw InputError(msg.str());
    }
    if (sign < 0) {
      std::swap(t[2], t[3]);
    }
    mesh.inputOrientation[c] = static_cast<signed char>(sign);
  }
  mesh.points = std::move(points);
  mesh.tets = std::move(tets);
  return mesh;
}

double TetMesh::volume(int tet) const
{
  const Eigen::Vector3d& a = vertex(tet, 0);
  return (vertex(tet, 1) - a).cross(vertex(tet, 2) - a).dot(vertex(tet, 3) - a) / 6.0;
}

Eigen::Matrix<double, 3, 4> TetMesh::barycentricGradients(int tet) const
{
  Eigen::Matrix3d edges;
  const Eigen::Vector3d& a = vertex(tet, 0);
  edges.col(0) = vertex(tet, 1) - a;
  edges.col(1) = vertex(tet, 2) - a;
  edges.col(2) = vertex(tet, 3) - a;
  // lambda_{1..3} = rows of edges^{-1} applied to (x - a); lambda_0 = 1 - sum.
  const Eigen::Matrix3d inv = edges.inverse();
  Eigen::Matrix<double, 3, 4> grads;
  grads.col(1) = inv.row(0).transpose();
  grads.col(2) = inv.row(1).transpose();
  grads.col(3) = inv.row(2).transpose();
  grads.col(0) = -(grads.col(1) + grads.col(2) + grads.col(3));
  return grads;
}

Eigen::Vector4d TetMesh::barycentric(int tet, const Eigen::Vector3d& x) const
{
  const Eigen::Matrix<double, 3, 4> grads = barycentricGradients(tet);
  Eigen::Vector4d lambda;
  const Eigen::Vector3d d = x - vertex(tet, 0);
  for (int k = 1; k < 4; ++k) {
    lambda[k] = grads.col(k).dot(d);
  }
  lambda[0] = 1.0 - lambda[1] - lambda[2] - lambda[3];
  return lambda;
}
} // namespace mf
