#include "mfFrameExport.h"

#include "mfConnection.h"
#include "mfError.h"
#include "mfSingularities.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mf {
Eigen::Quaterniond sampleFrameRotation(const SHGrid& grid, const Eigen::Vector3d& x)
{
  int base[3];
  double frac[3];
  for (int a = 0; a < 3; ++a) {
    const double u = (x[a] - grid.origin[a]) / grid.spacing[a];
    const int top = std::max(grid.dims[a] - 2, 0);
    base[a] = std::clamp(static_cast<int>(std::floor(u)), 0, top);
    frac[a] = grid.dims[a] > 1 ? std::clamp(u - base[a], 0.0, 1.0) : 0.0;
  }
  SH9 sum = SH9::Zero();
  double weights = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int d[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
    int ijk[3];
    double w = 1.0;
    for (int a = 0; a < 3; ++a) {
      ijk[a] = std::min(base[a] + d[a], grid.dims[a] - 1);
      w *= d[a] ? frac[a] : 1.0 - frac[a];
    }
    const long long id = voxelIndex(grid, ijk[0], ijk[1], ijk[2]);
    if (w > 0.0 && grid.mask[id]) {
      sum += w * grid.sh[id];
      weights += w;
    }
  }
  if (weights <= 0.0 || sum.norm() < 1e-9) {
    // x is next to the boundary of the valid region: use the nearest valid node.
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < grid.dims[2]; ++k)
      for (int j = 0; j < grid.dims[1]; ++j)
        for (int i = 0; i < grid.dims[0]; ++i) {
          const long long id = voxelIndex(grid, i, j, k);
          if (!grid.mask[id])
            continue;
          const Eigen::Vector3d node = grid.centre(i, j, k);
          const double dist = (node - x).squaredNorm();
          if (dist < best) {
            best = dist;
            sum = grid.sh[id];
          }
        }
    if (!std::isfinite(best)) {
      throw InputError("the frame field has no valid voxel");
    }
  }
  return projectOctahedral(sum, 3).rotation;
}

TetFrameField resampleOntoTets(const TetMesh& mesh,
                               const std::vector<Eigen::Matrix3d>& vertexA,
                               const SHGrid& grid,
                               const Connection* connection,
                               const TransportSettings& settings)
{
  if (static_cast<int>(vertexA.size()) != mesh.numberOfPoints()) {
    throw InputError("the metric has " + std::to_string(vertexA.size()) + " values for " +
                     std::to_string(mesh.numberOfPoints()) + " mesh points");
  }
  const long long nodes = grid.voxelCount();
  if (nodes <= 0 || static_cast<long long>(grid.sh.size()) != nodes ||
      static_cast<long long>(grid.mask.size()) != nodes) {
    throw InputError("the frame grid's arrays do not match its dimensions");
  }
  TetFrameField result;
  const int n = mesh.numberOfTets();
  result.rotations.resize(n);
  result.frames.resize(n);
  std::vector<Eigen::Vector3d> centroids(n);
  for (int t = 0; t < n; ++t) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    centroids[t].setZero();
    for (int v = 0; v < 4; ++v) {
      centroids[t] += 0.25 * mesh.vertex(t, v);
      A += 0.25 * vertexA[mesh.tets[t][v]];
    }
    result.rotations[t] = sampleFrameRotation(grid, centroids[t]);
    result.frames[t] = A.inverse() * result.rotations[t].toRotationMatrix();
  }
  if (!connection) {
    return result;
  }
  MeshTransporter transporter(mesh, *connection, settings);
  for (int a = 0; a < n; ++a) {
    for (int k = 0; k < 4; ++k) {
      const int b = mesh.neighbors[a][k];
      if (b <= a) {
        continue; // boundary, or visited from b
      }
      // Through the shared face's centroid: each piece lies in its own closed tet, so the
      // transport is defined on every interior face, also where the straight segment between the
      // centroids would leave a non-convex domain, and it only uses the W of the two tets.
      Eigen::Vector3d face = Eigen::Vector3d::Zero();
      for (int v : TetMesh::faceVertices[k])
        face += mesh.vertex(a, v) / 3.0;
      const SegmentTransport toFace = transporter.transport(centroids[a], face, a);
      const SegmentTransport fromFace = transporter.transport(face, centroids[b], b);
      if (!toFace.valid || !fromFace.valid) {
        ++result.invalidTransports; // only a non-finite W gets here
        continue;
      }
      const SegmentTransport tr{fromFace.rotation * toFace.rotation, true, b};
      const Eigen::Matrix3d Ra = result.rotations[a].toRotationMatrix();
      const Eigen::Matrix3d Rb = result.rotations[b].toRotationMatrix();
      const int g = matchFrames(Ra, tr.rotation, Rb);
      if (g == 0) {
        continue; // identity
      }
      // R_b = R_ab R_a G: column j of R_b is column i of R_ab R_a with sign G(i, j), so vector i
      // of a corresponds to +-vector j of b where G(i, j) = +-1, i.e. the rows of G.
      result.matchings.push_back({a, b, signedAxes(octahedralElement(g).transpose())});
    }
  }
  return result;
}
} // namespace mf
