#ifndef mfWalkReference_h
#define mfWalkReference_h
// Test-only exact reference for the segment walk (shared by testSegmentWalk and benchWalk).
//
// Independent of the walk's own machinery: every coordinate (a double, hence a dyadic rational) is
// scaled by 2^K into an exact integer, and all arithmetic is exact integer arithmetic (__int128
// where the coordinates are small enough, a simple big integer otherwise). For each tet near the
// segment the reference computes the exact parameter interval [lo, hi] of the segment inside the
// closed tet as rationals, and whether the open segment meets the open tet. From the intervals it
// builds the ordered partition of [0, 1] into maximal stretches of constant support (the set of
// tets whose closure contains the stretch) - exactly what the walk's pieces must be.
//
// Also: lattice meshes (cube lattice split into 6 Kuhn tets or 5 tets, integer coordinates, and a
// jittered lattice on a 1/1024 grid) and the segment classes the walk is checked on (random,
// along lattice lines, between voxel neighbours, vertex to vertex, leaving the domain, ...).
#include "mfMedit.h"
#include "mfPredicates.h"
#include "mfSegmentWalk.h"
#include "mfTestMeshes.h"
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mfref {
using Eigen::Vector3d;
using Segment = std::pair<Vector3d, Vector3d>;

// ---- a small exact signed integer ------------------------------------------------------------
class BigInt
{
public:
  static constexpr int kLimbs = 24; // 768 bits: degree-6 products of coordinates up to 2^120

  BigInt() = default;
  BigInt(long long v) // NOLINT: implicit like a built-in integer
  {
    Negative = v < 0;
    unsigned long long m = Negative ? 0ull - static_cast<unsigned long long>(v) : v;
    while (m) {
      Limb[Size++] = static_cast<std::uint32_t>(m & 0xffffffffu);
      m >>= 32;
    }
  }
  static BigInt fromShiftedMantissa(long long mantissa, int shift)
  {
    BigInt r(mantissa < 0 ? -mantissa : mantissa);
    r.shiftLeft(shift);
    r.Negative = mantissa < 0 && r.Size > 0;
    return r;
  }

  int sign() const { return Size == 0 ? 0 : (Negative ? -1 : 1); }

  friend BigInt operator-(BigInt a)
  {
    if (a.Size) {
      a.Negative = !a.Negative;
    }
    return a;
  }
  friend BigInt operator+(const BigInt& a, const BigInt& b)
  {
    if (a.Negative == b.Negative) {
      BigInt r = addMagnitude(a, b);
      r.Negative = a.Negative && r.Size;
      return r;
    }
    const int c = compareMagnitude(a, b);
    if (c == 0) {
      return BigInt();
    }
    BigInt r = c > 0 ? subMagnitude(a, b) : subMagnitude(b, a);
    r.Negative = (c > 0 ? a.Negative : b.Negative) && r.Size;
    return r;
  }
  friend BigInt operator-(const BigInt& a, const BigInt& b)
  {
    if (a.Negative != b.Negative) {
      BigInt r = addMagnitude(a, b);
      r.Negative = a.Negative && r.Size;
      return r;
    }
    const int c = compareMagnitude(a, b);
    if (c == 0) {
      return BigInt();
    }
    BigInt r = c > 0 ? subMagnitude(a, b) : subMagnitude(b, a);
    r.Negative = (c > 0 ? a.Negative : !a.Negative) && r.Size;
    return r;
  }
  friend BigInt operator*(const BigInt& a, const BigInt& b)
  {
    BigInt r;
    if (!a.Size || !b.Size) {
      return r;
    }
    if (a.Size + b.Size > kLimbs) {
      throw std::overflow_error("mfref::BigInt overflow");
    }
    std::uint64_t acc[kLimbs];
    std::fill(acc, acc + a.Size + b.Size, 0);
    for (int i = 0; i < a.Size; ++i) {
      std::uint64_t carry = 0;
      for (int j = 0; j < b.Size; ++j) {
        const std::uint64_t cur =
          acc[i + j] + static_cast<std::uint64_t>(a.Limb[i]) * b.Limb[j] + carry;
        acc[i + j] = cur & 0xffffffffu;
        carry = cur >> 32;
      }
      int k = i + b.Size;
      while (carry) {
        const std::uint64_t cur = acc[k] + carry;
        acc[k++] = cur & 0xffffffffu;
        carry = cur >> 32;
      }
    }
    r.Size = a.Size + b.Size;
    for (int i = 0; i < r.Size; ++i) {
      r.Limb[i] = static_cast<std::uint32_t>(acc[i]);
    }
    r.trim();
    r.Negative = (a.Negative != b.Negative) && r.Size;
    return r;
  }
  friend bool operator<(const BigInt& a, const BigInt& b) { return compare(a, b) < 0; }
  friend bool operator>(const BigInt& a, const BigInt& b) { return compare(a, b) > 0; }
  friend bool operator<=(const BigInt& a, const BigInt& b) { return compare(a, b) <= 0; }
  friend bool operator>=(const BigInt& a, const BigInt& b) { return compare(a, b) >= 0; }
  friend bool operator==(const BigInt& a, const BigInt& b) { return compare(a, b) == 0; }
  friend bool operator!=(const BigInt& a, const BigInt& b) { return compare(a, b) != 0; }

  long double toLongDouble() const
  {
    long double r = 0;
    for (int i = Size - 1; i >= 0; --i) {
      r = r * 4294967296.0L + Limb[i];
    }
    return Negative ? -r : r;
  }
  int bitLength() const
  {
    if (!Size) {
      return 0;
    }
    int b = 32 * (Size - 1);
    std::uint32_t top = Limb[Size - 1];
    while (top) {
      ++b;
      top >>= 1;
    }
    return b;
  }
  // a / b as a double for magnitudes far beyond the double range of either.
  static double ratio(const BigInt& a, const BigInt& b)
  {
    const int shift = std::max(0, std::max(a.bitLength(), b.bitLength()) - 1000);
    BigInt x = a, y = b;
    x.shiftRight(shift);
    y.shiftRight(shift);
    return static_cast<double>(x.toLongDouble() / y.toLongDouble());
  }

private:
  static int compare(const BigInt& a, const BigInt& b)
  {
    if (a.sign() != b.sign()) {
      return a.sign() < b.sign() ? -1 : 1;
    }
    const int c = compareMagnitude(a, b);
    return a.Negative ? -c : c;
  }
  static int compareMagnitude(const BigInt& a, const BigInt& b)
  {
    if (a.Size != b.Size) {
      return a.Size < b.Size ? -1 : 1;
    }
    for (int i = a.Size - 1; i >= 0; --i) {
      if (a.Limb[i] != b.Limb[i]) {
        return a.Limb[i] < b.Limb[i] ? -1 : 1;
      }
    }
    return 0;
  }
  static BigInt addMagnitude(const BigInt& a, const BigInt& b)
  {
    BigInt r;
    const int n = std::max(a.Size, b.Size);
    if (n + 1 > kLimbs) {
      throw std::overflow_error("mfref::BigInt overflow");
    }
    std::uint64_t carry = 0;
    for (int i = 0; i < n; ++i) {
      const std::uint64_t cur = static_cast<std::uint64_t>(i < a.Size ? a.Limb[i] : 0) +
                                (i < b.Size ? b.Limb[i] : 0) + carry;
      r.Limb[i] = static_cast<std::uint32_t>(cur);
      carry = cur >> 32;
    }
    r.Size = n;
    if (carry) {
      r.Limb[r.Size++] = static_cast<std::uint32_t>(carry);
    }
    return r;
  }
  static BigInt subMagnitude(const BigInt& a, const BigInt& b) // |a| >= |b|
  {
    BigInt r;
    std::int64_t borrow = 0;
    for (int i = 0; i < a.Size; ++i) {
      std::int64_t cur =
        static_cast<std::int64_t>(a.Limb[i]) - (i < b.Size ? b.Limb[i] : 0) - borrow;
      borrow = cur < 0 ? 1 : 0;
      if (cur < 0) {
        cur += 4294967296LL;
      }
      r.Limb[i] = static_cast<std::uint32_t>(cur);
    }
    r.Size = a.Size;
    r.trim();
    return r;
  }
  void trim()
  {
    while (Size && !Limb[Size - 1]) {
      --Size;
    }
  }
  void shiftLeft(int bits)
  {
    if (!Size || bits <= 0) {
      return;
    }
    const int words = bits / 32, rest = bits % 32;
    if (Size + words + 1 > kLimbs) {
      throw std::overflow_error("mfref::BigInt overflow");
    }
    for (int i = Size - 1; i >= 0; --i) {
      Limb[i + words] = Limb[i];
    }
    for (int i = 0; i < words; ++i) {
      Limb[i] = 0;
    }
    Size += words;
    if (rest) {
      std::uint32_t carry = 0;
      for (int i = 0; i < Size; ++i) {
        const std::uint32_t v = Limb[i];
        Limb[i] = (v << rest) | carry;
        carry = v >> (32 - rest);
      }
      if (carry) {
        Limb[Size++] = carry;
      }
    }
  }
  void shiftRight(int bits)
  {
    if (bits <= 0) {
      return;
    }
    const int words = bits / 32, rest = bits % 32;
    if (words >= Size) {
      Size = 0;
      return;
    }
    for (int i = 0; i + words < Size; ++i) {
      Limb[i] = Limb[i + words];
    }
    Size -= words;
    if (rest) {
      for (int i = 0; i < Size; ++i) {
        Limb[i] = (Limb[i] >> rest) | (i + 1 < Size ? Limb[i + 1] << (32 - rest) : 0);
      }
    }
    trim();
  }

  std::array<std::uint32_t, kLimbs> Limb{};
  int Size = 0;
  bool Negative = false;
};

using Int128 = __int128;

inline int signOf(const BigInt& v)
{
  return v.sign();
}
inline int signOf(Int128 v)
{
  return (v > 0) - (v < 0);
}
inline double ratioOf(const BigInt& a, const BigInt& b)
{
  return BigInt::ratio(a, b);
}
inline double ratioOf(Int128 a, Int128 b)
{
  return static_cast<double>(static_cast<long double>(a) / static_cast<long double>(b));
}

// Smallest K such that x * 2^K is an integer for every value given.
inline int requiredScale(double x)
{
  if (x == 0.0) {
    return -1100;
  }
  int e;
  const double f = std::frexp(x, &e); // x = f 2^e, |f| in [0.5, 1)
  long long m = static_cast<long long>(std::ldexp(f, 53));
  int k = 53 - e;
  while (m % 2 == 0) {
    m /= 2;
    --k;
  }
  return k;
}

template<class Z>
Z scaled(double x, int K)
{
  if (x == 0.0) {
    return Z(0);
  }
  int e;
  const double f = std::frexp(x, &e);
  long long m = static_cast<long long>(std::ldexp(f, 53)); // exact
  int shift = K - (53 - e);
  for (; shift < 0; ++shift) {
    if (m % 2 != 0) {
      throw std::logic_error("mfref::scaled: K too small for this value");
    }
    m /= 2;
  }
  if constexpr (std::is_same_v<Z, BigInt>) {
    return BigInt::fromShiftedMantissa(m, shift);
  } else {
    if (shift > 60) {
      throw std::overflow_error("mfref::scaled: value too large for __int128");
    }
    return static_cast<Int128>(m) * (static_cast<Int128>(1) << shift);
  }
}

template<class Z>
struct Rational
{
  Z num, den; // den > 0
};

template<class Z>
int compareRational(const Rational<Z>& a, const Rational<Z>& b)
{
  const Z l = a.num * b.den;
  const Z r = b.num * a.den;
  return l < r ? -1 : (r < l ? 1 : 0);
}

template<class Z>
double toDouble(const Rational<Z>& r)
{
  return ratioOf(r.num, r.den);
}

// ---- the reference ----------------------------------------------------------------------------
template<class Z>
class Reference
{
public:
  using Vec = std::array<Z, 3>;

  struct Piece
  {
    Rational<Z> tIn, tOut;
    std::vector<int> support; // ascending; empty outside the domain
  };
  struct Result
  {
    std::vector<Piece> pieces;
    std::vector<int> interior; // tets whose interior the open segment crosses, ascending
  };

  Reference(const mf::TetMesh& mesh, int K) : Mesh(mesh), ScaleExponent(K)
  {
    for (const auto& x : mesh.points) {
      Points.push_back(toVec(x));
    }
    for (int t = 0; t < mesh.numberOfTets(); ++t) {
      std::array<double, 6> b;
      for (int a = 0; a < 3; ++a) {
        b[a] = b[a + 3] = mesh.vertex(t, 0)[a];
        for (int k = 1; k < 4; ++k) {
          b[a] = std::min(b[a], mesh.vertex(t, k)[a]);
          b[a + 3] = std::max(b[a + 3], mesh.vertex(t, k)[a]);
        }
      }
      Boxes.push_back(b);
    }
  }

  Vec toVec(const Vector3d& x) const
  {
    return {scaled<Z>(x[0], ScaleExponent),
            scaled<Z>(x[1], ScaleExponent),
            scaled<Z>(x[2], ScaleExponent)};
  }

  static Z det(const Vec& a, const Vec& b, const Vec& c, const Vec& d)
  {
    const Z ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const Z vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const Z wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
    return (uy * vz - uz * vy) * wx + (uz * vx - ux * vz) * wy + (ux * vy - uy * vx) * wz;
  }

  // Face k of tet (the three vertices other than k) oriented so that vertex k is on its negative
  // side, i.e. outward. Computed here from scratch (not from TetMesh::faceVertices).
  std::array<int, 3> outwardFace(int tet, int k) const
  {
    std::array<int, 3> f;
    int n = 0;
    for (int j = 0; j < 4; ++j) {
      if (j != k) {
        f[n++] = Mesh.tets[tet][j];
      }
    }
    if (signOf(det(Points[f[0]], Points[f[1]], Points[f[2]], Points[Mesh.tets[tet][k]])) > 0) {
      std::swap(f[1], f[2]);
    }
    return f;
  }

  // Whether the closed tet's box meets the segment (floating point with a generous margin: only
  // narrows down the tets examined exactly).
  bool boxMeets(int tet, const Vector3d& q, const Vector3d& p) const
  {
    const auto& b = Boxes[tet];
    double t0 = 0.0, t1 = 1.0;
    for (int a = 0; a < 3; ++a) {
      const double m = 1e-9 * (1.0 + std::abs(b[a]) + std::abs(b[a + 3]));
      const double lo = b[a] - m, hi = b[a + 3] + m;
      const double d = p[a] - q[a];
      if (d == 0.0) {
        if (q[a] < lo || q[a] > hi) {
          return false;
        }
        continue;
      }
      double s0 = (lo - q[a]) / d, s1 = (hi - q[a]) / d;
      if (s0 > s1) {
        std::swap(s0, s1);
      }
      t0 = std::max(t0, s0 - 1e-9);
      t1 = std::min(t1, s1 + 1e-9);
      if (t0 > t1) {
        return false;
      }
    }
    return true;
  }

  struct Interval
  {
    int tet;
    Rational<Z> lo, hi;
    bool interior;
    std::array<bool, 4> lineInFace; // the whole line lies in the plane of face k
  };

  // Exact interval of the segment in the closed tet; false if empty.
  bool interval(int tet, const Vec& q, const Vec& p, Interval& out) const
  {
    Rational<Z> lo{Z(0), Z(1)}, hi{Z(1), Z(1)};
    bool interiorPossible = true;
    for (int k = 0; k < 4; ++k) {
      const auto f = outwardFace(tet, k);
      const Z alpha = det(Points[f[0]], Points[f[1]], Points[f[2]], q);
      const Z beta = det(Points[f[0]], Points[f[1]], Points[f[2]], p);
      // o(t) = alpha + t (beta - alpha) <= 0 inside the closed tet.
      const Z D = alpha - beta;
      out.lineInFace[k] = signOf(alpha) == 0 && signOf(beta) == 0;
      if (signOf(D) == 0) {
        if (signOf(alpha) > 0) {
          return false;
        }
        if (signOf(alpha) == 0) {
          interiorPossible = false;
        }
        continue;
      }
      Rational<Z> tk = signOf(D) > 0 ? Rational<Z>{alpha, D} : Rational<Z>{-alpha, -D};
      if (signOf(D) > 0) { // decreasing: t >= tk
        if (compareRational(tk, lo) > 0) {
          lo = tk;
        }
      } else if (compareRational(tk, hi) < 0) {
        hi = tk;
      }
    }
    const int c = compareRational(lo, hi);
    if (c > 0) {
      return false;
    }
    out.tet = tet;
    out.lo = lo;
    out.hi = hi;
    out.interior = interiorPossible && c < 0;
    return true;
  }

  Result run(const Vector3d& qd,
             const Vector3d& pd,
             std::vector<Interval>* intervalsOut = nullptr) const
  {
    const Vec q = toVec(qd), p = toVec(pd);
    std::vector<Interval> iv;
    Interval cur;
    for (int t = 0; t < Mesh.numberOfTets(); ++t) {
      if (boxMeets(t, qd, pd) && interval(t, q, p, cur)) {
        iv.push_back(cur);
      }
    }
    Result result;
    for (const auto& i : iv) {
      if (i.interior) {
        result.interior.push_back(i.tet);
      }
    }
    std::sort(result.interior.begin(), result.interior.end());
    if (qd == pd) {
      Piece piece{{Z(0), Z(1)}, {Z(1), Z(1)}, {}};
      for (const auto& i : iv) {
        piece.support.push_back(i.tet);
      }
      std::sort(piece.support.begin(), piece.support.end());
      result.pieces.push_back(piece);
      if (intervalsOut) {
        *intervalsOut = iv;
      }
      return result;
    }
    std::vector<Rational<Z>> breaks{{Z(0), Z(1)}, {Z(1), Z(1)}};
    for (const auto& i : iv) {
      breaks.push_back(i.lo);
      breaks.push_back(i.hi);
    }
    std::sort(breaks.begin(), breaks.end(), [](const Rational<Z>& a, const Rational<Z>& b) {
      return compareRational(a, b) < 0;
    });
    std::vector<Rational<Z>> unique;
    for (const auto& b : breaks) {
      if (unique.empty() || compareRational(unique.back(), b) != 0) {
        unique.push_back(b);
      }
    }
    for (std::size_t k = 0; k + 1 < unique.size(); ++k) {
      Piece piece{unique[k], unique[k + 1], {}};
      for (const auto& i : iv) {
        if (compareRational(i.lo, unique[k]) <= 0 && compareRational(i.hi, unique[k + 1]) >= 0) {
          piece.support.push_back(i.tet);
        }
      }
      std::sort(piece.support.begin(), piece.support.end());
      if (!result.pieces.empty() && result.pieces.back().support == piece.support) {
        result.pieces.back().tOut = piece.tOut;
      } else {
        result.pieces.push_back(piece);
      }
    }
    if (intervalsOut) {
      *intervalsOut = iv;
    }
    return result;
  }

  // The tie-break rule, evaluated independently: does the tet contain the piece translated by
  // eps (1, delta, delta^2)? Faces containing the piece are those whose plane contains the line.
  bool containsPerturbed(int tet, const std::array<bool, 4>& lineInFace) const
  {
    for (int k = 0; k < 4; ++k) {
      if (!lineInFace[k]) {
        continue;
      }
      const auto f = outwardFace(tet, k);
      const Vec& a = Points[f[0]];
      const Vec& b = Points[f[1]];
      const Vec& c = Points[f[2]];
      const Z ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
      const Z vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
      const Z n[3] = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
      int s = 0;
      for (int i = 0; i < 3 && s == 0; ++i) {
        s = signOf(n[i]);
      }
      if (s > 0) {
        return false; // the translation leaves through face k
      }
    }
    return true;
  }

  bool geometricallyPrecedes(int a, int b) const
  {
    auto key = [&](int t) {
      std::array<std::array<double, 3>, 4> v;
      for (int k = 0; k < 4; ++k) {
        v[k] = {Mesh.vertex(t, k).x(), Mesh.vertex(t, k).y(), Mesh.vertex(t, k).z()};
      }
      std::sort(v.begin(), v.end());
      return v;
    };
    const auto ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : a < b;
  }

  // Compares a walk with the reference; returns "" when they agree, else what differs.
  std::string check(const Vector3d& qd,
                    const Vector3d& pd,
                    const std::vector<mf::WalkPiece>& w,
                    double tolerance,
                    double* maxTError = nullptr) const
  {
    std::vector<Interval> iv;
    const Result ref = run(qd, pd, &iv);
    std::ostringstream err;
    err.precision(17);
    auto fail = [&](const std::string& what) {
      err << what << " [segment " << qd.transpose() << " -> " << pd.transpose() << "; walk:";
      for (const auto& x : w) {
        err << " (" << x.tet << " " << x.tIn << " " << x.tOut << " s" << int(x.support) << ")";
      }
      err << "; reference:";
      for (const auto& x : ref.pieces) {
        err << " (" << toDouble(x.tIn) << " " << toDouble(x.tOut) << " {";
        for (int t : x.support) {
          err << " " << t;
        }
        err << " })";
      }
      err << "]";
      return err.str();
    };
    if (w.empty()) {
      return fail("no pieces");
    }
    if (w.front().tIn != 0.0 || w.back().tOut != 1.0) {
      return fail("pieces do not start at 0 and end at 1");
    }
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (!(w[i].tIn <= w[i].tOut)) {
        return fail("piece with tIn > tOut");
      }
      if (i + 1 < w.size() && w[i].tOut != w[i + 1].tIn) {
        return fail("gap or overlap between consecutive pieces");
      }
    }
    if (w.size() != ref.pieces.size()) {
      return fail("number of pieces differs");
    }
    std::vector<int> walkInterior, containing;
    for (std::size_t i = 0; i < w.size(); ++i) {
      const auto& r = ref.pieces[i];
      if (w[i].inside != !r.support.empty()) {
        return fail("inside flag differs at piece " + std::to_string(i));
      }
      if (!w[i].inside) {
        if (w[i].tet != -1 || w[i].support != 0) {
          return fail("outside piece with a tet");
        }
      } else {
        mf::tetsContainingPiece(Mesh, w[i], containing);
        if (containing != r.support) {
          return fail("support set differs at piece " + std::to_string(i));
        }
        if (!std::binary_search(r.support.begin(), r.support.end(), w[i].tet)) {
          return fail("piece tet not in its support");
        }
        if (w[i].support == 15) {
          walkInterior.push_back(w[i].tet);
        }
        // Tie-break: the unique support tet containing the translated piece, else the smallest
        // in the geometric order.
        if (r.support.size() > 1 && !(qd == pd)) {
          int perturbed = -1, count = 0, smallest = r.support[0];
          for (int t : r.support) {
            for (const auto& x : iv) {
              if (x.tet == t && containsPerturbed(t, x.lineInFace)) {
                perturbed = t;
                ++count;
              }
            }
            if (geometricallyPrecedes(t, smallest)) {
              smallest = t;
            }
          }
          if (count > 1) {
            return fail("reference: several tets contain the translated piece");
          }
          const int expected = count == 1 ? perturbed : smallest;
          if (w[i].tet != expected) {
            return fail("tie-break rule violated at piece " + std::to_string(i) + " (expected " +
                        std::to_string(expected) + ")");
          }
        }
      }
      const double e =
        std::max(std::abs(w[i].tIn - toDouble(r.tIn)), std::abs(w[i].tOut - toDouble(r.tOut)));
      if (maxTError) {
        *maxTError = std::max(*maxTError, e);
      }
      if (!(e <= tolerance)) {
        return fail("t differs by " + std::to_string(e) + " at piece " + std::to_string(i));
      }
    }
    std::sort(walkInterior.begin(), walkInterior.end());
    walkInterior.erase(std::unique(walkInterior.begin(), walkInterior.end()), walkInterior.end());
    if (walkInterior != ref.interior) {
      return fail("interior-crossed tets differ");
    }
    return "";
  }

private:
  const mf::TetMesh& Mesh;
  int ScaleExponent;
  std::vector<Vec> Points;
  std::vector<std::array<double, 6>> Boxes;
};

