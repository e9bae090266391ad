#include "mfWignerBatch.h"

#include "mfWignerFactors.h"

#include <cmath>
#include <limits>

// The kernel is written once with GCC/Clang vector extensions (4 doubles) and compiled twice:
// for the portable target (SSE2 on x86-64: two instructions per operation) and for AVX2, picked
// at run time. The AVX2 copy enables neither FMA nor anything that could contract a * b + c, so
// both copies round exactly as WignerD does: the phases and factors are the templates of
// mfWignerFactors.h that WignerD runs in double. The float kernel (8 floats, applyWignerBatchFloat)
// runs the same factor templates with float constants and its own phases, twice as many lanes
// per instruction; it is not meant to round as WignerD does (testWignerBatch bounds its error).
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
typedef float F8 __attribute__((vector_size(32)));
typedef float F4 __attribute__((vector_size(16)));
// Unaligned views (a vector of 9 floats starts anywhere): loads and stores in registers, not
// through a copy on the stack.
typedef float F8u __attribute__((vector_size(32), aligned(4), may_alias));
typedef double V4u __attribute__((vector_size(32), aligned(8), may_alias));
typedef double D4 __attribute__((vector_size(32)));
typedef int M8 __attribute__((vector_size(32)));
#define MF_LANES inline __attribute__((always_inline))

MF_LANES V4 sqrt4(const V4& a)
{
  V4 r;
  for (int l = 0; l < 4; ++l)
    r[l] = std::sqrt(a[l]);
  return r;
}

