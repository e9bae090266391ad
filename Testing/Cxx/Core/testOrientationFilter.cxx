// Tests of mfOrientationFilter.h: the filtered sign equals the adaptive exact predicate on
// near-degenerate inputs, and the error bound of orient3dWithBound holds against exact integer
// determinants.
#include "mfOrientationFilter.h"
#include "mfPredicates.h"
#include "mfWalkReference.h"

#include <gtest/gtest.h>

#include <random>

using Eigen::Vector3d;

TEST(OrientationFilter, SignEqualsExactPredicateNearCoplanar)
{
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int zeros = 0, filtered = 0;
  for (int it = 0; it < 200000; ++it) {
    // d on (or within a few ulps of) the plane of a, b, c: the cases a plain double
    // determinant gets wrong.
    const Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const double s = u(rng), t = u(rng);
    Vector3d d = a + s * (b - a) + t * (c - a);
    if (it % 3 == 1) {
      d.x() = std::nextafter(d.x(), 2.0);
    } else if (it % 3 == 2) {
      d = a + 0.5 * (b - a) + 0.25 * (c - a) * 0.0; // on the edge line: often exactly coplanar
    }
    const int exact = mf::orient3dSign(a, b, c, d);
    ASSERT_EQ(mf::orient3dSignFiltered(a, b, c, d), exact) << it;
    zeros += exact == 0;
    double bound;
    const double v = mf::orient3dWithBound(a, b, c, d, bound);
    filtered += std::abs(v) > bound;
  }
  EXPECT_GT(zeros, 1000);
  std::cout << "[ filter ] decided by the filter: " << filtered << " of 200000, exact zeros "
            << zeros << "\n";
}

TEST(OrientationFilter, ErrorBoundHoldsAgainstExactIntegers)
{
  // Dyadic coordinates with 20 fractional bits: exact as big integers.
  std::mt19937_64 rng(9);
  int checked = 0;
  for (int it = 0; it < 20000; ++it) {
    Vector3d p[4];
    for (auto& x : p) {
      for (int a = 0; a < 3; ++a) {
        x[a] = mfref::dyadic(rng, -4.0, 4.0, 20);
      }
    }
    if (it % 2) {
      p[3] = p[0] + 0.5 * (p[1] - p[0]) + 0.25 * (p[2] - p[0]); // exactly coplanar
      p[3].y() += std::ldexp(1.0, -20) * (it % 5 - 2);          // or nearly
    }
    using V = mfref::Reference<mfref::BigInt>::Vec;
    auto big = [](const Vector3d& x) {
      return V{mfref::scaled<mfref::BigInt>(x[0], 30),
               mfref::scaled<mfref::BigInt>(x[1], 30),
               mfref::scaled<mfref::BigInt>(x[2], 30)};
    };
    // det of the scaled points = 2^90 det: compare |v - exact| <= bound in that scale.
    const mfref::BigInt exact =
      mfref::Reference<mfref::BigInt>::det(big(p[0]), big(p[1]), big(p[2]), big(p[3]));
    double bound;
    const double v = mf::orient3dWithBound(p[0], p[1], p[2], p[3], bound);
    const long double exactValue = std::ldexp(exact.toLongDouble(), -90);
    EXPECT_LE(std::abs(static_cast<long double>(v) - exactValue), bound * (1.0 + 1e-9) + 1e-300)
      << it;
    EXPECT_EQ(mf::orient3dSignFiltered(p[0], p[1], p[2], p[3]), exact.sign()) << it;
    ++checked;
  }
  EXPECT_EQ(checked, 20000);
}

TEST(OrientationFilter, LatticeCoordinatesIncludingZeros)
{
  // Quarter-integer coordinates: the floating-point evaluation is exact, so the second stage
  // decides (zeros included) without the adaptive predicate; the sign must still be exact.
  std::mt19937_64 rng(10);
  std::uniform_int_distribution<int> c(-8, 8);
  int zeros = 0;
  for (int it = 0; it < 200000; ++it) {
    Vector3d p[4];
    for (auto& x : p) {
      for (int a = 0; a < 3; ++a) {
        x[a] = c(rng) / 4.0;
      }
    }
    if (it % 2) {
      p[3] = p[0] + (p[1] - p[0]) * (c(rng) / 4.0) + (p[2] - p[0]) * (c(rng) / 4.0);
    }
    const int exact = mf::orient3dSign(p[0], p[1], p[2], p[3]);
    ASSERT_EQ(mf::orient3dSignFiltered(p[0], p[1], p[2], p[3]), exact) << it;
    zeros += exact == 0;
  }
  EXPECT_GT(zeros, 50000);
}
