#ifndef mfTransporterPool_h
#define mfTransporterPool_h
// How the coefficient stages (mfRotationCoefficients.h on the voxel grid, mfOctreeCoefficients.h
// on the octree) run many transports through a ParallelFor: a pool of MeshTransporters, one per
// concurrently running block (a transporter holds a walker and scratch buffers and must not be
// shared), and batches of blocks with progress reports between them.
#include "mfParallel.h"
#include "mfTransport.h"

#include <algorithm>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace mf {
/// Items per block handed to the ParallelFor: small enough to balance a few transports per item
/// over many threads, large enough that taking a transporter from the pool is free.
constexpr long long kTransportBlockSize = 256;

/// Which transporter a block gets never changes its results.
class MeshTransporterPool
{
public:
  MeshTransporterPool(const TetMesh& mesh, const Connection& connection, TransportSettings settings)
    : Mesh(mesh), Conn(connection), Settings(settings)
  {
  }

  std::unique_ptr<MeshTransporter> take();
  void give(std::unique_ptr<MeshTransporter> t);
  /// Counters summed over every transporter made (all are back in the pool after a loop).
  void addStatistics(TransportStats& stats, long long& tetsVisited) const;

private:
  const TetMesh& Mesh;
  const Connection& Conn;
  TransportSettings Settings;
  std::mutex Mutex;
  std::vector<std::unique_ptr<MeshTransporter>> Free;
};

/// Runs work(begin, end) over [0, n) in blocks of kTransportBlockSize, in batches; between
/// batches (on this thread) reports progress from..to and stops if the callback says so. Returns
/// false when stopped.
template<class Work>
bool runTransportBatches(long long n,
                         const ParallelFor& parallelFor,
                         const std::function<bool(double)>& progress,
                         double from,
                         double to,
                         const Work& work)
{
  const long long batch = std::max<long long>(4096, n / 64);
  for (long long b0 = 0; b0 < n; b0 += batch) {
    const long long b1 = std::min(n, b0 + batch);
    const long long blocks = (b1 - b0 + kTransportBlockSize - 1) / kTransportBlockSize;
    parallelFor(blocks, [&](long long b) {
      const long long begin = b0 + b * kTransportBlockSize;
      work(begin, std::min(b1, begin + kTransportBlockSize));
    });
    if (progress && !progress(from + (to - from) * double(b1) / double(n))) {
      return false;
    }
  }
  return true;
}
} // namespace mf

#endif
