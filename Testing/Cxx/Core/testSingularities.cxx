// Tests of mfSingularities: the group, matching, loop classification with the sign rule of
// docs/SH-FACTS.md s7, and the grid extraction on the synthetic fields verified there
// (R_z(+-atan2(y, x)/4) on an 8x8x4 grid, random gauges, a line along x), plus whole curves
// (mfSingularGraph) of the extracted edges, masks, holonomy and bad input.
#include "mfError.h"
#include "mfSingularGraph.h"
#include "mfSingularities.h"
#include "mfSphericalHarmonics.h"

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace {
constexpr double kPi = 3.14159265358979323846;
using mf::SingularityType;

Eigen::Quaterniond axisAngle(double angle, const Eigen::Vector3d& axis)
{
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

Eigen::Quaterniond randomQuaternion(std::mt19937& rng)
{
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// ---- group -----------------------------------------------------------------------------------
TEST(Singularities, OctahedralGroup)
{
  EXPECT_EQ(mf::octahedralElement(0), Eigen::Matrix3d::Identity());
  std::map<int, int> angles;
  for (int a = 0; a < 24; ++a) {
    const Eigen::Matrix3d& G = mf::octahedralElement(a);
    EXPECT_EQ(G.determinant(), 1);
    EXPECT_EQ(G.transpose() * G, Eigen::Matrix3d::Identity());
    EXPECT_EQ(G.cwiseAbs().sum(), 3); // a signed permutation
    for (int b = 0; b < a; ++b)
      EXPECT_NE(G, mf::octahedralElement(b));
    for (int b = 0; b < 24; ++b)
      EXPECT_EQ(mf::octahedralElement(mf::octahedralProduct(a, b)), G * mf::octahedralElement(b));
    EXPECT_EQ(mf::octahedralElement(mf::octahedralInverse(a)), G.transpose());
    const int deg = mf::octahedralAngleDegrees(a);
    ++angles[deg];
    const Eigen::AngleAxisd aa(G);
    EXPECT_NEAR(aa.angle(), deg * kPi / 180, 1e-12);
    const Eigen::Vector3d k = mf::octahedralAxis(a);
    if (deg == 90) {
      // G is the rotation by +90 degrees about the unit coordinate axis k.
      EXPECT_EQ(k.cwiseAbs().sum(), 1);
      EXPECT_LT((Eigen::AngleAxisd(kPi / 2, k).toRotationMatrix() - G).norm(), 1e-15);
    } else if (deg == 180 || deg == 120) {
      EXPECT_NEAR(k.norm(), 1, 1e-15);
      EXPECT_LT((Eigen::AngleAxisd(deg * kPi / 180, k).toRotationMatrix() - G).norm(), 1e-15);
    } else {
      EXPECT_EQ(k, Eigen::Vector3d::Zero());
    }
  }
  // 1 identity, 6 quarter turns, 8 third turns, 3 + 6 half turns.
  EXPECT_EQ(angles[0], 1);
  EXPECT_EQ(angles[90], 6);
  EXPECT_EQ(angles[120], 8);
  EXPECT_EQ(angles[180], 9);
  EXPECT_THROW(mf::octahedralElement(24), mf::InputError);
  EXPECT_THROW(mf::octahedralProduct(-1, 0), mf::InputError);
}

TEST(Singularities, NearestElementIsTheFrobeniusNearest)
{
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    Eigen::Matrix3d M;
    if (i % 2)
      M = mf::rotationMatrix(randomQuaternion(rng));
    else
      for (int r = 0; r < 9; ++r)
        M(r) = u(rng);
    int best = 0;
    for (int k = 1; k < 24; ++k)
      if ((mf::octahedralElement(k) - M).norm() < (mf::octahedralElement(best) - M).norm())
        best = k;
    double trace;
    EXPECT_EQ(mf::nearestOctahedral(M, &trace), best);
    EXPECT_NEAR(trace, (mf::octahedralElement(best).transpose() * M).trace(), 1e-15);
  }
}

TEST(Singularities, MatchingRecoversTheGroupElement)
{
  // R_b = R_ab R_a G E with a residual E below 45 degrees: the match is G.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Matrix3d Ra = mf::rotationMatrix(randomQuaternion(rng));
    const Eigen::Matrix3d Rab = mf::rotationMatrix(randomQuaternion(rng));
    const int g = (int)(rng() % 24);
    const Eigen::Vector3d w = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * 0.7;
    const Eigen::Matrix3d Rb =
      Rab * Ra * mf::octahedralElement(g) * mf::rotationMatrix(mf::quaternionExp(w));
    EXPECT_EQ(mf::matchFrames(Ra, Rab, Rb), g);
  }
  EXPECT_EQ(mf::loopElement(3, mf::octahedralInverse(3), 5, mf::octahedralInverse(5)), 0);
}

TEST(Singularities, LoopClassificationSignRule)
{
  const Eigen::Vector3d z(0, 0, 1);
  const auto elementOf = [](const Eigen::Quaterniond& q) {
    return mf::nearestOctahedral(mf::rotationMatrix(q));
  };
  const int minus90z = elementOf(axisAngle(-kPi / 2, z));
  const int plus90z = elementOf(axisAngle(kPi / 2, z));
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // SH-FACTS s7: G_loop = R_z(-90) for the valence-3 field with a counter-clockwise loop.
  mf::LoopClassification c = mf::classifyLoop(minus90z, I, z);
  EXPECT_EQ(c.type, SingularityType::Valence3);
  EXPECT_NEAR(c.alignment, -1, 1e-15);
  EXPECT_EQ(mf::classifyLoop(plus90z, I, z).type, SingularityType::Valence5);
  // Reversing the loop (normal -z) or turning the frame upside down swaps the sense.
  EXPECT_EQ(mf::classifyLoop(minus90z, I, -z).type, SingularityType::Valence5);
  const Eigen::Matrix3d flip = mf::rotationMatrix(axisAngle(kPi, Eigen::Vector3d(1, 0, 0)));
  EXPECT_EQ(mf::classifyLoop(minus90z, flip, z).type, SingularityType::Valence5);
  // The frame axis perpendicular to the edge: misaligned; tilted by 50 degrees: still aligned.
  const int plus90x = elementOf(axisAngle(kPi / 2, Eigen::Vector3d(1, 0, 0)));
  EXPECT_EQ(mf::classifyLoop(plus90x, I, z).type, SingularityType::Misaligned);
  const Eigen::Matrix3d tilt =
    mf::rotationMatrix(axisAngle(50 * kPi / 180, Eigen::Vector3d(0, 1, 0)));
  c = mf::classifyLoop(minus90z, tilt, z);
  EXPECT_EQ(c.type, SingularityType::Valence3);
  EXPECT_NEAR(c.alignment, -std::cos(50 * kPi / 180), 1e-15);
  EXPECT_EQ(mf::classifyLoop(minus90z, tilt, z, 0.7).type, SingularityType::Misaligned);
  // Half and third turns, identity.
  EXPECT_EQ(mf::classifyLoop(elementOf(axisAngle(kPi, z)), I, z).type, SingularityType::HalfTurn);
  EXPECT_EQ(
    mf::classifyLoop(elementOf(axisAngle(2 * kPi / 3, Eigen::Vector3d(1, 1, 1))), I, z).type,
    SingularityType::Other);
  EXPECT_EQ(mf::classifyLoop(0, I, z).type, SingularityType::Regular);
  EXPECT_THROW(mf::classifyLoop(minus90z, I, Eigen::Vector3d::Zero()), mf::InputError);
  EXPECT_EQ(mf::singularityValence(SingularityType::Valence3), 3);
  EXPECT_EQ(mf::singularityValence(SingularityType::Valence5), 5);
  EXPECT_EQ(mf::singularityValence(SingularityType::HalfTurn), 0);
}

// ---- synthetic grid fields -------------------------------------------------------------------
// Voxel centres at origin + ijk * spacing; the field is a function of the centre.
template<class Field>
std::vector<Eigen::Quaterniond> sampleField(const mf::VoxelGrid& g, Field f)
{
  std::vector<Eigen::Quaterniond> R(g.voxelCount());
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        R[g.index(i, j, k)] = f(g.centre(i, j, k));
  return R;
}

mf::VoxelGrid zGrid(int nz = 4, double hz = 1)
{
  // 8 x 8 x nz cells with the z axis through the corners between cells 3 and 4.
  mf::VoxelGrid g;
  g.dims = {8, 8, nz};
  g.spacing = Eigen::Vector3d(1, 1, hz);
  g.origin = Eigen::Vector3d(-3.5, -3.5, 0.25);
  return g;
}

Eigen::Quaterniond zField(const Eigen::Vector3d& p, double sign)
{
  return axisAngle(sign * std::atan2(p.y(), p.x()) / 4, Eigen::Vector3d(0, 0, 1));
}

// The whole curves (mfSingularGraph) of extracted edges s.
mf::SingularGraph curvesOf(const mf::SingularityGraph& s,
                           const mf::VoxelGrid& g,
                           const std::vector<Eigen::Quaterniond>& R,
                           const std::vector<unsigned char>& mask = {},
                           const mf::SingularityOptions& options = mf::SingularityOptions())
{
  return mf::buildSingularGraph(s, g, R, mask, options);
}

void expectSingleZLine(const mf::SingularityGraph& s,
                       const mf::VoxelGrid& g,
                       const std::vector<Eigen::Quaterniond>& R,
                       SingularityType t,
                       const mf::SingularityOptions& options = mf::SingularityOptions())
{
  ASSERT_EQ((int)s.edges.size(), g.dims[2]);
  for (const auto& e : s.edges) {
    EXPECT_EQ(e.axis, 2);
    EXPECT_EQ(e.voxel[0], 3);
    EXPECT_EQ(e.voxel[1], 3);
    EXPECT_EQ(e.loop.type, t);
    EXPECT_NEAR(std::abs(e.loop.alignment), 1, 1e-12);
    EXPECT_EQ(e.length, g.spacing.z());
    // The dual edge lies on the z axis, between the corners k - 1/2 and k + 1/2.
    const Eigen::Vector3d p0 = s.points[e.points[0]], p1 = s.points[e.points[1]];
    EXPECT_NEAR(p0.x(), 0, 1e-15);
    EXPECT_NEAR(p0.y(), 0, 1e-15);
    EXPECT_NEAR(p1.z() - p0.z(), g.spacing.z(), 1e-15);
    EXPECT_NEAR(p0.z(), g.origin.z() + (e.voxel[2] - 0.5) * g.spacing.z(), 1e-15);
  }
  EXPECT_EQ(s.edgeCounts[(int)t], g.dims[2]);
  EXPECT_NEAR(s.totalLength, g.dims[2] * g.spacing.z(), 1e-14);
  // One open polyline spanning the grid, in order along z.
  const mf::SingularGraph graph = curvesOf(s, g, R, {}, options);
  ASSERT_EQ(graph.curves.size(), 1u);
  const mf::SingularGraphCurve& c = graph.curves[0];
  EXPECT_EQ(c.type, t);
  EXPECT_FALSE(c.closed);
  EXPECT_EQ((int)c.points.size(), g.dims[2] + 1);
  EXPECT_EQ((int)c.edges.size(), g.dims[2]);
  EXPECT_NEAR(c.rawLength, g.dims[2] * g.spacing.z(), 1e-14);
  EXPECT_NEAR(c.length, g.dims[2] * g.spacing.z(), 1e-12);
  const double z0 = g.origin.z() - 0.5 * g.spacing.z(), z1 = z0 + g.dims[2] * g.spacing.z();
  const double za = s.points[c.points.front()].z(), zb = s.points[c.points.back()].z();
  EXPECT_NEAR(std::min(za, zb), z0, 1e-14);
  EXPECT_NEAR(std::max(za, zb), z1, 1e-14);
  for (size_t i = 1; i < c.points.size(); ++i)
    EXPECT_NEAR(
      std::abs(s.points[c.points[i]].z() - s.points[c.points[i - 1]].z()), g.spacing.z(), 1e-14);
}

TEST(Singularities, ZAxisFieldsGiveValence3And5)
{
  const mf::VoxelGrid g = zGrid();
  for (double sign : {+1.0, -1.0}) {
    const auto R = sampleField(g, [&](const Eigen::Vector3d& p) { return zField(p, sign); });
    const mf::SingularityGraph s = mf::extractSingularities(g, R, {}, {});
    EXPECT_EQ(s.loopsTested, 532); // 7*7*4 + 8*7*3 + 7*8*3: every interior edge
    expectSingleZLine(s, g, R, sign > 0 ? SingularityType::Valence3 : SingularityType::Valence5);
    // For the "+" field G_loop = R_z(-90 degrees) exactly.
    if (sign > 0) {
      EXPECT_EQ(
        mf::octahedralElement(s.edges[0].loop.element),
        mf::rotationMatrix(axisAngle(-kPi / 2, Eigen::Vector3d(0, 0, 1))).array().round().matrix());
    }
    EXPECT_EQ(s.maxHolonomyAngle, 0);
    EXPECT_LT(s.maxResidualAngle, kPi / 4); // every matching well inside its cell
  }
}

TEST(Singularities, RandomGaugesGiveTheSameResult)
{
  // Local frames R'_c = Q_c R_c, transports R'_ab = Q_b Q_a^T, nu in cell-a coordinates.
  const mf::VoxelGrid g = zGrid();
  std::mt19937 rng(3);
  std::vector<Eigen::Quaterniond> Q(g.voxelCount());
  for (auto& q : Q)
    q = randomQuaternion(rng);
  for (double sign : {+1.0, -1.0}) {
    auto R = sampleField(g, [&](const Eigen::Vector3d& p) { return zField(p, sign); });
    for (size_t v = 0; v < R.size(); ++v)
      R[v] = Q[v] * R[v];
    std::vector<Eigen::Quaterniond> T(3 * R.size(), Eigen::Quaterniond::Identity());
    const int stride[3] = {1, g.dims[0], g.dims[0] * g.dims[1]};
    for (int k = 0; k < g.dims[2]; ++k)
      for (int j = 0; j < g.dims[1]; ++j)
        for (int i = 0; i < g.dims[0]; ++i) {
          const int v = g.index(i, j, k), ijk[3] = {i, j, k};
          for (int a = 0; a < 3; ++a)
            if (ijk[a] + 1 < g.dims[a])
              T[3 * v + a] = Q[v + stride[a]] * Q[v].conjugate();
        }
    mf::SingularityOptions opt;
    opt.localDirection = [&](int v, const Eigen::Vector3d& d) { return Q[v] * d; };
    const mf::SingularityGraph s = mf::extractSingularities(g, R, {}, T, opt);
    EXPECT_EQ(s.loopsTested, 532);
    expectSingleZLine(
      s, g, R, sign > 0 ? SingularityType::Valence3 : SingularityType::Valence5, opt);
    EXPECT_LT(s.maxHolonomyAngle, 1e-7); // flat: H = Q_a Q_a^T up to round-off
  }
}

TEST(Singularities, FullLineAlongZIsOnePolylineOfTheRightLength)
{
  // Finer spacing along z and more layers: still one curve, length nz * hz.
  const mf::VoxelGrid g = zGrid(7, 0.25);
  const auto R = sampleField(g, [&](const Eigen::Vector3d& p) { return zField(p, 1); });
  const mf::SingularityGraph s = mf::extractSingularities(g, R, {}, {});
  expectSingleZLine(s, g, R, SingularityType::Valence3);
  EXPECT_NEAR(curvesOf(s, g, R).curves[0].rawLength, 1.75, 1e-15);
}

TEST(Singularities, LineAlongX)
{
  // R_x(atan2(z, y)/4) with the x axis between cells: the 4 yz-loops, valence 3, length 4 h_x.
  mf::VoxelGrid g;
  g.dims = {4, 8, 8};
  g.spacing = Eigen::Vector3d(0.5, 1, 1);
  g.origin = Eigen::Vector3d(0, -3.5, -3.5);
  const auto R = sampleField(g, [](const Eigen::Vector3d& p) {
    return axisAngle(std::atan2(p.z(), p.y()) / 4, Eigen::Vector3d(1, 0, 0));
  });
  const mf::SingularityGraph s = mf::extractSingularities(g, R, {}, {});
  ASSERT_EQ(s.edges.size(), 4u);
  for (const auto& e : s.edges) {
    EXPECT_EQ(e.axis, 0);
    EXPECT_EQ(e.loop.type, SingularityType::Valence3);
    EXPECT_EQ(e.length, 0.5);
    EXPECT_NEAR(s.points[e.points[0]].y(), 0, 1e-15);
    EXPECT_NEAR(s.points[e.points[0]].z(), 0, 1e-15);
  }
  const mf::SingularGraph graph = curvesOf(s, g, R);
  ASSERT_EQ(graph.curves.size(), 1u);
  EXPECT_NEAR(graph.curves[0].rawLength, 2, 1e-15);
  EXPECT_EQ(s.edgeCounts[(int)SingularityType::Valence3], 4);
}

TEST(Singularities, TwoLinesGiveTwoCurves)
{
  // Two +1/4 lines along z at x = -2 and x = 2: the field angle is the sum of both windings.
  mf::VoxelGrid g;
  g.dims = {12, 8, 3};
  g.origin = Eigen::Vector3d(-5.5, -3.5, 0);
  const auto R = sampleField(g, [](const Eigen::Vector3d& p) {
    const double a = std::atan2(p.y(), p.x() + 2) + std::atan2(p.y(), p.x() - 2);
    return axisAngle(a / 4, Eigen::Vector3d(0, 0, 1));
  });
  const mf::SingularityGraph s = mf::extractSingularities(g, R, {}, {});
  ASSERT_EQ(s.edges.size(), 6u);
  const mf::SingularGraph graph = curvesOf(s, g, R);
  ASSERT_EQ(graph.curves.size(), 2u);
  std::set<double> xs;
  for (const auto& c : graph.curves) {
    EXPECT_EQ(c.type, SingularityType::Valence3);
    EXPECT_NEAR(c.rawLength, 3, 1e-15);
    xs.insert(std::round(s.points[c.points[0]].x()));
  }
  EXPECT_EQ(xs, (std::set<double>{-2, 2}));
}

TEST(Singularities, MaskBreaksTheLine)
{
  // Masking out voxel (3, 3, 1) removes the loops through it: the z-edge at k = 1 and the
  // x/y-edges touching that voxel (which were regular anyway).
  const mf::VoxelGrid g = zGrid();
  const auto R = sampleField(g, [&](const Eigen::Vector3d& p) { return zField(p, 1); });
  std::vector<unsigned char> mask(g.voxelCount(), 1);
  auto Rbad = R;
  mask[g.index(3, 3, 1)] = 0;
  Rbad[g.index(3, 3, 1)] = Eigen::Quaterniond(0, 0, 0, 0); // masked voxels are never read
  const mf::SingularityGraph s = mf::extractSingularities(g, Rbad, mask, {});
  // 4 z-loops of level 1 and, in x and y, the loops of levels (0,1) and (1,2) around the voxel.
  EXPECT_EQ(s.loopsTested, 532 - 4 - 4 - 4);
  ASSERT_EQ(s.edges.size(), 3u);
  const mf::SingularGraph graph = curvesOf(s, g, Rbad, mask);
  ASSERT_EQ(graph.curves.size(), 2u);
  std::multiset<double> lengths;
  for (const auto& c : graph.curves)
    lengths.insert(c.rawLength);
  EXPECT_EQ(lengths, (std::multiset<double>{1, 2}));
  // Everything masked: nothing tested, nothing found.
  const mf::SingularityGraph none =
    mf::extractSingularities(g, R, std::vector<unsigned char>(g.voxelCount(), 0), {});
  EXPECT_EQ(none.loopsTested, 0);
  EXPECT_TRUE(none.edges.empty());
}

TEST(Singularities, ConstantFieldIsRegular)
{
  const mf::VoxelGrid g = zGrid();
  std::mt19937 rng(4);
  const Eigen::Quaterniond q = randomQuaternion(rng);
  const std::vector<Eigen::Quaterniond> R(g.voxelCount(), q);
  const mf::SingularityGraph s = mf::extractSingularities(g, R, {}, {});
  EXPECT_EQ(s.loopsTested, 532);
  EXPECT_TRUE(s.edges.empty());
  EXPECT_TRUE(curvesOf(s, g, R).curves.empty());
  EXPECT_EQ(s.totalLength, 0);
  EXPECT_LT(s.maxResidualAngle, 1e-7);
}

// The transports of T (3 per voxel) read in place from three (w, x, y, z) arrays give exactly
// the graph s of the vector form.
void expectSameAsInPlace(const mf::VoxelGrid& g,
                         const std::vector<Eigen::Quaterniond>& R,
                         const std::vector<Eigen::Quaterniond>& T,
                         const mf::SingularityGraph& s)
{
  std::array<std::vector<double>, 3> values;
  mf::TransportArrays arrays;
  for (int a = 0; a < 3; ++a) {
    for (size_t v = 0; v < R.size(); ++v) {
      const Eigen::Quaterniond& t = T[3 * v + a];
      values[a].insert(values[a].end(), {t.w(), t.x(), t.y(), t.z()});
    }
    arrays.axis[a] = values[a].data();
  }
  const mf::SingularityGraph p = mf::extractSingularitiesInPlace(g, R, {}, arrays);
  EXPECT_EQ(p.loopsTested, s.loopsTested);
  EXPECT_EQ(p.edgeCounts, s.edgeCounts);
  EXPECT_EQ(p.maxHolonomyAngle, s.maxHolonomyAngle);
  EXPECT_EQ(p.maxResidualAngle, s.maxResidualAngle);
  ASSERT_EQ(p.edges.size(), s.edges.size());
  for (size_t e = 0; e < s.edges.size(); ++e) {
    EXPECT_EQ(p.edges[e].voxel, s.edges[e].voxel);
    EXPECT_EQ(p.edges[e].loop.element, s.edges[e].loop.element);
    EXPECT_EQ(p.edges[e].holonomyAngle, s.edges[e].holonomyAngle);
  }
  // Two of the three axes in place is refused (not read as flat).
  arrays.axis[1] = nullptr;
  EXPECT_THROW(mf::extractSingularitiesInPlace(g, R, {}, arrays), mf::InputError);
}

TEST(Singularities, SmallHolonomyIsAbsorbed)
{
  // Curved transports: T_x = I, T_y = R_z(-eps), T_z = R_y(eps) (constant W of the conformal
  // metric A = e^{c x} I with eps = c h). yz-loops have holonomy H = T_z^T T_y^T T_z T_y != I,
  // the others none. The field follows the transports along a path (P = T_z^(k-4) T_y^(j-4))
  // times the singular line along x, R = P R_x(atan2(z, y)/4): the 4 yz-loops around the x
  // axis must still come out as valence 3, nothing else singular.
  mf::VoxelGrid g;
  g.dims = {4, 8, 8};
  g.origin = Eigen::Vector3d(0, -3.5, -3.5);
  for (double eps : {0.1, 0.3}) {
    const Eigen::Quaterniond Ty = axisAngle(-eps, Eigen::Vector3d(0, 0, 1));
    const Eigen::Quaterniond Tz = axisAngle(eps, Eigen::Vector3d(0, 1, 0));
    const auto power = [](const Eigen::Quaterniond& q, int n) {
      Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
      for (int i = 0; i < std::abs(n); ++i)
        r = r * (n > 0 ? q : q.conjugate());
      return r;
    };
    std::vector<Eigen::Quaterniond> R(g.voxelCount()), T(3 * g.voxelCount());
    for (int k = 0; k < 8; ++k)
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 4; ++i) {
          const int v = g.index(i, j, k);
          const Eigen::Vector3d p = g.centre(i, j, k);
          R[v] = power(Tz, k - 4) * power(Ty, j - 4) *
                 axisAngle(std::atan2(p.z(), p.y()) / 4, Eigen::Vector3d(1, 0, 0));
          T[3 * v + 0] = Eigen::Quaterniond::Identity();
          T[3 * v + 1] = Ty;
          T[3 * v + 2] = Tz;
        }
    const mf::SingularityGraph s = mf::extractSingularities(g, R, {}, T);
    expectSameAsInPlace(g, R, T, s);
    const double expected = Eigen::AngleAxisd(Tz.conjugate() * Ty.conjugate() * Tz * Ty).angle();
    EXPECT_GT(expected, 0.9 * eps * eps);
    EXPECT_NEAR(s.maxHolonomyAngle, expected, 1e-12);
    ASSERT_EQ(s.edges.size(), 4u) << "eps " << eps;
    for (const auto& e : s.edges) {
      EXPECT_EQ(e.axis, 0);
      EXPECT_EQ(e.loop.type, SingularityType::Valence3);
      EXPECT_NEAR(e.holonomyAngle, expected, 1e-12);
    }
    const mf::SingularGraph graph = curvesOf(s, g, R);
    ASSERT_EQ(graph.curves.size(), 1u);
    EXPECT_NEAR(graph.curves[0].rawLength, 4, 1e-15);
    EXPECT_LT(s.maxResidualAngle, kPi / 4);
  }
}

