#include "vtkMFFrameGridSampling.h"

#include "mfError.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace mfvtk {
mf::FrameGrid toFrameGrid(vtkImageData* image, vtkDataArray* frames, bool cellAssociation)
{
  if (!image) {
    throw mf::InputError("no input image");
  }
  if (!frames) {
    throw mf::InputError("the input has no frame array (expected 9 components, e.g. 'Frame')");
  }
  if (frames->GetNumberOfComponents() != 9) {
    throw mf::InputError(
      std::string("frame array '") + (frames->GetName() ? frames->GetName() : "") + "' has " +
      std::to_string(frames->GetNumberOfComponents()) + " components; 9 expected");
  }
  mf::FrameGrid result;
  mf::VoxelGrid& grid = result.grid;
  int imageDims[3];
  image->GetDimensions(imageDims);
  image->GetSpacing(grid.spacing.data());
  image->GetOrigin(grid.origin.data());
  // The origin is the position of index (0, 0, 0), which need not be the first point: a sub-extent
  // (vtkExtractVOI, a streamed piece) starts at extent[0], extent[2], extent[4].
  const int* extent = image->GetExtent();
  for (int k = 0; k < 3; ++k) {
    // Glyph sizes and streamline steps are multiples of the spacing; a zero, negative or NaN
    // spacing would give empty, inside-out or NaN geometry without any error.
    if (!(grid.spacing[k] > 0.0 && std::isfinite(grid.spacing[k])) ||
        !std::isfinite(grid.origin[k])) {
      throw mf::InputError("the image spacing (" + std::to_string(grid.spacing[0]) + ", " +
                           std::to_string(grid.spacing[1]) + ", " +
                           std::to_string(grid.spacing[2]) +
                           ") must be positive and finite, and its origin finite");
    }
    grid.origin[k] += extent[2 * k] * grid.spacing[k];
    grid.dims[k] = cellAssociation ? std::max(imageDims[k] - 1, 1) : imageDims[k];
    if (cellAssociation && imageDims[k] > 1) {
      grid.origin[k] += 0.5 * grid.spacing[k];
    }
  }
  const vtkIdType n = static_cast<vtkIdType>(grid.dims[0]) * grid.dims[1] * grid.dims[2];
  if (frames->GetNumberOfTuples() != n) {
    throw mf::InputError("frame array has " + std::to_string(frames->GetNumberOfTuples()) +
                         " tuples; the image has " + std::to_string(n) +
                         (cellAssociation ? " cells" : " points"));
  }
  vtkDataArray* mask = cellAssociation ? image->GetCellData()->GetArray("Mask")
                                       : image->GetPointData()->GetArray("Mask");
  // A mask that does not fit would silently show masked-out voxels; refuse it instead.
  if (mask && mask->GetNumberOfTuples() != n) {
    throw mf::InputError("array 'Mask' has " + std::to_string(mask->GetNumberOfTuples()) +
                         " tuples; the frame array has " + std::to_string(n));
  }
  result.frames.resize(static_cast<std::size_t>(n));
  result.mask.assign(static_cast<std::size_t>(n), 1);
  double tuple[9];
  for (vtkIdType i = 0; i < n; ++i) {
    frames->GetTuple(i, tuple);
    bool finite = true;
    for (int c = 0; c < 9; ++c) {
      finite = finite && std::isfinite(tuple[c]);
      result.frames[i](c / 3, c % 3) = tuple[c];
    }
    if (!finite || (mask && mask->GetComponent(i, 0) == 0.0)) {
      result.mask[i] = 0;
    }
  }
  return result;
}

bool frameGridFromInput(vtkAlgorithm* filter,
                        vtkInformationVector** inputVector,
                        vtkDataArray* frames,
                        int association,
                        mf::FrameGrid& grid)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  try {
    grid = toFrameGrid(input, frames, association == vtkDataObject::FIELD_ASSOCIATION_CELLS);
  } catch (const mf::InputError& e) {
    vtkErrorWithObjectMacro(filter, << e.what());
    return false;
  }
  return true;
}
} // namespace mfvtk
