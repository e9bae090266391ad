// Tests of mfWignerBatch: the batched D(R) v against the one-at-a-time WignerD (bit for bit on
// the portable build, where neither rounds through fused multiply-adds) and against the matrix
// exponential of the generators (an independent reference), on both instruction sets.
#include "mfError.h"
#include "mfRandom.h"
#include "mfRotation.h"
#include "mfSphericalHarmonics.h"
#include "mfWignerBatch.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {
using mf::Matrix9d;
using mf::SH9;

Matrix9d expmOfGenerators(const Eigen::Quaterniond& q)
{
  const Eigen::AngleAxisd aa(q.normalized());
  const Eigen::Vector3d w = aa.angle() * aa.axis();
  const Matrix9d A =
    w.x() * mf::shGenerator(0) + w.y() * mf::shGenerator(1) + w.z() * mf::shGenerator(2);
  return A.exp();
}

// Random rotations (some scaled, some negated: only the direction of q matters), the identity,
// half turns and rotations within 1e-120 of beta = 0 or pi (the lanes hand those to WignerD).
std::vector<Eigen::Quaterniond> testQuaternions(int n)
{
  mf::SplitMix rng(11);
  std::vector<Eigen::Quaterniond> q;
  for (int i = 0; i < n; ++i) {
    Eigen::Quaterniond r = mf::randomRotation(rng);
    if (i % 5 == 1)
      r.coeffs() *= 1.7;
    if (i % 7 == 2)
      r.coeffs() = -r.coeffs();
    q.push_back(r);
  }
  q.insert(q.begin() + 3, Eigen::Quaterniond(1, 0, 0, 0));
  q.insert(q.begin() + 6, Eigen::Quaterniond(0, 1, 0, 0));
  q.insert(q.begin() + 9, Eigen::Quaterniond(0, 0.6, 0.8, 0));
  q.insert(q.begin() + 10, Eigen::Quaterniond(0.8, 1e-130, 0, 0.6));
  q.insert(q.begin() + 17, Eigen::Quaterniond(1e-125, 0.6, 0.8, 1e-130));
  q.insert(q.begin() + 18, Eigen::Quaterniond(std::cos(0.3), 0, 0, std::sin(0.3)));
  return q;
}

void checkBatch(bool transpose, bool portable)
{
  // 203 items: groups of four and a tail of three.
  const std::vector<Eigen::Quaterniond> q = testQuaternions(197);
  const int n = static_cast<int>(q.size());
  mf::SplitMix rng(5);
  std::vector<SH9> in(n), out(n, SH9::Constant(NAN));
  std::vector<mf::WignerBatchItem> items(n);
  for (int i = 0; i < n; ++i) {
    in[i] = i % 2 ? mf::frameSH(mf::randomRotation(rng)) : SH9::Random();
    items[i] = {q[i].w(), q[i].x(), q[i].y(), q[i].z(), in[i].data(), out[i].data()};
  }
  mf::applyWignerBatch(items.data(), n, transpose, portable);
  double err = 0;
  int differ = 0;
  for (int i = 0; i < n; ++i) {
    const mf::WignerD d(q[i]);
    const SH9 one = transpose ? d.applyTranspose(in[i]) : d.apply(in[i]);
    const Matrix9d E = expmOfGenerators(q[i]);
    const SH9 ref = transpose ? SH9(E.transpose() * in[i]) : SH9(E * in[i]);
    err = std::max(err, (out[i] - ref).cwiseAbs().maxCoeff() / std::max(1.0, in[i].norm()));
    EXPECT_LT((out[i] - one).cwiseAbs().maxCoeff(), 1e-15) << "item " << i;
    for (int k = 0; k < 9; ++k)
      differ += out[i][k] != one[k];
  }
  EXPECT_LT(err, 1e-13);
#if !defined(__FMA__)
  // The same IEEE operations in the same order: identical bits.
  EXPECT_EQ(differ, 0);
#endif
}
// The float lanes against WignerD in double, on float inputs (the optimiser's stored vectors).
// Bound: the quaternion's components round by u = 2^-24 (a rotation error of at most ~2u, moved
// by at most l = 4 times that in band 4: 8u |v|); the phases are a few float operations each
// (cos/sin of 4 beta after 4 complex products: ~20u); each of the five sparse factors rounds
// every output once or twice per term (<= 4u |v| each, the factors being orthogonal): all in all
// about 50u = 3e-6 |v| in the worst case; errors of random sign add up as a square root, so the
// typical error is a few u. Measured: max 1.0e-6 |v|, rms 3.7e-7 |v| over these items.
using SH9f = Eigen::Matrix<float, 9, 1>;

