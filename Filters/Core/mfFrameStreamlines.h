#ifndef mfFrameStreamlines_h
#define mfFrameStreamlines_h
// Streamlines of one direction of a frame field. A frame field has no global "first vector": at
// each node the three frame vectors (and their negatives) are interchangeable. A streamline
// therefore follows, at every step, the frame vector (of the 6 candidates +-F_i/|F_i|) best
// aligned with its current direction, interpolated trilinearly from the 8 surrounding nodes after
// each node's candidate has been matched to that direction. The seed's starting direction is frame
// vector `direction` (0, 1, 2) of its nearest node. Integration is second-order Runge-Kutta
// (midpoint), forward and backward from each seed, and stops on leaving the valid (masked-in)
// nodes, after maxSteps, or at a turn of more than 45 degrees in one step (a singular curve).
#include "mfFrameGrid.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace mf {
struct StreamlineOptions
{
  int direction = 0;        ///< frame vector the seeds start along
  double stepLength = 0.25; ///< fraction of the smallest spacing
  int maxSteps = 1000;      ///< in each direction from a seed
};

struct Streamline
{
  std::vector<Eigen::Vector3d> points; ///< backward end first, through the seed, to the forward end
  long long seed = 0;                  ///< index into the seeds
  double length = 0;                   ///< step length times the number of steps
};

/// Every seedStride-th valid node along each axis, starting at seedStride / 2.
std::vector<Eigen::Vector3d> gridSeeds(const FrameGrid& frames, int seedStride);

/// The streamlines of the seeds that move at all (seeds on invalid nodes or stuck at once give
/// none). progress(fraction) is called every 64 seeds; returning false stops early (the lines
/// traced so far are returned).
std::vector<Streamline> frameStreamlines(const FrameGrid& frames,
                                         const std::vector<Eigen::Vector3d>& seeds,
                                         const StreamlineOptions& options,
                                         const std::function<bool(double)>& progress = nullptr);
} // namespace mf

#endif
