#include "mfLaplacianSpectrum.h"

#include "mfRandom.h"

#include <algorithm>
#include <cmath>

namespace mf {
double smallestLaplacianEigenvalue(const VoxelGrid& g,
                                   const std::vector<unsigned char>& mask,
                                   const std::vector<std::uint8_t>& links,
                                   const std::array<double, 3>& weight,
                                   const std::vector<double>& degree)
{
  const long long n = g.voxelCount();
  std::vector<int> component(static_cast<std::size_t>(n), -1);
  int components = 0;
  std::vector<long long> stack;
  for (long long s = 0; s < n; ++s) {
    if (!mask[s] || component[s] >= 0)
      continue;
    component[s] = components;
    stack.assign(1, s);
    while (!stack.empty()) {
      const long long v = stack.back();
      stack.pop_back();
      const std::uint8_t l = links[v];
      for (int a = 0; a < 3; ++a) {
        const long long s2 = voxelStride(g, a);
        if (plusLink(l, a) && component[v + s2] < 0) {
          component[v + s2] = components;
          stack.push_back(v + s2);
        }
        if (minusLink(l, a) && component[v - s2] < 0) {
          component[v - s2] = components;
          stack.push_back(v - s2);
        }
      }
    }
    ++components;
  }
  auto apply = [&](const std::vector<double>& x, std::vector<double>& y) {
    for (long long v = 0; v < n; ++v) {
      if (component[v] < 0) {
        y[v] = 0;
        continue;
      }
      double s = degree[v] * x[v];
      const std::uint8_t l = links[v];
      for (int a = 0; a < 3; ++a) {
        if (plusLink(l, a))
          s -= weight[a] * x[v + voxelStride(g, a)];
        if (minusLink(l, a))
          s -= weight[a] * x[v - voxelStride(g, a)];
      }
      y[v] = s;
    }
  };
  auto deflate = [&](std::vector<double>& x) {
    std::vector<double> sum(static_cast<std::size_t>(components), 0.0);
    std::vector<long long> count(static_cast<std::size_t>(components), 0);
    for (long long v = 0; v < n; ++v) {
      if (component[v] >= 0) {
        sum[component[v]] += x[v];
        ++count[component[v]];
      }
    }
    for (long long v = 0; v < n; ++v) {
      if (component[v] >= 0)
        x[v] -= sum[component[v]] / static_cast<double>(count[component[v]]);
      else
        x[v] = 0;
    }
  };
  auto dot = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (long long v = 0; v < n; ++v)
      s += a[v] * b[v];
    return s;
  };
  std::vector<double> x(static_cast<std::size_t>(n)), y(x.size()), r(x.size()), p(x.size()),
    q(x.size());
  SplitMix rng(12345);
  for (auto& e : x)
    e = rng.uniform() - 0.5;
  deflate(x);
  double nx = std::sqrt(dot(x, x));
  if (!(nx > 0))
    return 1.0; // no non-constant vector (every component a single voxel): no diffusion scale
  for (auto& e : x)
    e /= nx;
  double lambda = 0;
  for (int outer = 0; outer < 60; ++outer) {
    // CG for L y = x on the deflated space (L is SPD there).
    std::fill(y.begin(), y.end(), 0.0);
    r = x;
    p = r;
    double rr = dot(r, r);
    const double rr0 = rr;
    for (int it = 0; it < 4000 && rr > 1e-24 * rr0; ++it) {
      apply(p, q);
      const double alpha = rr / dot(p, q);
      for (long long v = 0; v < n; ++v) {
        y[v] += alpha * p[v];
        r[v] -= alpha * q[v];
      }
      const double rrn = dot(r, r);
      for (long long v = 0; v < n; ++v)
        p[v] = r[v] + (rrn / rr) * p[v];
      rr = rrn;
    }
    deflate(y);
    const double ny = std::sqrt(dot(y, y));
    if (!(ny > 0))
      break;
    for (long long v = 0; v < n; ++v)
      x[v] = y[v] / ny;
    apply(x, q);
    const double next = dot(x, q);
    if (outer > 2 && std::abs(next - lambda) <= 1e-9 * next) {
      lambda = next;
      break;
    }
    lambda = next;
  }
  return lambda > 0 ? lambda : 1.0;
}
} // namespace mf
