// Tests of mfLineCrossing: the exact comparison of the parameters at which a line crosses two
// planes, against exact integer arithmetic (mfWalkReference.h) on small lattice configurations.
#include "mfError.h"
#include "mfLineCrossing.h"
#include "mfWalkReference.h"

#include <gtest/gtest.h>

#include <random>

using Eigen::Vector3d;

TEST(LineCrossing, CompareLinePlaneCrossingsIsExact)
{
  // Against exact integer arithmetic on small lattice configurations, many of them ties.
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> c(-3, 3);
  int ties = 0, checked = 0;
  for (int it = 0; it < 20000; ++it) {
    Vector3d q, p, A[3], B[3];
    for (int a = 0; a < 3; ++a) {
      q[a] = c(rng);
      p[a] = c(rng);
      for (int k = 0; k < 3; ++k) {
        A[k][a] = c(rng);
        B[k][a] = c(rng);
      }
    }
    using V = mfref::Reference<mfref::Int128>::Vec;
    auto iv = [](const Vector3d& x) {
      return V{(mfref::Int128)x[0], (mfref::Int128)x[1], (mfref::Int128)x[2]};
    };
    auto det = [&](const Vector3d* P, const Vector3d& x) {
      return mfref::Reference<mfref::Int128>::det(iv(P[0]), iv(P[1]), iv(P[2]), iv(x));
    };
    const mfref::Int128 aA = det(A, q), bA = det(A, p), aB = det(B, q), bB = det(B, p);
    const mfref::Int128 dA = aA - bA, dB = aB - bB;
    if (dA == 0 || dB == 0) {
      EXPECT_THROW(mf::compareLinePlaneCrossings(q, p, A, B), mf::InputError);
      continue;
    }
    // tA - tB = aA / dA - aB / dB
    const mfref::Int128 num = aA * dB - aB * dA;
    const int expected = mfref::signOf(num) * mfref::signOf(dA) * mfref::signOf(dB);
    EXPECT_EQ(mf::compareLinePlaneCrossings(q, p, A, B), expected);
    ties += expected == 0;
    ++checked;
  }
  EXPECT_GT(ties, 100);
  EXPECT_GT(checked, 10000);
}