MF_LANES F8 sqrt8(const F8& a)
{
  F8 r;
  for (int l = 0; l < 8; ++l)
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

// The phases in float: e^{i alpha} = a^ b^, e^{i gamma} = a^ conj(b^) with the unit complex
// numbers a^ = (w + iz) / |a|, b^ = (y - ix) / |b| (genericPhases' a b / p, one factor at a time,
// so that no product of two small squares can underflow), and e^{i beta} as there. Where
// |b|^2 <= 1e-20 |q|^2 (beta below 2e-10) b^ is taken as 1, where |a|^2 is that small a^ is:
// D(R) then depends only on alpha + gamma (alpha - gamma), which a^ b^ and a^ conj(b^) still give,
// and the rest moves D by O(beta) (pi - beta), far below float rounding. ok[l] = 0 where |q|^2 is
// outside [1e-10, 1e30] (float range) or not finite: that lane takes WignerD in double.
// c[k], s[k]: cos and sin of alpha, beta, gamma (k = 0, 1, 2); their multiples are formed where
// they are used (applyFloat), so that fewer vectors live at once.
MF_LANES M8 phases8(const F8& w, const F8& x, const F8& y, const F8& z, F8 c[3], F8 s[3])
{
  const F8 r1sq = w * w + z * z;
  const F8 r2sq = x * x + y * y;
  const F8 nsq = r1sq + r2sq;
  const F8 inv = 1.0f / nsq;
  const F8 ra = sqrt8(r1sq), rb = sqrt8(r2sq);
  const M8 aOk = r1sq > 1e-20f * nsq, bOk = r2sq > 1e-20f * nsq;
  const F8 ia = 1.0f / ra, ib = 1.0f / rb;
  const F8 zero = {}, one = zero + 1.0f;
  const F8 aw = aOk ? w * ia : one, az = aOk ? z * ia : zero;
  const F8 by = bOk ? y * ib : one, bx = bOk ? x * ib : zero;
  c[0] = aw * by + az * bx;
  s[0] = az * by - aw * bx;
  c[1] = (r1sq - r2sq) * inv;
  s[1] = 2.0f * ra * rb * inv;
  c[2] = aw * by - az * bx;
  s[2] = aw * bx + az * by;
  return (nsq >= 1e-10f) & (nsq <= 1e30f);
}

// wigner::apply / applyTranspose with the multiples of each angle formed just before its Dz.
template<bool Transpose>
MF_LANES void applyFloat(const F8 c[3], const F8 s[3], const F8* v, F8* out)
{
  F8 C[4], S[4], a[9], b[9];
  const int first = Transpose ? 0 : 2, last = Transpose ? 2 : 0;
  wigner::powers<F8, float>(c[first], s[first], C, S);
  if (Transpose)
    wigner::dzT<F8>(C, S, v, a);
  else
    wigner::dz<F8>(C, S, v, a);
  wigner::xMul<F8, float>(a, b);
  wigner::powers<F8, float>(c[1], s[1], C, S);
  if (Transpose)
    wigner::dzT<F8>(C, S, b, a);
  else
    wigner::dz<F8>(C, S, b, a);
  wigner::xTMul<F8, float>(a, b);
  wigner::powers<F8, float>(c[last], s[last], C, S);
  if (Transpose)
    wigner::dzT<F8>(C, S, b, out);
  else
    wigner::dz<F8>(C, S, b, out);
}

// The 8 x 8 transpose of r (r[l][k] -> r[k][l]) in 24 shuffles, the usual unpack / shufps /
// 128-bit-lane sequence: it turns 8 items' first 8 floats into 8 lane vectors and back.
#define MF_SHUF8(a, b, i0, i1, i2, i3, i4, i5, i6, i7)                                             \
  __builtin_shufflevector(a, b, i0, i1, i2, i3, i4, i5, i6, i7)
MF_LANES void transpose8(F8 r[8])
{
  F8 t[8], u[8];
  for (int p = 0; p < 4; ++p) {
    t[2 * p] = MF_SHUF8(r[2 * p], r[2 * p + 1], 0, 8, 1, 9, 4, 12, 5, 13);
    t[2 * p + 1] = MF_SHUF8(r[2 * p], r[2 * p + 1], 2, 10, 3, 11, 6, 14, 7, 15);
  }
  for (int h = 0; h < 2; ++h) {
    u[4 * h] = MF_SHUF8(t[4 * h], t[4 * h + 2], 0, 1, 8, 9, 4, 5, 12, 13);
    u[4 * h + 1] = MF_SHUF8(t[4 * h], t[4 * h + 2], 2, 3, 10, 11, 6, 7, 14, 15);
    u[4 * h + 2] = MF_SHUF8(t[4 * h + 1], t[4 * h + 3], 0, 1, 8, 9, 4, 5, 12, 13);
    u[4 * h + 3] = MF_SHUF8(t[4 * h + 1], t[4 * h + 3], 2, 3, 10, 11, 6, 7, 14, 15);
  }
  for (int k = 0; k < 4; ++k) {
    r[k] = MF_SHUF8(u[k], u[k + 4], 0, 1, 2, 3, 8, 9, 10, 11);
    r[k + 4] = MF_SHUF8(u[k], u[k + 4], 4, 5, 6, 7, 12, 13, 14, 15);
  }
}

// Eight items in and out of the lanes (the last group padded with copies of its first item,
// whose results are dropped). Shuffles (AVX2): whole-vector loads and stores moved by shuffles,
// as lane by lane writes would go through the stack, where a 32-byte load of smaller stores
// stalls store forwarding; every vector has 9 floats, so its first 8 are one 32-byte vector.
// Without AVX the 32-byte shuffles become scalar code, so the portable copy moves lane by lane.
// Either way the lanes hold the same values: the two copies give the same bits.
template<bool Shuffles>
MF_LANES void loadVectors8(const float* const in[8], F8 v[9])
{
  if (!Shuffles) {
    for (int l = 0; l < 8; ++l)
      for (int k = 0; k < 9; ++k)
        v[k][l] = in[l][k];
    return;
  }
  for (int l = 0; l < 8; ++l)
    v[l] = *reinterpret_cast<const F8u*>(in[l]);
  v[8] = F8{in[0][8], in[1][8], in[2][8], in[3][8], in[4][8], in[5][8], in[6][8], in[7][8]};
  transpose8(v);
}

template<bool Shuffles>
MF_LANES void loadItems8(const WignerBatchItemF* const it[8], F8& w, F8& x, F8& y, F8& z, F8 v[9])
{
  const float* in[8];
  for (int l = 0; l < 8; ++l)
    in[l] = it[l]->in;
  loadVectors8<Shuffles>(in, v);
  if (!Shuffles) {
    for (int l = 0; l < 8; ++l) {
      w[l] = static_cast<float>(it[l]->w);
      x[l] = static_cast<float>(it[l]->x);
      y[l] = static_cast<float>(it[l]->y);
      z[l] = static_cast<float>(it[l]->z);
    }
    return;
  }
  F4 q[8];
  for (int l = 0; l < 8; ++l) {
    // w, x, y, z are consecutive.
    q[l] = __builtin_convertvector(V4(*reinterpret_cast<const V4u*>(&it[l]->w)), F4);
  }
  F8 Q[4];
  for (int l = 0; l < 4; ++l)
    Q[l] = __builtin_shufflevector(q[l], q[l + 4], 0, 1, 2, 3, 4, 5, 6, 7);
  const F8 u0 = MF_SHUF8(Q[0], Q[1], 0, 8, 1, 9, 4, 12, 5, 13);
  const F8 u1 = MF_SHUF8(Q[0], Q[1], 2, 10, 3, 11, 6, 14, 7, 15);
  const F8 u2 = MF_SHUF8(Q[2], Q[3], 0, 8, 1, 9, 4, 12, 5, 13);
  const F8 u3 = MF_SHUF8(Q[2], Q[3], 2, 10, 3, 11, 6, 14, 7, 15);
  w = MF_SHUF8(u0, u2, 0, 1, 8, 9, 4, 5, 12, 13);
  x = MF_SHUF8(u0, u2, 2, 3, 10, 11, 6, 7, 14, 15);
  y = MF_SHUF8(u1, u3, 0, 1, 8, 9, 4, 5, 12, 13);
  z = MF_SHUF8(u1, u3, 2, 3, 10, 11, 6, 7, 14, 15);
}

// The result of lane l to item i (out as applyFloat left it, transposed back where Shuffles);
// where the lane was not ok, WignerD in double.
template<bool Transpose, bool Shuffles>
MF_LANES void storeItem(const WignerBatchItemF& i, bool ok, const F8 out[9], int l)
{
  if (!ok) {
    const WignerD d(Eigen::Quaterniond(i.w, i.x, i.y, i.z));
    const SH9 in = Eigen::Map<const Eigen::Matrix<float, 9, 1>>(i.in).cast<double>();
    Eigen::Map<Eigen::Matrix<float, 9, 1>>(i.out) =
      (Transpose ? d.applyTranspose(in) : d.apply(in)).cast<float>();
  } else if (Shuffles) {
    *reinterpret_cast<F8u*>(i.out) = out[l];
    i.out[8] = out[8][l];
  } else {
    for (int k = 0; k < 9; ++k)
      i.out[k] = out[k][l];
  }
}

// D(R) v (or D^T) in the lanes, stored to item(l) for the m lanes in use.
template<bool Transpose, bool Shuffles, class ItemOf>
MF_LANES void applyAndStore(const F8 c[3],
                            const F8 s[3],
                            const F8* v,
                            const M8& ok,
                            int m,
                            const ItemOf& item)
{
  F8 out[9];
  applyFloat<Transpose>(c, s, v, out);
  if (Shuffles)
    transpose8(out);
  for (int l = 0; l < m; ++l)
    storeItem<Transpose, Shuffles>(item(l), ok[l], out, l);
}

template<bool Transpose, bool Shuffles>
MF_LANES void group8(const WignerBatchItemF* items, int m)
{
  const WignerBatchItemF* it[8];
  for (int l = 0; l < 8; ++l)
    it[l] = items + (l < m ? l : 0);
  F8 w, x, y, z, v[9] = {}, c[3], s[3];
  loadItems8<Shuffles>(it, w, x, y, z, v);
  const M8 ok = phases8(w, x, y, z, c, s);
  applyAndStore<Transpose, Shuffles>(
    c, s, v, ok, m, [&](int l) -> const WignerBatchItemF& { return items[l]; });
}

// Both directions of eight transports: the phases once, then D^T on t.in and D on in (the second
// vectors loaded after the first are stored, so that fewer vectors live at once). The same
// operations as group8<true> on the t items and group8<false> on the others: the same bits.
template<bool Shuffles>
MF_LANES void pairs8(const WignerPairItemF* items, int m)
{
  const WignerBatchItemF* it[8];
  const float* in[8];
  for (int l = 0; l < 8; ++l) {
    it[l] = &items[l < m ? l : 0].t;
    in[l] = items[l < m ? l : 0].in;
  }
  F8 w, x, y, z, v[9] = {}, c[3], s[3];
  loadItems8<Shuffles>(it, w, x, y, z, v);
  const M8 ok = phases8(w, x, y, z, c, s);
  applyAndStore<true, Shuffles>(
    c, s, v, ok, m, [&](int l) -> const WignerBatchItemF& { return items[l].t; });
  loadVectors8<Shuffles>(in, v);
  applyAndStore<false, Shuffles>(c, s, v, ok, m, [&](int l) {
    const WignerPairItemF& p = items[l];
    return WignerBatchItemF{p.t.w, p.t.x, p.t.y, p.t.z, p.in, p.out};
  });
}

template<bool Shuffles>
MF_LANES void batchFloat(const WignerBatchItemF* items, int n, bool transpose)
{
  for (int i = 0; i < n; i += 8) {
    const int m = n - i < 8 ? n - i : 8;
    if (transpose)
      group8<true, Shuffles>(items + i, m);
    else
      group8<false, Shuffles>(items + i, m);
  }
}

void batchPortable(const WignerBatchItemF* items, int n, bool transpose)
{
  batchFloat<false>(items, n, transpose);
}

template<bool Shuffles>
MF_LANES void batchPairs(const WignerPairItemF* items, int n)
{
  for (int i = 0; i < n; i += 8)
    pairs8<Shuffles>(items + i, n - i < 8 ? n - i : 8);
}

void batchPortable(const WignerPairItemF* items, int n, bool)
{
  batchPairs<false>(items, n);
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

__attribute__((target("avx2"))) void batchAvx2(const WignerBatchItemF* items, int n, bool transpose)
{
  batchFloat<true>(items, n, transpose);
}

__attribute__((target("avx2"))) void batchAvx2(const WignerPairItemF* items, int n, bool)
{
  batchPairs<true>(items, n);
}

bool hasAvx2()
{
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif
} // namespace

namespace {
// The AVX2 copy for the double or the float lanes (by the item type) where the machine has it and
// the caller allows it, else the portable one.
template<class Item>
void dispatch(const Item* items, int n, bool transpose, bool portable)
{
#ifdef MF_WIGNER_BATCH_DISPATCH
  if (!portable && hasAvx2()) {
    batchAvx2(items, n, transpose);
    return;
  }
#else
  (void)portable;
#endif
  batchPortable(items, n, transpose);
}
} // namespace

void applyWignerBatch(const WignerBatchItem* items, int n, bool transpose, bool portable)
{
  dispatch(items, n, transpose, portable);
}

void applyWignerBatchFloat(const WignerBatchItemF* items, int n, bool transpose, bool portable)
{
  dispatch(items, n, transpose, portable);
}

void applyWignerPairsFloat(const WignerPairItemF* items, int n, bool portable)
{
  dispatch(items, n, false, portable);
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
