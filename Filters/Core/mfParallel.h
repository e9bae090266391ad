#ifndef mfParallel_h
#define mfParallel_h
// The kernel's one threading interface. Every parallel loop of the kernel goes through a
// ParallelFor hook, so the caller decides how threads are made: the kernel's own pool
// (threadParallelFor, used by the CLI-free kernel tests and by default), or vtkSMPTools in the
// VTK filters (vtkMFThreads.h), which then honours the application's backend and thread count.
//
// Work is split into fixed blocks of kBlockSize indices. Reductions sum per-block partials in
// block order, so results do not depend on the thread count or on the scheduling.
#include <algorithm>
#include <array>
#include <functional>
#include <vector>

namespace mf {

/// Runs body(b) for every b in [0, n) (b = a block index), possibly concurrently; returns when all
/// are done. body may throw; the hook must then rethrow one of the exceptions after all
/// concurrently running calls have finished (threadParallelFor does).
using ParallelFor = std::function<void(long long n, const std::function<void(long long)>& body)>;

/// A ParallelFor with a persistent pool of std::threads (threads <= 0:
/// std::thread::hardware_concurrency(); 1: runs inline). Blocks are handed out dynamically through
/// an atomic counter. The pool lives as long as the returned function (and its copies).
ParallelFor threadParallelFor(int threads = 0);

/// Indices per block of a BlockLoop.
constexpr long long kBlockSize = 1024;

/// A loop over [0, n) in blocks of kBlockSize through a ParallelFor, with deterministic sums.
/// One block (n <= kBlockSize) runs inline without calling the hook.
class BlockLoop
{
public:
  BlockLoop(const ParallelFor& parallelFor, long long n)
    : ParallelForHook(parallelFor), N(n), Count((n + kBlockSize - 1) / kBlockSize)
  {
  }

  long long size() const { return this->N; }

  /// f(begin, end) for every block.
  template<class F>
  void run(const F& f) const
  {
    this->forEachBlock([&](long long b) { f(this->begin(b), this->end(b)); });
  }

  /// Sum of K per-block partials; f(begin, end, double partial[K]) adds into partial (zeroed).
  /// The partials are added in block order, whatever the thread count.
  template<int K, class F>
  std::array<double, K> sum(const F& f) const
  {
    std::vector<std::array<double, K>> partial(static_cast<std::size_t>(this->Count));
    this->forEachBlock([&](long long b) {
      std::array<double, K> s;
      s.fill(0.0);
      f(this->begin(b), this->end(b), s.data());
      partial[static_cast<std::size_t>(b)] = s;
    });
    std::array<double, K> total;
    total.fill(0.0);
    for (const auto& s : partial)
      for (int k = 0; k < K; ++k)
        total[k] += s[k];
    return total;
  }

private:
  long long begin(long long b) const { return b * kBlockSize; }
  long long end(long long b) const { return std::min(this->N, (b + 1) * kBlockSize); }

  template<class Body>
  void forEachBlock(const Body& body) const
  {
    if (this->Count <= 1) {
      for (long long b = 0; b < this->Count; ++b)
        body(b);
    } else {
      this->ParallelForHook(this->Count, body);
    }
  }

  const ParallelFor& ParallelForHook;
  long long N;
  long long Count;
};

} // namespace mf

#endif
