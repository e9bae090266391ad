#ifndef mfWignerBatch_h
#define mfWignerBatch_h
// D(R) v for many (quaternion, vector) pairs at once: the frame optimiser's hot loop (every
// Laplacian applies about six transports per voxel, rebuilt from the quaternion each time).
// Four pairs go through the factored form of WignerD (mfSphericalHarmonics.h, SH-FACTS s3) side
// by side in SIMD lanes: AVX2 where the CPU has it (chosen at run time, so the build stays
// portable), SSE2 otherwise. Every lane performs the very IEEE operations of WignerD(q).apply(v)
// (or applyTranspose) in the same order, without fused multiply-adds, so the results are the
// same bit for bit as the one-at-a-time code on the portable build (a build with FMA contraction,
// e.g. -march=native, may round both differently; the tests compare to 1e-13).
#include "mfSphericalHarmonics.h"

namespace mf {
/// One pair: the quaternion (w, x, y, z; any norm > 0, as WignerD) and the vector to move.
struct WignerBatchItem
{
  double w, x, y, z;
  const double* in; ///< 9 doubles
  double* out;      ///< 9 doubles, may not alias in
};

/// out_i = D(R(q_i)) in_i, or D(R(q_i))^T in_i with transpose, for items[0..n): the values of
/// WignerD(q_i).apply(in_i) / applyTranspose(in_i). Throws mf::InputError like WignerD for a zero
/// or non-finite quaternion. portable: the SSE2 code even where AVX2 is available (for tests).
void applyWignerBatch(const WignerBatchItem* items, int n, bool transpose, bool portable = false);

/// One pair for the float lanes: the quaternion as above, the vector in float (the compact work
/// vectors of the frame optimiser) and the result in float (what the float lanes compute).
struct WignerBatchItemF
{
  double w, x, y, z;
  const float* in; ///< 9 floats
  float* out;      ///< 9 floats, may not alias in
};

/// out_i = D(R(q_i)) in_i (or D^T) computed in float arithmetic, eight pairs at a time (AVX2;
/// two halves of four on SSE2, the same bits), at half the cost of the double lanes: within
/// 3e-6 |in_i| of the exact product (the bound testWignerBatch derives; measured 1.0e-6, rms
/// 3.7e-7: about the rounding of the float inputs). Throws
/// mf::InputError like WignerD for a zero or non-finite quaternion.
void applyWignerBatchFloat(const WignerBatchItemF* items,
                           int n,
                           bool transpose,
                           bool portable = false);

/// One transport applied both ways, as the two voxels of a pair take it: t.out = D(R)^T t.in
/// and out = D(R) in, with R = R(t.w, t.x, t.y, t.z).
struct WignerPairItemF
{
  WignerBatchItemF t;
  const float* in; ///< 9 floats
  float* out;      ///< 9 floats, may not alias any in
};

/// applyWignerBatchFloat both ways on each pair, the phases of R computed once for both: the
/// same bits as applyWignerBatchFloat(transposed) on the t items and (not transposed) on the
/// others, for about 25 % less per D(R) v (one quaternion read and one set of phases for two
/// products; benchPipeline's machine line).
void applyWignerPairsFloat(const WignerPairItemF* items, int n, bool portable = false);

/// Whether applyWignerBatch runs on AVX2 on this machine (else SSE2).
bool wignerBatchUsesAvx2();
} // namespace mf

#endif
