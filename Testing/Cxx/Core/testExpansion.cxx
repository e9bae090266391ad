// Tests of mfExpansion: the error-free transformations are exact (checked in long double where
// its 64-bit mantissa holds the exact result), and expansions grown from cancelling terms keep
// the exact value and sign.
#include "mfExpansion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {
namespace ex = mf::expansion;

TEST(Expansion, TwoSumTwoDiffTwoProductAreExact)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 10000; ++i) {
    // 20-bit mantissas: sums and products fit a long double's 64 bits exactly.
    const double a = std::ldexp(std::round(std::ldexp(u(rng), 20)), -20 + (i % 7));
    const double b = std::ldexp(std::round(std::ldexp(u(rng), 20)), -30);
    double s, e;
    ex::twoSum(a, b, s, e);
    EXPECT_EQ((long double)s + e, (long double)a + b);
    ex::twoDiff(a, b, s, e);
    EXPECT_EQ((long double)s + e, (long double)a - b);
    ex::twoProduct(a, b, s, e);
    EXPECT_EQ((long double)s + e, (long double)a * b);
  }
}

TEST(Expansion, GrowKeepsTheExactValueAndSign)
{
  // 1 + 2^-60 - 1 - 2^-61: the floating-point sum is 0, the exact value 2^-61.
  double e[8];
  int n = 0;
  for (double t : {1.0, std::ldexp(1.0, -60), -1.0, -std::ldexp(1.0, -61)})
    n = ex::grow(e, n, t);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(e[0], std::ldexp(1.0, -61));
  EXPECT_EQ(ex::sign(e, n), 1);
  n = ex::grow(e, n, -std::ldexp(1.0, -61));
  EXPECT_EQ(n, 0);
  EXPECT_EQ(ex::sign(e, n), 0);

  // The same with growable expansions: (1 + 2^-60)^2 - 1 - 2^-59 = 2^-120.
  const ex::Expansion x = ex::sum({1.0}, {std::ldexp(1.0, -60)});
  ex::Expansion p = ex::product(x, x);
  p = ex::sum(p, ex::negate({1.0, std::ldexp(1.0, -59)}));
  EXPECT_EQ(ex::sign(p), 1);
  EXPECT_EQ(ex::sign(ex::sum(p, {-std::ldexp(1.0, -120)})), 0);
  EXPECT_EQ(ex::sign(ex::difference(1.0, 1.0)), 0);
  EXPECT_EQ(ex::sign(ex::difference(1.0, std::nextafter(1.0, 2.0))), -1);
}
} // namespace
