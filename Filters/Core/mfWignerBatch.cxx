#include "mfWignerBatch.h"

#include "mfWignerFactors.h"

#include <cmath>
#include <limits>

// The kernel is written once with GCC/Clang vector extensions (4 doubles) and compiled twice:
// for the portable target (SSE2 on x86-64: two instructions per operation) and for AVX2, picked
// at run time. The AVX2 copy enables neither FMA nor anything that could contract a * b + c, so
// both copies round exactly as WignerD does: the phases and factors are the templates of
// mfWignerFactors.h that WignerD runs in double.
#if defined(__GNUC__) && defined(__x86_64__)
#define MF_WIGNER_BATCH_DISPATCH 1
#endif
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi" // the 32-byte vectors never cross a non-inlined call
#endif

namespace mf {
namespace {
typedef double V4 __attribute__((vector_size(32)));
typedef long long M4 __attribute__((vector_size(32)));
#define MF_LANES inline __attribute__((always_inline))

MF_LANES V4 sqrt4(const V4& a)
{
  V4 r;
  for (int l = 0; l < 4; ++l)
    r[l] = std::sqrt(a[l]);
  return r;
}

// eulerPhases' generic case in four lanes; ok[l] = 0 where that lane needs the one-at-a-time
// code (beta near 0 or pi, or an invalid quaternion, which WignerD reports).
MF_LANES M4 phases4(const V4& w, const V4& x, const V4& y, const V4& z, V4 C[3][4], V4 S[3][4])
{
  const V4 r1sq = w * w + z * z;
  const V4 r2sq = x * x + y * y;
  const V4 nsq = r1sq + r2sq;
  const V4 inv = 1.0 / nsq;
  const V4 pp = r1sq * r2sq;
  const M4 ok = (nsq > 0.0) & (nsq < std::numeric_limits<double>::infinity()) & (pp > 1e-200);
  wigner::genericPhases<V4>(w, x, y, z, r1sq, r2sq, inv, sqrt4(pp), C, S);
  return ok;
}

// Four items (the last group padded with copies of its first item, whose results are dropped).
template<bool Transpose>
MF_LANES void group4(const WignerBatchItem* items, int m)
{
  const WignerBatchItem& i0 = items[0];
  const WignerBatchItem& i1 = items[m > 1 ? 1 : 0];
  const WignerBatchItem& i2 = items[m > 2 ? 2 : 0];
  const WignerBatchItem& i3 = items[m > 3 ? 3 : 0];
  const V4 w = {i0.w, i1.w, i2.w, i3.w}, x = {i0.x, i1.x, i2.x, i3.x};
  const V4 y = {i0.y, i1.y, i2.y, i3.y}, z = {i0.z, i1.z, i2.z, i3.z};
  V4 v[9] = {};
  for (int k = 0; k < 9; ++k)
    v[k] = V4{i0.in[k], i1.in[k], i2.in[k], i3.in[k]};
  V4 C[3][4], S[3][4], out[9];
  const M4 ok = phases4(w, x, y, z, C, S);
  if (Transpose)
    wigner::applyTranspose<V4>(C, S, v, out);
  else
    wigner::apply<V4>(C, S, v, out);
  for (int l = 0; l < m; ++l) {
    const WignerBatchItem& it = items[l];
    if (ok[l]) {
      for (int k = 0; k < 9; ++k)
        it.out[k] = out[k][l];
    } else {
      const WignerD d(Eigen::Quaterniond(it.w, it.x, it.y, it.z));
      const Eigen::Map<const SH9> in(it.in);
      Eigen::Map<SH9>(it.out) = Transpose ? d.applyTranspose(in) : d.apply(in);
    }
  }
}

MF_LANES void batch(const WignerBatchItem* items, int n, bool transpose)
{
  for (int i = 0; i < n; i += 4) {
    const int m = n - i < 4 ? n - i : 4;
    if (transpose)
      group4<true>(items + i, m);
    else
      group4<false>(items + i, m);
  }
}

void batchPortable(const WignerBatchItem* items, int n, bool transpose)
{
  batch(items, n, transpose);
}

#ifdef MF_WIGNER_BATCH_DISPATCH
__attribute__((target("avx2"))) void batchAvx2(const WignerBatchItem* items, int n, bool transpose)
{
  batch(items, n, transpose);
}

bool hasAvx2()
{
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif
} // namespace

void applyWignerBatch(const WignerBatchItem* items, int n, bool transpose, bool portable)
{
#ifdef MF_WIGNER_BATCH_DISPATCH
  if (!portable && hasAvx2()) {
    batchAvx2(items, n, transpose);
    return;
  }
#endif
  batchPortable(items, n, transpose);
}

bool wignerBatchUsesAvx2()
{
#ifdef MF_WIGNER_BATCH_DISPATCH
  return hasAvx2();
#else
  return false;
#endif
}
} // namespace mf