// Smallest K for the mesh and the segments, and whether __int128 suffices: with all scaled
// coordinates below 2^18, determinants stay below 2^60 and the products of two below 2^122.
struct ScaleInfo
{
  int K = 0;
  bool fitsInt128 = false;
};

inline ScaleInfo scaleFor(const mf::TetMesh& mesh, const std::vector<Segment>& segments)
{
  int K = -1100;
  double maxAbs = 0.0;
  auto visit = [&](const Vector3d& x) {
    for (int a = 0; a < 3; ++a) {
      K = std::max(K, requiredScale(x[a]));
      maxAbs = std::max(maxAbs, std::abs(x[a]));
    }
  };
  for (const auto& x : mesh.points) {
    visit(x);
  }
  for (const auto& s : segments) {
    visit(s.first);
    visit(s.second);
  }
  ScaleInfo info;
  info.K = std::max(K, 0);
  info.fitsInt128 = std::ldexp(maxAbs, info.K) < std::ldexp(1.0, 18);
  return info;
}

// ---- meshes -------------------------------------------------------------------------------------
// Cube lattice [0, n]^3 with integer coordinates. split 6: Kuhn (every cube into 6 tets around
// its main diagonal); split 5: five tets per cube, the orientation of the split alternating
// between neighbouring cubes so that faces match.
inline mf::TetMesh latticeMesh(int n, int split, double jitter = 0.0, unsigned seed = 1)
{
  std::vector<Vector3d> points = mftest::latticePoints(n, Vector3d::Zero(), Vector3d::Constant(n));
  if (jitter > 0.0) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> step(-static_cast<int>(jitter * 1024),
                                            static_cast<int>(jitter * 1024));
    mftest::moveInteriorPoints(points, n, [&] {
      Vector3d offset;
      for (int a = 0; a < 3; ++a) {
        offset[a] = step(rng) / 1024.0; // exact dyadic offsets
      }
      return offset;
    });
  }
  if (split == 6) {
    return mf::TetMesh::create(std::move(points), mftest::kuhnTets(n));
  }
  auto id = [n](int i, int j, int k) { return mftest::latticeVertexId(n, i, j, k); };
  std::vector<std::array<int, 4>> tets;
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        // Corners v(a, b, c) of the cube; the central tet uses the corners of even parity
        // (a + b + c even) in even cubes, odd ones in odd cubes.
        auto v = [&](int a, int b, int c) { return id(i + a, j + b, k + c); };
        const bool even = (i + j + k) % 2 == 0;
        std::vector<std::array<int, 3>> keep;
        for (int a = 0; a < 2; ++a) {
          for (int b = 0; b < 2; ++b) {
            for (int c = 0; c < 2; ++c) {
              if (((a + b + c) % 2 == 0) == even) {
                keep.push_back({a, b, c});
              }
            }
          }
        }
        tets.push_back({v(keep[0][0], keep[0][1], keep[0][2]),
                        v(keep[1][0], keep[1][1], keep[1][2]),
                        v(keep[2][0], keep[2][1], keep[2][2]),
                        v(keep[3][0], keep[3][1], keep[3][2])});
        // The four corner tets: each remaining corner with its three neighbours in `keep`.
        for (int a = 0; a < 2; ++a) {
          for (int b = 0; b < 2; ++b) {
            for (int c = 0; c < 2; ++c) {
              if (((a + b + c) % 2 == 0) == even) {
                continue;
              }
              tets.push_back({v(a, b, c), v(1 - a, b, c), v(a, 1 - b, c), v(a, b, 1 - c)});
            }
          }
        }
      }
    }
  }
  return mf::TetMesh::create(std::move(points), std::move(tets));
}

