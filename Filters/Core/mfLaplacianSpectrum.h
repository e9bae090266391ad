#ifndef mfLaplacianSpectrum_h
#define mfLaplacianSpectrum_h
// The diffusion scale of a voxel grid: the smallest nonzero eigenvalue lambda_1 of its weighted
// scalar graph Laplacian, which sets the first MBO step of the coarsest level (Palmer et al.'s
// tau = tauMult / lambda_1; mfFrameOptimizer.h).
#include "mfVoxelGrid.h"

#include <array>
#include <cstdint>
#include <vector>

namespace mf {
/// lambda_1 of (L x)_v = degree_v x_v - sum over the links of v of weight_a x_u (links: the
/// neighbour bits of mfVoxelGrid.h; degree_v = the sum of the weights of v's links), by inverse
/// iteration with CG, deflating the constant of every connected component of the inside voxels
/// (the null space). 1 when there is no non-constant vector (every component a single voxel).
/// Deterministic (a fixed seed for the start vector, sequential sums).
double smallestLaplacianEigenvalue(const VoxelGrid& grid,
                                   const std::vector<unsigned char>& mask,
                                   const std::vector<std::uint8_t>& links,
                                   const std::array<double, 3>& weight,
                                   const std::vector<double>& degree);
} // namespace mf

#endif
