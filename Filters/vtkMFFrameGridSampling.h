#ifndef vtkMFFrameGridSampling_h
#define vtkMFFrameGridSampling_h
// Internal (not wrapped): the voxel-centre lattice of a frames image, whether the frames live on
// the image's points or on its cells, with the frame and mask of each lattice node.
#include "vtkType.h"

#include <Eigen/Core>

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkImageData;
class vtkInformationVector;

namespace mfvtk {
struct FrameGrid
{
  int dims[3] = {0, 0, 0};
  double origin[3] = {0, 0, 0}; ///< position of lattice node (0, 0, 0)
  double spacing[3] = {1, 1, 1};
  std::vector<Eigen::Matrix3d> frames; ///< F per node (columns = frame vectors)
  std::vector<unsigned char> mask;     ///< 1 where the node holds a valid frame

  vtkIdType index(int i, int j, int k) const
  {
    return i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k);
  }
  Eigen::Vector3d position(int i, int j, int k) const
  {
    return Eigen::Vector3d(
      origin[0] + i * spacing[0], origin[1] + j * spacing[1], origin[2] + k * spacing[2]);
  }
};

/// Reads the frame array (9 components; point or cell association decides whether the lattice is
/// the image's points or its cell centres) and the optional `Mask` of the same association.
/// Non-finite frames are masked out. Throws mf::InputError on a missing or malformed array, a
/// Mask whose size differs from the frame array's, or a spacing that is not positive and finite.
/// Node positions include the image's extent offset (origin + extent start * spacing).
FrameGrid toFrameGrid(vtkImageData* image, vtkDataArray* frames, bool cellAssociation);

/// The frames of a visualisation filter: toFrameGrid of the image on input port 0 with the frame
/// array and association its GetInputArrayToProcess(0, ...) returned. On bad input the error is
/// reported by `filter` and false returned (RequestData then returns 0).
bool frameGridFromInput(vtkAlgorithm* filter,
                        vtkInformationVector** inputVector,
                        vtkDataArray* frames,
                        int association,
                        FrameGrid& grid);
} // namespace mfvtk

#endif