inline mf::TetMesh meditMesh(const std::string& path)
{
  mf::MeditMesh m = mf::readMedit(path);
  return mf::TetMesh::create(std::move(m.vertices), std::move(m.tetrahedra));
}

// ---- segment classes ----------------------------------------------------------------------------
struct SegmentClass
{
  std::string name;
  std::vector<Segment> segments;
};

// Uniform on a dyadic grid of 2^-bits (exact, and the reference's scale stays small).
inline double dyadic(std::mt19937_64& rng, double lo, double hi, int bits)
{
  std::uniform_real_distribution<double> u(lo, hi);
  return std::ldexp(std::round(std::ldexp(u(rng), bits)), -bits);
}

inline std::vector<SegmentClass> latticeClasses(int n, int count, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> coord(0, n), axisPick(0, 2), quarter(0, 4 * n), small(-2, 2),
    halfIdx(0, n - 1);
  std::vector<SegmentClass> classes;
  auto distinct = [](const Segment& s) { return s.first != s.second; };

  SegmentClass random{"random", {}};
  while (static_cast<int>(random.segments.size()) < count) {
    Segment s;
    for (int a = 0; a < 3; ++a) {
      s.first[a] = dyadic(rng, 0, n, 10);
      s.second[a] = dyadic(rng, 0, n, 10);
    }
    random.segments.push_back(s);
  }
  classes.push_back(random);

  // Along lattice lines: two coordinates integers, the third on a quarter grid; runs along edges
  // and through vertices, starts and ends on vertices or inside edges.
  SegmentClass lines{"lattice lines", {}};
  while (static_cast<int>(lines.segments.size()) < count) {
    const int a = axisPick(rng);
    Segment s;
    for (int b = 0; b < 3; ++b) {
      s.first[b] = s.second[b] = coord(rng);
    }
    s.first[a] = quarter(rng) / 4.0;
    s.second[a] = quarter(rng) / 4.0;
    if (distinct(s)) {
      lines.segments.push_back(s);
    }
  }
  classes.push_back(lines);

  // Offset by 1/2 in one coordinate: inside the lattice planes (faces of the cubes).
  for (int offsets = 1; offsets <= 2; ++offsets) {
    SegmentClass c{offsets == 1 ? "half offset in 1 coordinate" : "half offset in 2 coordinates",
                   {}};
    while (static_cast<int>(c.segments.size()) < count) {
      const int a = axisPick(rng);
      Segment s;
      for (int b = 0; b < 3; ++b) {
        s.first[b] = s.second[b] = coord(rng);
      }
      const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
      s.first[b1] = s.second[b1] = halfIdx(rng) + 0.5;
      if (offsets == 2) {
        s.first[b2] = s.second[b2] = halfIdx(rng) + 0.5;
      }
      s.first[a] = quarter(rng) / 4.0;
      s.second[a] = quarter(rng) / 4.0;
      if (distinct(s)) {
        c.segments.push_back(s);
      }
    }
    classes.push_back(c);
  }

  // Lattice point to lattice point with small integer steps (diagonals through vertices, along
  // face and cube diagonals, which are edges of the Kuhn split).
  SegmentClass steps{"lattice steps", {}};
  while (static_cast<int>(steps.segments.size()) < count) {
    Segment s;
    for (int a = 0; a < 3; ++a) {
      s.first[a] = coord(rng);
      s.second[a] = std::min(n, std::max(0, static_cast<int>(s.first[a]) + small(rng)));
    }
    if (distinct(s)) {
      steps.segments.push_back(s);
    }
  }
  classes.push_back(steps);

  // Voxel-centre neighbours of a grid with two voxels per lattice cell (centres at k/2 + 1/4).
  SegmentClass voxels{"voxel neighbours", {}};
  std::uniform_int_distribution<int> voxel(0, 2 * n - 2);
  while (static_cast<int>(voxels.segments.size()) < count) {
    Vector3d c;
    for (int a = 0; a < 3; ++a) {
      c[a] = voxel(rng) / 2.0 + 0.25;
    }
    const int a = axisPick(rng);
    Vector3d e = Vector3d::Zero();
    e[a] = 0.5;
    voxels.segments.push_back({c, c + e});
  }
  classes.push_back(voxels);

  // From a lattice vertex to a random point; and segments with end points outside the domain,
  // some along the boundary faces and edges.
  SegmentClass fromVertex{"vertex to random", {}};
  while (static_cast<int>(fromVertex.segments.size()) < count) {
    Segment s;
    for (int a = 0; a < 3; ++a) {
      s.first[a] = coord(rng);
      s.second[a] = dyadic(rng, 0, n, 10);
    }
    fromVertex.segments.push_back(s);
  }
  classes.push_back(fromVertex);

  SegmentClass outside{"leaving the domain", {}};
  std::uniform_int_distribution<int> boundary(0, 1);
  while (static_cast<int>(outside.segments.size()) < count) {
    Segment s;
    if (outside.segments.size() % 2 == 0) {
      for (int a = 0; a < 3; ++a) {
        s.first[a] = dyadic(rng, -1, n + 1, 10);
        s.second[a] = dyadic(rng, -1, n + 1, 10);
      }
    } else {
      const int a = axisPick(rng);
      for (int b = 0; b < 3; ++b) {
        s.first[b] = s.second[b] = boundary(rng) ? n : 0;
      }
      const int b1 = (a + 1) % 3;
      if (boundary(rng)) {
        s.first[b1] = s.second[b1] = quarter(rng) / 4.0; // on a boundary face, else an edge
      }
      s.first[a] = quarter(rng) / 4.0 - 1.0 - n / 4.0;
      s.second[a] = quarter(rng) / 4.0 + n / 4.0;
    }
    if (distinct(s)) {
      outside.segments.push_back(s);
    }
  }
  classes.push_back(outside);
  return classes;
}

