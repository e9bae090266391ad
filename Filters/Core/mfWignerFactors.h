#ifndef mfWignerFactors_h
#define mfWignerFactors_h
// The sparse factors of D(R) = Dz(alpha) X^T Dz(beta) X Dz(gamma) (SH-FACTS s3) and the Euler
// phases of a quaternion, written once for any arithmetic type T: double (WignerD,
// mfSphericalHarmonics.cxx) and four SIMD lanes of doubles (applyWignerBatch, mfWignerBatch.cxx),
// so that both perform the same IEEE operations in the same order and round alike; E is the
// type of T's elements (the constants are E), float for the eight float lanes of
// applyWignerBatchFloat. Internal to those two files.
// Always inlined: the SIMD copy of mfWignerBatch.cxx compiled for AVX2 must get them inlined in its
// own instruction set rather than call one shared portable copy.
#if defined(__GNUC__)
#define MF_WIGNER_INLINE inline __attribute__((always_inline))
#else
#define MF_WIGNER_INLINE inline
#endif

namespace mf {
namespace wigner {
// X = D(R_x(+pi/2)), the 21 entries of SH-FACTS s3 (row m, col m') at [m + 4][m' + 4]. It
// decouples into blocks {0,2}<-{5,7}, {5,7}<-{0,2}, {1,3}<-{1,3}, {4,6,8}<-{4,6,8}. Literal
// constants (not std::sqrt) so that they are constant-initialised before any static table.
constexpr double S2_4 = 0.353553390593273762200422181052;  // sqrt(2)/4
constexpr double S14_4 = 0.93541434669348534639593718308;  // sqrt(14)/4
constexpr double S7_4 = 0.66143782776614764762540393841;   // sqrt(7)/4
constexpr double S5_4 = 0.559016994374947424102293417182;  // sqrt(5)/4
constexpr double S35_8 = 0.739509972887452005320916036445; // sqrt(35)/8

// cos/sin(m a) for m = 1..4 from e^{ia} = (c, s) by complex multiplication (no trigonometry).
template<class T, class E = double>
MF_WIGNER_INLINE void powers(const T& c, const T& s, T* C, T* S)
{
  C[0] = c;
  S[0] = s;
  C[1] = c * c - s * s;
  S[1] = E(2) * c * s;
  C[2] = C[1] * c - S[1] * s;
  S[2] = C[1] * s + S[1] * c;
  C[3] = C[1] * C[1] - S[1] * S[1];
  S[3] = E(2) * C[1] * S[1];
}

// The generic case of the ZYZ phases (beta not within ~1e-100 of 0 or pi): with r1sq = w^2 + z^2,
// r2sq = x^2 + y^2, inv = 1 / (r1sq + r2sq) and p = sqrt(r1sq r2sq): e^{i alpha} = a b / p,
// e^{i gamma} = a conj(b) / p with a = w + iz, b = y - ix, and e^{i beta} = (r1sq - r2sq + 2i p) /
// |q|^2.
template<class T>
MF_WIGNER_INLINE void genericPhases(const T& w,
                                    const T& x,
                                    const T& y,
                                    const T& z,
                                    const T& r1sq,
                                    const T& r2sq,
                                    const T& inv,
                                    const T& p,
                                    T C[3][4],
                                    T S[3][4])
{
  const T ip = 1.0 / p;
  powers<T>((w * y + z * x) * ip, (z * y - w * x) * ip, C[0], S[0]);
  powers<T>((r1sq - r2sq) * inv, 2.0 * p * inv, C[1], S[1]);
  powers<T>((w * y - z * x) * ip, (w * x + z * y) * ip, C[2], S[2]);
}

// Dz(a): e_0 fixed, (Dz v)_{+m} = cos(ma) v_{+m} - sin(ma) v_{-m}, (Dz v)_{-m} = sin(ma) v_{+m} +
// cos(ma) v_{-m} (= expm(a L_z) with (L_z)_{-m,+m} = m).
template<class T>
MF_WIGNER_INLINE void dz(const T* C, const T* S, const T* in, T* out)
{
  out[4] = in[4];
  for (int m = 1; m <= 4; ++m) {
    const T p = in[4 + m], n = in[4 - m];
    out[4 + m] = C[m - 1] * p - S[m - 1] * n;
    out[4 - m] = S[m - 1] * p + C[m - 1] * n;
  }
}

// Dz(-a) = Dz(a)^T.
template<class T>
MF_WIGNER_INLINE void dzT(const T* C, const T* S, const T* in, T* out)
{
  out[4] = in[4];
  for (int m = 1; m <= 4; ++m) {
    const T p = in[4 + m], n = in[4 - m];
    out[4 + m] = C[m - 1] * p + S[m - 1] * n;
    out[4 - m] = -S[m - 1] * p + C[m - 1] * n;
  }
}

// The {1,3} and {4,6,8} blocks of X, which are symmetric (the same in X and X^T).
template<class T, class E = double>
MF_WIGNER_INLINE void xSymmetricBlocks(const T* v, T* o)
{
  o[1] = E(-0.75) * v[1] + E(S7_4) * v[3];
  o[3] = E(S7_4) * v[1] + E(0.75) * v[3];
  o[4] = E(0.375) * v[4] + E(S5_4) * v[6] + E(S35_8) * v[8];
  o[6] = E(S5_4) * v[4] + E(0.5) * v[6] - E(S7_4) * v[8];
  o[8] = E(S35_8) * v[4] - E(S7_4) * v[6] + E(0.125) * v[8];
}

template<class T, class E = double>
MF_WIGNER_INLINE void xMul(const T* v, T* o)
{
  o[0] = E(S14_4) * v[5] - E(S2_4) * v[7];
  o[2] = E(S2_4) * v[5] + E(S14_4) * v[7];
  o[5] = E(-S14_4) * v[0] - E(S2_4) * v[2];
  o[7] = E(S2_4) * v[0] - E(S14_4) * v[2];
  xSymmetricBlocks<T, E>(v, o);
}

template<class T, class E = double>
MF_WIGNER_INLINE void xTMul(const T* v, T* o)
{
  o[5] = E(S14_4) * v[0] + E(S2_4) * v[2];
  o[7] = E(-S2_4) * v[0] + E(S14_4) * v[2];
  o[0] = E(-S14_4) * v[5] + E(S2_4) * v[7];
  o[2] = E(-S2_4) * v[5] - E(S14_4) * v[7];
  xSymmetricBlocks<T, E>(v, o);
}

// D(R) v from the phases (v and out may not alias).
template<class T, class E = double>
MF_WIGNER_INLINE void apply(const T C[3][4], const T S[3][4], const T* v, T* out)
{
  T a[9], b[9];
  dz<T>(C[2], S[2], v, a);
  xMul<T, E>(a, b);
  dz<T>(C[1], S[1], b, a);
  xTMul<T, E>(a, b);
  dz<T>(C[0], S[0], b, out);
}

// D(R)^T v = Dz(-gamma) X^T Dz(-beta) X Dz(-alpha) v.
template<class T, class E = double>
MF_WIGNER_INLINE void applyTranspose(const T C[3][4], const T S[3][4], const T* v, T* out)
{
  T a[9], b[9];
  dzT<T>(C[0], S[0], v, a);
  xMul<T, E>(a, b);
  dzT<T>(C[1], S[1], b, a);
  xTMul<T, E>(a, b);
  dzT<T>(C[2], S[2], b, out);
}
} // namespace wigner
} // namespace mf

#endif