// ---- bad input -------------------------------------------------------------------------------
TEST(Singularities, BadInput)
{
  const mf::VoxelGrid g = zGrid();
  const std::vector<Eigen::Quaterniond> R(g.voxelCount(), Eigen::Quaterniond::Identity());
  EXPECT_THROW(mf::extractSingularities(g, std::vector<Eigen::Quaterniond>(5), {}, {}),
               mf::InputError);
  EXPECT_THROW(mf::extractSingularities(g, R, std::vector<unsigned char>(3, 1), {}),
               mf::InputError);
  EXPECT_THROW(mf::extractSingularities(g, R, {}, std::vector<Eigen::Quaterniond>(7)),
               mf::InputError);
  mf::VoxelGrid bad = g;
  bad.spacing.y() = 0;
  EXPECT_THROW(mf::extractSingularities(bad, R, {}, {}), mf::InputError);
  bad = g;
  bad.origin.x() = NAN;
  EXPECT_THROW(mf::extractSingularities(bad, R, {}, {}), mf::InputError);
  bad = g;
  bad.dims[2] = 0;
  EXPECT_THROW(mf::extractSingularities(bad, {}, {}, {}), mf::InputError);
  auto Rnan = R;
  Rnan[17] = Eigen::Quaterniond(NAN, 0, 0, 1);
  try {
    mf::extractSingularities(g, Rnan, {}, {});
    ADD_FAILURE() << "no exception";
  } catch (const mf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("voxel (1, 2, 0)"), std::string::npos) << e.what();
  }
  std::vector<Eigen::Quaterniond> T(3 * R.size(), Eigen::Quaterniond::Identity());
  T[3 * 9 + 1] = Eigen::Quaterniond(0, 0, 0, 0);
  EXPECT_THROW(mf::extractSingularities(g, R, {}, T), mf::InputError);
  mf::SingularityOptions opt;
  opt.alignmentThreshold = 2;
  EXPECT_THROW(mf::extractSingularities(g, R, {}, {}, opt), mf::InputError);
  // A single voxel layer: no loops, no error.
  mf::VoxelGrid flat = g;
  flat.dims = {1, 1, 1};
  EXPECT_EQ(mf::extractSingularities(flat, {Eigen::Quaterniond::Identity()}, {}, {}).loopsTested,
            0);
}
} // namespace
