// The voxel grid of a filter whose input is a tet mesh (vtkMFRotationCoefficients, and
// vtkMFFrameField with a mesh input): the pipeline information it announces before RequestData.
// With cubic voxels (mfVoxelLayout.h) the voxel counts depend on the mesh's bounding box, so the
// mesh must be known when the extent is announced.
#ifndef vtkMFVoxelLayout_h
#define vtkMFVoxelLayout_h

#include "mfVoxelLayout.h"

#include <array>

class vtkAlgorithm;
class vtkInformation;
class vtkInformationVector;
class vtkMFFrameField;
class vtkMFRotationCoefficients;

namespace mfvtk {
/// The layout a filter's properties ask for (Depth, VoxelSize, StretchedVoxels, and Dimensions
/// for vtkMFRotationCoefficients).
mf::VoxelLayout voxelLayoutOf(vtkMFRotationCoefficients* filter);
mf::VoxelLayout voxelLayoutOf(vtkMFFrameField* filter);

/// The bounding box of the data set on input port 0, in RequestInformation: the input is brought
/// up to date first (before RequestData its data is not there yet, or is that of an earlier
/// update). False when it has no points (RequestData then reports what is wrong with it).
bool inputBoundsForInformation(vtkAlgorithm* self,
                               vtkInformationVector** inputVector,
                               std::array<double, 6>& box);

/// The grid `layout` lays over the input in RequestInformation: over `customBounds` if not null,
/// else over the input's bounding box when the counts depend on it, else (counts known, origin and
/// spacing only in RequestData) over the unit cube. Throws mf::InputError as mf::layVoxelGrid.
mf::VoxelGrid informationGrid(vtkAlgorithm* self,
                              vtkInformationVector** inputVector,
                              const mf::VoxelLayout& layout,
                              const double* customBounds);

/// WHOLE_EXTENT, ORIGIN and SPACING of `grid` (voxel centres as image points).
void setGridInformation(vtkInformation* outInfo, const mf::VoxelGrid& grid);
} // namespace mfvtk

#endif
