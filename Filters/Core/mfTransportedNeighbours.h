#ifndef mfTransportedNeighbours_h
#define mfTransportedNeighbours_h
// The frame optimiser's neighbour values moved to each voxel, D(R_qp) x_q for every link (q the
// neighbour, p the voxel), for a run of consecutive voxels at a time: the transports of the run
// go through applyWignerBatch (mfWignerBatch.h) four at a time instead of one WignerD each,
// which is what the Laplacian, the heat step's start and the energy spend their time on. With
// double work vectors the values are those of WignerD(T).apply / applyTranspose bit for bit; with
// the compact float ones they come from the float lanes (applyWignerBatchFloat, eight at a
// time, within a few float roundings of them: the vectors themselves are stored rounded to
// float), and the x links inside a run take both directions of their transport at once
// (applyWignerPairsFloat, the same bits).
#include "mfFrameLevels.h"
#include "mfWignerBatch.h"

#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace mf {
/// Runs of up to kRun voxels: 6 x kRun transported values (V: SH9 or float) stay in the
/// first-level cache.
template<class V>
class TransportedNeighbours
{
public:
  static constexpr int kRun = 32;

  /// Computes the values of voxels [b, e), e - b <= kRun, from the field x.
  void fill(const FrameLevel& L, const std::vector<V>& x, long long b, long long e)
  {
    this->Begin = b;
    const VoxelGrid& g = L.grid();
    const FrameFieldInput& in = *L.in;
    for (int a = 0; a < 3; ++a) {
      if constexpr (!std::is_same_v<V, SH9>) {
        if (a == 0) {
          this->fillXPairs(L, x, b, e);
          continue;
        }
      }
      const long long s = voxelStride(g, a);
      for (int minus = 0; minus < 2; ++minus) {
        const int slot = 2 * a + minus;
        int count = 0;
        for (long long v = b; v < e; ++v) {
          const std::uint8_t l = L.links[static_cast<std::size_t>(v)];
          if (!(minus ? minusLink(l, a) : plusLink(l, a)))
            continue;
          // +a: q = v + e_a, R_qp = T_a[v]^T; -a: q = v - e_a, R_qp = T_a[q].
          const long long q = minus ? v - s : v + s;
          const Eigen::Quaterniond t = in.transportAt(a, minus ? q : v);
          const int i = static_cast<int>(v - b);
          V& out = this->Value[slot][i];
          const V& xq = x[static_cast<std::size_t>(q)];
          if (isIdentityTransport(t, L.identityTolerance2)) {
            out = xq;
            continue;
          }
          this->Items[count++] = Item{t.w(), t.x(), t.y(), t.z(), xq.data(), out.data()};
        }
        if constexpr (std::is_same_v<V, SH9>)
          applyWignerBatch(this->Items, count, !minus);
        else
          applyWignerBatchFloat(this->Items, count, !minus);
      }
    }
  }

  /// f(weight, D(R_qp) x_q) for every link of v (in [b, e) of the last fill), in the order of
  /// the link bits: +x, -x, +y, -y, +z, -z.
  template<class F>
  void forEach(const FrameLevel& L, long long v, const F& f) const
  {
    const std::uint8_t l = L.links[static_cast<std::size_t>(v)];
    const int i = static_cast<int>(v - this->Begin);
    for (int a = 0; a < 3; ++a) {
      if (plusLink(l, a))
        f(L.weight[a], asDouble(this->Value[2 * a][i]));
      if (minusLink(l, a))
        f(L.weight[a], asDouble(this->Value[2 * a + 1][i]));
    }
  }

private:
  // The x links of [b, e) in the float lanes, each pair (v, v + 1) inside the run once for both
  // directions (applyWignerPairsFloat: its phases once; the same bits as one item per direction):
  // +x of v is D(T_x[v])^T x_{v+1}, -x of v + 1 is D(T_x[v]) x_v. The run's ends link outside it
  // one way only: the -x of b and the +x of e - 1 are single items.
  void fillXPairs(const FrameLevel& L, const std::vector<V>& x, long long b, long long e)
  {
    const FrameFieldInput& in = *L.in;
    // At most one single item each way: the +x one in Items[0], the -x one in Items[1]; single()
    // returns how many items it made (0 for an identity transport, whose value is xq).
    int pairs = 0, plus = 0, minus = 0;
    const auto single = [&](const Eigen::Quaterniond& t, const V& xq, V& out, int slot) {
      if (isIdentityTransport(t, L.identityTolerance2)) {
        out = xq;
        return 0;
      }
      this->Items[slot] = Item{t.w(), t.x(), t.y(), t.z(), xq.data(), out.data()};
      return 1;
    };
    if (minusLink(L.links[static_cast<std::size_t>(b)], 0))
      minus =
        single(in.transportAt(0, b - 1), x[static_cast<std::size_t>(b - 1)], this->Value[1][0], 1);
    for (long long v = b; v < e; ++v) {
      if (!plusLink(L.links[static_cast<std::size_t>(v)], 0))
        continue;
      const Eigen::Quaterniond t = in.transportAt(0, v);
      const int i = static_cast<int>(v - b);
      const V& xq = x[static_cast<std::size_t>(v + 1)];
      if (v + 1 == e) {
        plus = single(t, xq, this->Value[0][i], 0);
      } else if (isIdentityTransport(t, L.identityTolerance2)) {
        this->Value[0][i] = xq;
        this->Value[1][i + 1] = x[static_cast<std::size_t>(v)];
      } else {
        this->Pairs[pairs++] =
          WignerPairItemF{Item{t.w(), t.x(), t.y(), t.z(), xq.data(), this->Value[0][i].data()},
                          x[static_cast<std::size_t>(v)].data(),
                          this->Value[1][i + 1].data()};
      }
    }
    applyWignerPairsFloat(this->Pairs, pairs);
    applyWignerBatchFloat(this->Items, plus, true);
    applyWignerBatchFloat(this->Items + 1, minus, false);
  }

  // Double work vectors go through the double lanes (the values of WignerD bit for bit), float
  // ones (the compact default) through the float lanes, which read them as stored.
  // (The float lanes compute in float, so their values are stored without loss as float.)
  using Item = std::conditional_t<std::is_same_v<V, SH9>, WignerBatchItem, WignerBatchItemF>;
  static const SH9& asDouble(const SH9& t) { return t; }
  static SH9 asDouble(const Eigen::Matrix<float, 9, 1>& t) { return t.template cast<double>(); }

  long long Begin = 0;
  V Value[6][kRun];
  Item Items[kRun];
  std::conditional_t<std::is_same_v<V, SH9>, char, WignerPairItemF> Pairs[kRun];
};

/// body(v, neighbours) for v = b..e-1 in order, the neighbours filled run by run.
template<class V, class Body>
void forEachWithNeighbours(const FrameLevel& L,
                           const std::vector<V>& x,
                           long long b,
                           long long e,
                           const Body& body)
{
  TransportedNeighbours<V> n;
  for (long long r = b; r < e; r += TransportedNeighbours<V>::kRun) {
    const long long re = std::min<long long>(e, r + TransportedNeighbours<V>::kRun);
    n.fill(L, x, r, re);
    for (long long v = r; v < re; ++v)
      body(v, static_cast<const TransportedNeighbours<V>&>(n));
  }
}
} // namespace mf

#endif
