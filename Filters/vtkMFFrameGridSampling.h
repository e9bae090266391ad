#ifndef vtkMFFrameGridSampling_h
#define vtkMFFrameGridSampling_h
// Internal (not wrapped): the frames of a frames image as the kernel's mf::FrameGrid, whether the
// frames live on the image's points or on its cells (the lattice is then the cell centres).
#include "mfFrameGrid.h"

class vtkAlgorithm;
class vtkDataArray;
class vtkImageData;
class vtkInformationVector;

namespace mfvtk {
/// Reads the frame array (9 components; point or cell association decides whether the lattice is
/// the image's points or its cell centres) and the optional `Mask` of the same association.
/// Non-finite frames are masked out. Throws mf::InputError on a missing or malformed array, a
/// Mask whose size differs from the frame array's, or a spacing that is not positive and finite.
/// Node positions include the image's extent offset (origin + extent start * spacing).
mf::FrameGrid toFrameGrid(vtkImageData* image, vtkDataArray* frames, bool cellAssociation);

/// The frames of a visualisation filter: toFrameGrid of the image on input port 0 with the frame
/// array and association its GetInputArrayToProcess(0, ...) returned. On bad input the error is
/// reported by `filter` and false returned (RequestData then returns 0).
bool frameGridFromInput(vtkAlgorithm* filter,
                        vtkInformationVector** inputVector,
                        vtkDataArray* frames,
                        int association,
                        mf::FrameGrid& grid);
} // namespace mfvtk

#endif
