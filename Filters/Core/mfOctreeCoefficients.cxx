#include "mfOctreeCoefficients.h"

#include "mfRotation.h"
#include "mfTransporterPool.h"

#include <algorithm>

namespace mf {
OctreeCoefficients computeOctreeCoefficients(const TetMesh& mesh,
                                             const Connection& connection,
                                             const Octree& tree,
                                             const OctreeLeaves& leaves,
                                             const RotationCoefficientOptions& options)
{
  options.validate();
  const ParallelFor parallelFor =
    options.parallelFor ? options.parallelFor : threadParallelFor(options.threads);
  OctreeCoefficients out;
  const long long n = leaves.size();
  out.faces = octreeFaces(tree, leaves);
  out.mask.assign(static_cast<std::size_t>(n), 0);
  out.metricSqrt.assign(static_cast<std::size_t>(n), Eigen::Matrix3d::Zero());
  std::vector<int> centreTet(static_cast<std::size_t>(n), -1);
  std::vector<Eigen::Vector3d> centre(static_cast<std::size_t>(n));

  // 1. Locate the leaf centres (exact; the tie rule makes it independent of the cell order).
  const bool located = runTransportBatches(
    n, parallelFor, options.progress, 0.0, 0.1, [&](long long begin, long long end) {
      for (long long l = begin; l < end; ++l) {
        const Eigen::Vector3d x = tree.centre(leaves.nodes[static_cast<std::size_t>(l)]);
        centre[static_cast<std::size_t>(l)] = x;
        const int tet = mesh.findTet(x);
        centreTet[static_cast<std::size_t>(l)] = tet;
        if (tet >= 0) {
          out.mask[static_cast<std::size_t>(l)] = 1;
          out.metricSqrt[static_cast<std::size_t>(l)] = connection.metricSqrt(tet, x);
        }
      }
    });
  if (!located) {
    out.aborted = true;
    return out;
  }

  // 2. Only the faces between two inside leaves couple anything: the others are dropped here
  // (half the faces of a boundary-refined tree straddle the surface).
  out.faces.erase(std::remove_if(out.faces.begin(),
                                 out.faces.end(),
                                 [&](const OctreeFace& f) {
                                   return centreTet[static_cast<std::size_t>(f.lower)] < 0 ||
                                          centreTet[static_cast<std::size_t>(f.upper)] < 0;
                                 }),
                  out.faces.end());
  out.faces.shrink_to_fit();

  // 3. One transport per face, lower centre to upper centre.
  const long long nf = static_cast<long long>(out.faces.size());
  out.transport.assign(static_cast<std::size_t>(nf), Eigen::Quaterniond::Identity());
  out.faceValid.assign(static_cast<std::size_t>(nf), 0);
  TransportSettings settings;
  settings.epsilon = options.epsilon;
  settings.maxDepth = options.maximumSubdivisionDepth;
  MeshTransporterPool pool(mesh, connection, settings);
  const bool transported = runTransportBatches(
    nf, parallelFor, options.progress, 0.1, 1.0, [&](long long begin, long long end) {
      std::unique_ptr<MeshTransporter> transporter = pool.take();
      for (long long f = begin; f < end; ++f) {
        const OctreeFace& face = out.faces[static_cast<std::size_t>(f)];
        const int qTet = centreTet[static_cast<std::size_t>(face.lower)];
        if (qTet < 0 || centreTet[static_cast<std::size_t>(face.upper)] < 0)
          continue;
        const SegmentTransport t =
          transporter->transport(centre[static_cast<std::size_t>(face.lower)],
                                 centre[static_cast<std::size_t>(face.upper)],
                                 qTet);
        if (t.valid) {
          const Eigen::Vector4d q = quaternionFromRotation(t.rotation);
          out.transport[static_cast<std::size_t>(f)] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
          out.faceValid[static_cast<std::size_t>(f)] = 1;
        }
      }
      // Not returned on an exception: the loop is abandoned then, and so are its counters.
      pool.give(std::move(transporter));
    });
  if (!transported) {
    out.aborted = true;
    return out;
  }
  pool.addStatistics(out.statistics, out.tetsVisited);
  for (long long f = 0; f < nf; ++f)
    out.invalidPairs += out.faceValid[static_cast<std::size_t>(f)] ? 0 : 1;
  return out;
}
} // namespace mf