// Classes for an arbitrary mesh: random, vertex to vertex (through vertices and along edges),
// edge lines extended beyond their ends where exactly representable, voxel-centre neighbours of
// a grid over the bounding box, and random segments of a box 1.3 times larger (leaving
// non-convex domains; also boundary vertex to boundary vertex).
inline std::vector<SegmentClass> meshClasses(const mf::TetMesh& mesh,
                                             int count,
                                             unsigned seed,
                                             int voxelsPerAxis = 32)
{
  std::mt19937_64 rng(seed);
  Vector3d lo = mesh.points[0], hi = lo;
  for (const auto& x : mesh.points) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const Vector3d ext = hi - lo;
  std::uniform_int_distribution<int> tetPick(0, mesh.numberOfTets() - 1), local(0, 3),
    axisPick(0, 2);
  std::vector<SegmentClass> classes;

  SegmentClass random{"random", {}};
  while (static_cast<int>(random.segments.size()) < count) {
    // Between two points of the domain's bounding box, lengths of a few tets (the walk's use).
    Segment s;
    const int t = tetPick(rng);
    for (int a = 0; a < 3; ++a) {
      s.first[a] =
        dyadic(rng, mesh.vertex(t, 0)[a] - 0.1 * ext[a], mesh.vertex(t, 0)[a] + 0.1 * ext[a], 30);
      s.second[a] =
        dyadic(rng, mesh.vertex(t, 0)[a] - 0.1 * ext[a], mesh.vertex(t, 0)[a] + 0.1 * ext[a], 30);
    }
    random.segments.push_back(s);
  }
  classes.push_back(random);

  SegmentClass vv{"vertex to vertex", {}};
  while (static_cast<int>(vv.segments.size()) < count) {
    // A vertex and a vertex two tets away (or the other end of an edge).
    const int t = tetPick(rng);
    const int a = mesh.tets[t][local(rng)];
    int t2 = t;
    const int nb = mesh.neighbors[t][local(rng)];
    if (nb >= 0 && vv.segments.size() % 2) {
      t2 = nb;
    }
    const int b = mesh.tets[t2][local(rng)];
    if (a != b) {
      vv.segments.push_back({mesh.points[a], mesh.points[b]});
    }
  }
  classes.push_back(vv);

  SegmentClass edges{"edge lines", {}};
  int attempts = 0;
  while (static_cast<int>(edges.segments.size()) < count && attempts++ < 100 * count) {
    const int t = tetPick(rng);
    const int i = local(rng), j = (i + 1 + local(rng) % 3) % 4;
    const Vector3d& a = mesh.vertex(t, i);
    const Vector3d& b = mesh.vertex(t, j);
    // a - (b - a) and b + (b - a), kept only when exactly on the edge line (all projected 2D
    // orientations zero, by exact predicates).
    const Vector3d q = a - 0.5 * (b - a), p = b + 0.5 * (b - a);
    bool collinear = true;
    for (const Vector3d& x : {q, p}) {
      for (int axis = 0; axis < 3 && collinear; ++axis) {
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        collinear = mf::orient3dSign(Vector3d(0, a[u], a[w]),
                                     Vector3d(0, b[u], b[w]),
                                     Vector3d(0, x[u], x[w]),
                                     Vector3d(1, a[u], a[w])) == 0;
      }
    }
    edges.segments.push_back(collinear ? Segment{q, p} : Segment{b, a});
  }
  classes.push_back(edges);

  SegmentClass voxels{"voxel neighbours", {}};
  const int nv = voxelsPerAxis;
  std::uniform_int_distribution<int> voxel(0, nv - 2);
  const Vector3d h = ext / nv;
  while (static_cast<int>(voxels.segments.size()) < count) {
    Vector3d c;
    for (int a = 0; a < 3; ++a) {
      c[a] = lo[a] + (voxel(rng) + 0.5) * h[a];
    }
    const int a = axisPick(rng);
    Vector3d e = c;
    e[a] = lo[a] + ((c[a] - lo[a]) / h[a] + 1.0) * h[a];
    voxels.segments.push_back({c, e});
  }
  classes.push_back(voxels);

  SegmentClass outside{"leaving the domain", {}};
  std::vector<int> boundaryVertices;
  for (const auto& f : mesh.boundaryFaces) {
    boundaryVertices.insert(boundaryVertices.end(), f.vertices.begin(), f.vertices.end());
  }
  std::sort(boundaryVertices.begin(), boundaryVertices.end());
  boundaryVertices.erase(std::unique(boundaryVertices.begin(), boundaryVertices.end()),
                         boundaryVertices.end());
  std::uniform_int_distribution<int> bv(0, static_cast<int>(boundaryVertices.size()) - 1);
  while (static_cast<int>(outside.segments.size()) < count) {
    Segment s;
    if (outside.segments.size() % 2 == 0) {
      for (int a = 0; a < 3; ++a) {
        s.first[a] = dyadic(rng, lo[a] - 0.15 * ext[a], hi[a] + 0.15 * ext[a], 30);
        s.second[a] = dyadic(rng, lo[a] - 0.15 * ext[a], hi[a] + 0.15 * ext[a], 30);
      }
    } else {
      s.first = mesh.points[boundaryVertices[bv(rng)]];
      s.second = mesh.points[boundaryVertices[bv(rng)]];
    }
    if (s.first != s.second) {
      outside.segments.push_back(s);
    }
  }
  classes.push_back(outside);
  return classes;
}
} // namespace mfref

#endif
