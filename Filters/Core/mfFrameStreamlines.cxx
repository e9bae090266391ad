#include "mfFrameStreamlines.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace mf {
namespace {
// The unit candidate +-F_i/|F_i| of one frame best aligned with `direction`; its cosine in `score`.
Eigen::Vector3d alignedVector(const Eigen::Matrix3d& F,
                              const Eigen::Vector3d& direction,
                              double& score)
{
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  score = -1.0;
  for (int i = 0; i < 3; ++i) {
    const double norm = F.col(i).norm();
    if (norm <= 0.0) {
      continue;
    }
    const Eigen::Vector3d v = F.col(i) / norm;
    const double c = v.dot(direction);
    if (std::abs(c) > score) {
      score = std::abs(c);
      best = c >= 0.0 ? v : Eigen::Vector3d(-v);
    }
  }
  return best;
}

class Tracer
{
public:
  explicit Tracer(const FrameGrid& frames) : Frames(frames), Grid(frames.grid) {}

  // Direction of the field at x matched to `direction`; false outside the valid voxels.
  bool sample(const Eigen::Vector3d& x,
              const Eigen::Vector3d& direction,
              Eigen::Vector3d& result) const
  {
    int base[3];
    double frac[3];
    for (int k = 0; k < 3; ++k) {
      const double u = (x[k] - Grid.origin[k]) / Grid.spacing[k];
      if (Grid.dims[k] == 1) {
        base[k] = 0;
        frac[k] = 0.0;
        continue;
      }
      if (!(u >= 0.0 && u <= Grid.dims[k] - 1)) {
        return false;
      }
      base[k] = std::min(static_cast<int>(u), Grid.dims[k] - 2);
      frac[k] = u - base[k];
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weightSum = 0.0;
    for (int c = 0; c < 8; ++c) {
      const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      const double w =
        (di ? frac[0] : 1 - frac[0]) * (dj ? frac[1] : 1 - frac[1]) * (dk ? frac[2] : 1 - frac[2]);
      if (w == 0.0) {
        continue;
      }
      const int i = std::min(base[0] + di, Grid.dims[0] - 1);
      const int j = std::min(base[1] + dj, Grid.dims[1] - 1);
      const int k = std::min(base[2] + dk, Grid.dims[2] - 1);
      const long long id = voxelIndex(Grid, i, j, k);
      if (!Frames.mask[id]) {
        // Leaving the domain: stop at the last valid voxel rather than extrapolate.
        return false;
      }
      double score;
      sum += w * alignedVector(Frames.frames[id], direction, score);
      weightSum += w;
    }
    const double norm = sum.norm();
    if (weightSum <= 0.0 || norm < 1e-3 * weightSum) {
      return false;
    }
    result = sum / norm;
    return true;
  }

  // Integrates from x along `direction`; appends the points (excluding x itself).
  void trace(Eigen::Vector3d x,
             Eigen::Vector3d direction,
             double h,
             int maxSteps,
             std::vector<Eigen::Vector3d>& out) const
  {
    for (int step = 0; step < maxSteps; ++step) {
      Eigen::Vector3d k1, k2;
      if (!sample(x, direction, k1) || !sample(x + 0.5 * h * k1, k1, k2)) {
        return;
      }
      // A turn of more than 45 degrees in one step means we reached a singular curve.
      if (k2.dot(direction) < std::cos(M_PI / 4)) {
        return;
      }
      x += h * k2;
      direction = k2;
      out.push_back(x);
    }
  }

private:
  const FrameGrid& Frames;
  const VoxelGrid& Grid;
};
} // namespace

std::vector<Eigen::Vector3d> gridSeeds(const FrameGrid& frames, int seedStride)
{
  const VoxelGrid& grid = frames.grid;
  std::vector<Eigen::Vector3d> seeds;
  for (int k = seedStride / 2; k < grid.dims[2]; k += seedStride)
    for (int j = seedStride / 2; j < grid.dims[1]; j += seedStride)
      for (int i = seedStride / 2; i < grid.dims[0]; i += seedStride)
        if (frames.mask[voxelIndex(grid, i, j, k)])
          seeds.push_back(grid.centre(i, j, k));
  return seeds;
}

std::vector<Streamline> frameStreamlines(const FrameGrid& frames,
                                         const std::vector<Eigen::Vector3d>& seeds,
                                         const StreamlineOptions& options,
                                         const std::function<bool(double)>& progress)
{
  const VoxelGrid& grid = frames.grid;
  const double h = options.stepLength * grid.spacing.minCoeff();
  Tracer tracer(frames);
  std::vector<Streamline> lines;
  std::vector<Eigen::Vector3d> forward, backward;
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    if (s % 64 == 0 && progress && !progress(static_cast<double>(s) / seeds.size())) {
      break;
    }
    // Starting direction: frame vector `direction` of the nearest node.
    int ijk[3];
    for (int k = 0; k < 3; ++k) {
      const double u = (seeds[s][k] - grid.origin[k]) / grid.spacing[k];
      ijk[k] = std::clamp(static_cast<int>(std::lround(u)), 0, grid.dims[k] - 1);
    }
    const long long id = voxelIndex(grid, ijk[0], ijk[1], ijk[2]);
    const Eigen::Vector3d start = frames.frames[id].col(options.direction);
    if (!frames.mask[id] || start.norm() <= 0.0) {
      continue;
    }
    const Eigen::Vector3d d = start.normalized();
    forward.clear();
    backward.clear();
    tracer.trace(seeds[s], d, h, options.maxSteps, forward);
    tracer.trace(seeds[s], -d, h, options.maxSteps, backward);
    if (forward.empty() && backward.empty()) {
      continue;
    }
    Streamline line;
    line.points.assign(backward.rbegin(), backward.rend());
    line.points.push_back(seeds[s]);
    line.points.insert(line.points.end(), forward.begin(), forward.end());
    line.seed = static_cast<long long>(s);
    line.length = h * static_cast<double>(line.points.size() - 1);
    lines.push_back(std::move(line));
  }
  return lines;
}
} // namespace mf
