// Tests of mfLaplacianSpectrum against the closed form of the grid Laplacian: on an n1 x n2 x n3
// box with unit weights (Neumann), lambda_1 = 2 - 2 cos(pi / max n); weights scale it per axis.
#include "mfLaplacianSpectrum.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace {
constexpr double kPi = 3.14159265358979323846;

// Every voxel inside, linked to its existing neighbours.
double boxLambda1(const std::array<int, 3>& dims, const std::array<double, 3>& weight)
{
  mf::VoxelGrid g;
  g.dims = dims;
  const long long n = g.voxelCount();
  std::vector<unsigned char> mask(n, 1);
  std::vector<std::uint8_t> links(n, 0);
  std::vector<double> degree(n, 0.0);
  for (long long v = 0; v < n; ++v) {
    const auto c = mf::voxelIjk(g, v);
    for (int a = 0; a < 3; ++a) {
      if (c[a] + 1 < dims[a]) {
        links[v] |= std::uint8_t(1u << a);
        links[v + mf::voxelStride(g, a)] |= std::uint8_t(1u << (3 + a));
        degree[v] += weight[a];
        degree[v + mf::voxelStride(g, a)] += weight[a];
      }
    }
  }
  return mf::smallestLaplacianEigenvalue(g, mask, links, weight, degree);
}

TEST(LaplacianSpectrum, BoxMatchesTheClosedForm)
{
  EXPECT_NEAR(boxLambda1({{8, 8, 8}}, {{1, 1, 1}}), 2 - 2 * std::cos(kPi / 8), 1e-8);
  EXPECT_NEAR(boxLambda1({{12, 5, 3}}, {{1, 1, 1}}), 2 - 2 * std::cos(kPi / 12), 1e-8);
  // Weight 4 along x: lambda_1 = min(4 (2 - 2 cos(pi/12)), 2 - 2 cos(pi/5)).
  EXPECT_NEAR(boxLambda1({{12, 5, 3}}, {{4, 1, 1}}),
              std::min(4 * (2 - 2 * std::cos(kPi / 12)), 2 - 2 * std::cos(kPi / 5)),
              1e-8);
  // No non-constant vector: a single voxel.
  EXPECT_EQ(boxLambda1({{1, 1, 1}}, {{1, 1, 1}}), 1.0);
}
} // namespace
