#include "mfMetricCurvature.h"

#include "mfRotation.h"
#include "mfTransport.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>

namespace mf {
namespace {
// Eight sub-steps per side whatever the tolerance (eps = 0 never accepts early).
const TransportSettings kLoopSettings{0.0, 3};

double inradius(const TetMesh& mesh, int tet)
{
  double area = 0.0;
  for (int k = 0; k < 4; ++k) {
    const auto& f = TetMesh::faceVertices[k];
    area += 0.5 * (mesh.vertex(tet, f[1]) - mesh.vertex(tet, f[0]))
                    .cross(mesh.vertex(tet, f[2]) - mesh.vertex(tet, f[0]))
                    .norm();
  }
  return 3.0 * mesh.volume(tet) / area;
}
} // namespace

Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R)
{
  const Eigen::Quaterniond q = quaternionFromMatrix(R);
  const double s = q.vec().norm();
  if (s == 0.0) {
    return Eigen::Vector3d::Zero();
  }
  return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

std::vector<Eigen::Matrix3d> tetCurvature(const TetMesh& mesh,
                                          const Connection& connection,
                                          const ParallelFor& parallelFor)
{
  const int tets = mesh.numberOfTets();
  std::vector<Eigen::Matrix3d> curvature(tets, Eigen::Matrix3d::Zero());
  BlockLoop loop(parallelFor, tets);
  loop.run([&](long long begin, long long end) {
    for (long long t = begin; t < end; ++t) {
      const int tet = static_cast<int>(t);
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int i = 0; i < 4; ++i) {
        centroid += 0.25 * mesh.vertex(tet, i);
      }
      const double side = 0.5 * inradius(mesh, tet);
      const auto W = [&](const Eigen::Vector3d& x) { return connection.W(tet, x); };
      for (int k = 0; k < 3; ++k) {
        // (u, v, e_k) right-handed: the loop runs counter-clockwise seen from +e_k.
        const Eigen::Vector3d u = 0.5 * side * Eigen::Vector3d::Unit((k + 1) % 3);
        const Eigen::Vector3d v = 0.5 * side * Eigen::Vector3d::Unit((k + 2) % 3);
        const std::array<Eigen::Vector3d, 5> corners{{centroid - u - v,
                                                      centroid + u - v,
                                                      centroid + u + v,
                                                      centroid - u + v,
                                                      centroid - u - v}};
        const Eigen::Matrix3d holonomy = transportPolyline(W, corners, kLoopSettings);
        curvature[tet].col(k) = rotationLog(holonomy) / (side * side);
      }
    }
  });
  return curvature;
}
} // namespace mf