// Max and rms of |out - WignerD(q) in| / |in| over the items, for each instruction set; differ:
// the entries where the two instruction sets disagree (none: both copies perform the same float
// operations).
void floatLaneErrors(bool transpose, double err[2], double rms[2], int* differ)
{
  const std::vector<Eigen::Quaterniond> q = testQuaternions(397);
  const int n = static_cast<int>(q.size());
  mf::SplitMix rng(9);
  std::vector<SH9f> in(n);
  std::vector<SH9f> out[2] = {std::vector<SH9f>(n, SH9f::Constant(NAN)),
                              std::vector<SH9f>(n, SH9f::Constant(NAN))};
  std::vector<mf::WignerBatchItemF> items(n);
  for (int i = 0; i < n; ++i)
    in[i] = (i % 2 ? mf::frameSH(mf::randomRotation(rng)) : SH9::Random()).cast<float>();
  for (int portable = 0; portable < 2; ++portable) {
    for (int i = 0; i < n; ++i)
      items[i] = {q[i].w(), q[i].x(), q[i].y(), q[i].z(), in[i].data(), out[portable][i].data()};
    mf::applyWignerBatchFloat(items.data(), n, transpose, portable);
    double sum2 = 0;
    err[portable] = 0;
    for (int i = 0; i < n; ++i) {
      const mf::WignerD d(q[i]);
      const SH9 x = in[i].cast<double>();
      const SH9 ref = transpose ? d.applyTranspose(x) : d.apply(x);
      const double e = (out[portable][i].cast<double>() - ref).norm() / x.norm();
      err[portable] = std::max(err[portable], e);
      sum2 += e * e;
    }
    rms[portable] = std::sqrt(sum2 / n);
  }
  *differ = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 9; ++k)
      *differ += out[0][i][k] != out[1][i][k];
}
} // namespace

TEST(WignerBatch, FloatLanesWithinTheirRoundingOfWignerD)
{
  for (const bool transpose : {false, true}) {
    double err[2], rms[2];
    int differ = -1;
    floatLaneErrors(transpose, err, rms, &differ);
    for (int portable = 0; portable < 2; ++portable) {
      EXPECT_LT(err[portable], 3e-6) << "transpose " << transpose << " portable " << portable;
      EXPECT_LT(rms[portable], 1e-6) << "transpose " << transpose << " portable " << portable;
      // Not accidentally the double code: float rounding shows.
      EXPECT_GT(err[portable], 1e-8);
      std::printf("float lanes%s%s: max %.3g, rms %.3g relative\n",
                  portable ? " (SSE2)" : "",
                  transpose ? ", transpose" : "",
                  err[portable],
                  rms[portable]);
    }
    // Same float operations on both instruction sets: the compact field does not depend on the
    // machine.
    EXPECT_EQ(differ, 0) << "transpose " << transpose;
  }
}

TEST(WignerBatch, FloatPairsAreTheTwoDirectionsBitForBit)
{
  // applyWignerPairsFloat computes the phases once for both directions: the same bits as the
  // transposed batch on the first vectors and the plain one on the second, on both instruction
  // sets: beta near 0 and pi (testQuaternions) and a quaternion below the float range (WignerD
  // in double) included.
  std::vector<Eigen::Quaterniond> q = testQuaternions(397);
  q.insert(q.begin() + 20, Eigen::Quaterniond(3e-7, 2e-7, 0, 1e-7));
  const int n = static_cast<int>(q.size());
  mf::SplitMix rng(11);
  std::vector<SH9f> a(n), b(n), aT(n), bD(n), pT(n), pD(n);
  for (int i = 0; i < n; ++i) {
    a[i] = mf::frameSH(mf::randomRotation(rng)).cast<float>();
    b[i] = SH9::Random().cast<float>();
  }
  for (const bool portable : {false, true}) {
    std::vector<mf::WignerBatchItemF> t(n), d(n);
    std::vector<mf::WignerPairItemF> p(n);
    for (int i = 0; i < n; ++i) {
      t[i] = {q[i].w(), q[i].x(), q[i].y(), q[i].z(), a[i].data(), aT[i].data()};
      d[i] = {q[i].w(), q[i].x(), q[i].y(), q[i].z(), b[i].data(), bD[i].data()};
      p[i] = {{q[i].w(), q[i].x(), q[i].y(), q[i].z(), a[i].data(), pT[i].data()},
              b[i].data(),
              pD[i].data()};
    }
    mf::applyWignerBatchFloat(t.data(), n, true, portable);
    mf::applyWignerBatchFloat(d.data(), n, false, portable);
    // Runs of 32 (the optimiser's) and a last partial group.
    for (int i = 0; i < n; i += 32)
      mf::applyWignerPairsFloat(p.data() + i, std::min(32, n - i), portable);
    int differ = 0;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 9; ++k)
        differ += (pT[i][k] != aT[i][k]) + (pD[i][k] != bD[i][k]);
    EXPECT_EQ(differ, 0) << "portable " << portable;
  }
}

