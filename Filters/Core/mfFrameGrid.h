#ifndef mfFrameGrid_h
#define mfFrameGrid_h
// A frame field sampled on a voxel lattice, as the visualisations read it: one frame F per node
// (its columns are the three frame vectors, F = A^-1 R for the optimiser's output) and a mask of
// the nodes that hold a valid frame. The lattice is a VoxelGrid (node (i, j, k) at its centre()).
#include "mfVoxelGrid.h"

#include <Eigen/Core>

#include <vector>

namespace mf {
struct FrameGrid
{
  VoxelGrid grid;
  std::vector<Eigen::Matrix3d> frames; ///< F per node, index grid.index(i, j, k)
  std::vector<unsigned char> mask;     ///< 1 where the node holds a valid frame
};
} // namespace mf

#endif
