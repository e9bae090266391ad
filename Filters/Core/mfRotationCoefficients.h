#ifndef mfRotationCoefficients_h
#define mfRotationCoefficients_h
// Rotation coefficients (MATH.md section 5): for every voxel q of a regular grid and each axis,
// R_qp, the parallel transport of frames from the voxel centre q to the centre p of its +x / +y /
// +z neighbour, so that parallel frames satisfy R(p) = R_qp R(q). Each transport is the exact
// segment walk through the tet mesh integrated piece by piece (mfTransport.h).
//
// A pair is valid when the neighbour exists, both centres lie in the closed domain and the whole
// segment between them does; an invalid pair stores the identity (the transport through the void
// of a non-convex domain is undefined and is not invented).
//
// Every voxel's results depend only on the voxel, so they are bit-identical whatever the thread
// count or the scheduling; the counters are integer sums (and a maximum).
#include "mfConnection.h"
#include "mfParallel.h"
#include "mfTetMesh.h"
#include "mfTransport.h"
#include "mfVoxelGrid.h"
#include "mfVoxelLayout.h" // voxelGridOverBox, layVoxelGrid: the grids this is computed on

#include <array>
#include <functional>
#include <vector>

namespace mf {

/// The box (xmin, xmax, ymin, ymax, zmin, zmax) of the mesh's points.
std::array<double, 6> meshBounds(const TetMesh& mesh);

struct RotationCoefficientOptions
{
  /// Subdivision tolerance of the transport (mfTransport.h); finite and > 0.
  double epsilon = kDefaultTransportEpsilon;
  /// Cap on the subdivision depth of one straight piece; in [1, 40].
  int maximumSubdivisionDepth = kDefaultTransportMaxDepth;
  /// Threads: the hook if set, else threadParallelFor(threads).
  ParallelFor parallelFor;
  int threads = 0;
  /// Called on the calling thread between batches of voxels with the fraction done in [0, 1];
  /// returning false stops the computation (RotationCoefficients::aborted).
  std::function<bool(double)> progress;

  /// Throws mf::InputError naming the first invalid option.
  void validate() const;
};

/// What a computation counts, besides the arrays.
struct RotationCoefficientCounts
{
  /// Neighbour pairs inside the grid that are not valid.
  long long invalidPairs = 0;
  /// Summed over all transports.
  TransportStats statistics;
  long long tetsVisited = 0;
  /// True when the progress callback asked to stop: the arrays are then incomplete.
  bool aborted = false;
};

/// Where the arrays are written, each sized for the grid's voxels; per voxel v = i + nx (j + ny k):
struct RotationCoefficientArrays
{
  /// rotations[a][4 v .. 4 v + 3]: R_qp to the neighbour along axis a as a unit quaternion
  /// (w, x, y, z), w >= 0 (quaternionFromRotation); (1, 0, 0, 0) where the pair is not valid.
  std::array<double*, 3> rotations{{nullptr, nullptr, nullptr}};
  /// pairValid[3 v + a]: 1 where the pair along axis a is valid.
  unsigned char* pairValid = nullptr;
  /// 1 where the voxel centre lies in the closed domain (exact location, tie rule of mfTetMesh.h).
  unsigned char* mask = nullptr;
  /// metricSqrt[9 v .. 9 v + 8]: A at the centre as the scheme sees it (Connection::metricSqrt),
  /// row-major; zero outside the domain.
  double* metricSqrt = nullptr;
};

/// The arrays of RotationCoefficientArrays in vectors, and the counts.
struct RotationCoefficients : RotationCoefficientCounts
{
  std::array<std::vector<double>, 3> rotations;
  std::vector<unsigned char> pairValid;
  std::vector<unsigned char> mask;
  std::vector<double> metricSqrt;
};

/// Throws InputError unless the options are valid and the grid has at least one voxel and a
/// finite spacing > 0 on every axis. Both computeRotationCoefficients check this first.
void validateRotationCoefficientInput(const VoxelGrid& grid,
                                      const RotationCoefficientOptions& options);

/// The rotation coefficients of `grid` under `connection` (built on `mesh`), written into
/// `arrays` (for callers that own the memory, such as the VTK filter: no copy). Throws
/// InputError as validateRotationCoefficientInput; an exception thrown by a transport is rethrown
/// after the running blocks have finished.
RotationCoefficientCounts computeRotationCoefficients(const TetMesh& mesh,
                                                      const Connection& connection,
                                                      const VoxelGrid& grid,
                                                      const RotationCoefficientOptions& options,
                                                      const RotationCoefficientArrays& arrays);

/// The same into vectors it allocates (after the checks).
RotationCoefficients computeRotationCoefficients(
  const TetMesh& mesh,
  const Connection& connection,
  const VoxelGrid& grid,
  const RotationCoefficientOptions& options = RotationCoefficientOptions());
} // namespace mf

#endif