TEST(WignerBatch, FloatLanesEdgeCases)
{
  // Empty, one item, and beta within 1e-12 of 0 and pi (b^ or a^ taken as 1: D depends on
  // alpha + gamma or alpha - gamma only), a quaternion below the float range (WignerD in double).
  mf::applyWignerBatchFloat(nullptr, 0, false);
  const std::vector<Eigen::Quaterniond> q = {
    Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized(),
    Eigen::Quaterniond(std::cos(0.4), 1e-13, -2e-13, std::sin(0.4)),
    Eigen::Quaterniond(1e-13, std::cos(1.1), std::sin(1.1), 3e-13),
    Eigen::Quaterniond(1, 0, 0, 0),
    Eigen::Quaterniond(0, 0, 1, 0),
    Eigen::Quaterniond(3e-7, 2e-7, 0, 1e-7)};
  const SH9f in = SH9f::LinSpaced(-1, 1);
  for (const bool portable : {false, true})
    for (int i = 0; i < static_cast<int>(q.size()); ++i) {
      SH9f out;
      const mf::WignerBatchItemF item{
        q[i].w(), q[i].x(), q[i].y(), q[i].z(), in.data(), out.data()};
      mf::applyWignerBatchFloat(&item, 1, false, portable);
      EXPECT_LT((out.cast<double>() - mf::applyWigner(q[i], in.cast<double>())).norm(),
                3e-6 * in.norm())
        << "item " << i;
      mf::applyWignerBatchFloat(&item, 1, true, portable);
      EXPECT_LT((out.cast<double>() - mf::applyWignerTranspose(q[i], in.cast<double>())).norm(),
                3e-6 * in.norm())
        << "item " << i;
    }
}

TEST(WignerBatch, EqualsWignerDAndTheMatrixExponential)
{
  checkBatch(false, false);
  checkBatch(true, false);
}

TEST(WignerBatch, PortableCodeEqualsWignerD)
{
  checkBatch(false, true);
  checkBatch(true, true);
}

TEST(WignerBatch, EmptyAndSingleBatches)
{
  mf::applyWignerBatch(nullptr, 0, false);
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized();
  const SH9 in = SH9::LinSpaced(-1, 1);
  SH9 out;
  const mf::WignerBatchItem item{q.w(), q.x(), q.y(), q.z(), in.data(), out.data()};
  mf::applyWignerBatch(&item, 1, false);
  EXPECT_LT((out - mf::applyWigner(q, in)).cwiseAbs().maxCoeff(), 1e-15);
  mf::applyWignerBatch(&item, 1, true);
  EXPECT_LT((out - mf::applyWignerTranspose(q, in)).cwiseAbs().maxCoeff(), 1e-15);
}

// A zero quaternion among good ones throws (AVX2 where there is one), and so does a NaN one
// (portable copy, transposed): the double lanes (Vector SH9) or the float lanes (SH9f).
template<class Vector, class Item>
void expectBadQuaternionsThrow(void (*apply)(const Item*, int, bool, bool))
{
  const Vector in = Vector::Ones();
  std::vector<Vector> out(5);
  std::vector<Item> items;
  for (int i = 0; i < 5; ++i)
    items.push_back({1, 0.5, 0.5, 0.5, in.data(), out[i].data()});
  items[3].w = items[3].x = items[3].y = items[3].z = 0;
  EXPECT_THROW(apply(items.data(), 5, false, false), mf::InputError);
  items[3].w = NAN;
  EXPECT_THROW(apply(items.data(), 5, true, true), mf::InputError);
}

TEST(WignerBatch, BadQuaternionThrowsLikeWignerD)
{
  expectBadQuaternionsThrow<SH9, mf::WignerBatchItem>(mf::applyWignerBatch);
  expectBadQuaternionsThrow<SH9f, mf::WignerBatchItemF>(mf::applyWignerBatchFloat);
}
