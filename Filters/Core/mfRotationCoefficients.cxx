#include "mfRotationCoefficients.h"

#include "mfError.h"
#include "mfMetric.h"
#include "mfRotation.h"
#include "mfTransporterPool.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

namespace mf {
std::array<double, 6> meshBounds(const TetMesh& mesh)
{
  std::array<double, 6> box;
  for (int a = 0; a < 3; ++a) {
    box[2 * a] = std::numeric_limits<double>::infinity();
    box[2 * a + 1] = -std::numeric_limits<double>::infinity();
  }
  for (const Eigen::Vector3d& x : mesh.points) {
    for (int a = 0; a < 3; ++a) {
      box[2 * a] = std::min(box[2 * a], x[a]);
      box[2 * a + 1] = std::max(box[2 * a + 1], x[a]);
    }
  }
  return box;
}

void RotationCoefficientOptions::validate() const
{
  if (!(this->epsilon > 0.0) || !std::isfinite(this->epsilon)) {
    std::ostringstream msg;
    msg << "Epsilon must be finite and > 0; got " << this->epsilon << ".";
    throw InputError(msg.str());
  }
  if (this->maximumSubdivisionDepth < 1 || this->maximumSubdivisionDepth > 40) {
    std::ostringstream msg;
    msg << "MaximumSubdivisionDepth must be in [1, 40]; got " << this->maximumSubdivisionDepth
        << ".";
    throw InputError(msg.str());
  }
}

void validateRotationCoefficientInput(const VoxelGrid& grid,
                                      const RotationCoefficientOptions& options)
{
  options.validate();
  for (int a = 0; a < 3; ++a) {
    if (grid.dims[a] < 1 || !std::isfinite(grid.origin[a]) || !std::isfinite(grid.spacing[a]) ||
        !(grid.spacing[a] > 0.0)) {
      std::ostringstream msg;
      msg << "the voxel grid needs at least one voxel and a finite spacing > 0 on every axis; axis "
          << a << " has " << grid.dims[a] << " voxels, spacing " << grid.spacing[a];
      throw InputError(msg.str());
    }
  }
}

RotationCoefficients computeRotationCoefficients(const TetMesh& mesh,
                                                 const Connection& connection,
                                                 const VoxelGrid& grid,
                                                 const RotationCoefficientOptions& options)
{
  validateRotationCoefficientInput(grid, options);
  const auto n = static_cast<std::size_t>(grid.voxelCount());
  RotationCoefficients result;
  RotationCoefficientArrays arrays;
  for (int a = 0; a < 3; ++a) {
    result.rotations[a].resize(4 * n);
    arrays.rotations[a] = result.rotations[a].data();
  }
  result.pairValid.resize(3 * n);
  result.mask.resize(n);
  result.metricSqrt.resize(9 * n);
  arrays.pairValid = result.pairValid.data();
  arrays.mask = result.mask.data();
  arrays.metricSqrt = result.metricSqrt.data();
  static_cast<RotationCoefficientCounts&>(result) =
    computeRotationCoefficients(mesh, connection, grid, options, arrays);
  return result;
}

RotationCoefficientCounts computeRotationCoefficients(const TetMesh& mesh,
                                                      const Connection& connection,
                                                      const VoxelGrid& grid,
                                                      const RotationCoefficientOptions& options,
                                                      const RotationCoefficientArrays& out)
{
  validateRotationCoefficientInput(grid, options);
  const ParallelFor parallelFor =
    options.parallelFor ? options.parallelFor : threadParallelFor(options.threads);
  const long long n = grid.voxelCount();
  RotationCoefficientCounts result;
  std::vector<int> centreTet(static_cast<std::size_t>(n), -1);

  const std::array<int, 3>& dims = grid.dims;
  const Eigen::Vector3d& origin = grid.origin;
  const Eigen::Vector3d& spacing = grid.spacing;
  const int nx = dims[0], ny = dims[1];
  auto centre = [&](long long v, int c[3]) {
    c[0] = static_cast<int>(v % nx);
    c[1] = static_cast<int>((v / nx) % ny);
    c[2] = static_cast<int>(v / (static_cast<long long>(nx) * ny));
    return Eigen::Vector3d(
      origin[0] + c[0] * spacing[0], origin[1] + c[1] * spacing[1], origin[2] + c[2] * spacing[2]);
  };

  // 1. Locate the voxel centres (exact; the tie rule makes it independent of the cell order).
  const bool located = runTransportBatches(
    n, parallelFor, options.progress, 0.0, 0.1, [&](long long begin, long long end) {
      for (long long v = begin; v < end; ++v) {
        int c[3];
        const Eigen::Vector3d x = centre(v, c);
        const int tet = mesh.findTet(x);
        centreTet[static_cast<std::size_t>(v)] = tet;
        out.mask[v] = tet >= 0 ? 1 : 0;
        double* a9 = out.metricSqrt + 9 * v;
        if (tet >= 0) {
          matrixToRowMajor9(connection.metricSqrt(tet, x), a9);
        } else {
          std::fill(a9, a9 + 9, 0.0);
        }
      }
    });
  if (!located) {
    result.aborted = true;
    return result;
  }

  // 2. Transports to the +x, +y, +z neighbours.
  TransportSettings settings;
  settings.epsilon = options.epsilon;
  settings.maxDepth = options.maximumSubdivisionDepth;
  MeshTransporterPool pool(mesh, connection, settings);
  const long long stride[3] = {1, nx, static_cast<long long>(nx) * ny};
  const bool transported = runTransportBatches(
    n, parallelFor, options.progress, 0.1, 1.0, [&](long long begin, long long end) {
      std::unique_ptr<MeshTransporter> transporter = pool.take();
      for (long long v = begin; v < end; ++v) {
        int c[3];
        const Eigen::Vector3d q = centre(v, c);
        const int qTet = centreTet[static_cast<std::size_t>(v)];
        for (int a = 0; a < 3; ++a) {
          double* quatOut = out.rotations[a] + 4 * v;
          unsigned char& valid = out.pairValid[3 * v + a];
          valid = 0;
          quatOut[0] = 1.0; // identity unless the pair is valid
          quatOut[1] = quatOut[2] = quatOut[3] = 0.0;
          if (qTet >= 0 && c[a] + 1 < dims[a] &&
              centreTet[static_cast<std::size_t>(v + stride[a])] >= 0) {
            Eigen::Vector3d p = q;
            p[a] = origin[a] + (c[a] + 1) * spacing[a];
            const SegmentTransport t = transporter->transport(q, p, qTet);
            if (t.valid) {
              const Eigen::Vector4d quat = quaternionFromRotation(t.rotation);
              std::copy(quat.data(), quat.data() + 4, quatOut);
              valid = 1;
            }
          }
        }
      }
      // Not returned on an exception: the loop is abandoned then, and so are its counters.
      pool.give(std::move(transporter));
    });
  if (!transported) {
    result.aborted = true;
    return result;
  }
  pool.addStatistics(result.statistics, result.tetsVisited);

  for (long long v = 0; v < n; ++v) {
    int c[3];
    centre(v, c);
    for (int a = 0; a < 3; ++a) {
      if (c[a] + 1 < dims[a] && !out.pairValid[3 * v + a]) {
        ++result.invalidPairs;
      }
    }
  }
  return result;
}
} // namespace mf
