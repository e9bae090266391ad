#include "vtkMFVoxelLayout.h"

#include "vtkMFFrameField.h"
#include "vtkMFRotationCoefficients.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

namespace mfvtk {
mf::VoxelLayout voxelLayoutOf(vtkMFRotationCoefficients* filter)
{
  mf::VoxelLayout layout;
  layout.depth = filter->GetDepth();
  layout.voxelSize = filter->GetVoxelSize();
  layout.stretched = filter->GetStretchedVoxels();
  const int* d = filter->GetDimensions();
  layout.dimensions = {{d[0], d[1], d[2]}};
  return layout;
}

mf::VoxelLayout voxelLayoutOf(vtkMFFrameField* filter)
{
  mf::VoxelLayout layout;
  layout.depth = filter->GetDepth();
  layout.voxelSize = filter->GetVoxelSize();
  layout.stretched = filter->GetStretchedVoxels();
  return layout;
}

bool inputBoundsForInformation(vtkAlgorithm* self,
                               vtkInformationVector** inputVector,
                               std::array<double, 6>& box)
{
  vtkAlgorithmOutput* connection = self->GetInputConnection(0, 0);
  if (!connection || !connection->GetProducer())
    return false;
  // Cheap when the producer is up to date (a vtkTrivialProducer of SetInputData always is).
  connection->GetProducer()->Update(connection->GetIndex());
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  if (!input || input->GetNumberOfPoints() == 0)
    return false;
  input->GetBounds(box.data());
  return true;
}

mf::VoxelGrid informationGrid(vtkAlgorithm* self,
                              vtkInformationVector** inputVector,
                              const mf::VoxelLayout& layout,
                              const double* customBounds)
{
  std::array<double, 6> box{{0, 1, 0, 1, 0, 1}};
  if (customBounds)
    std::copy(customBounds, customBounds + 6, box.begin());
  else if (layout.cubic() && !inputBoundsForInformation(self, inputVector, box))
    box = {{0, 1, 0, 1, 0, 1}};
  return mf::layVoxelGrid(box, layout);
}

void setGridInformation(vtkInformation* outInfo, const mf::VoxelGrid& grid)
{
  const int extent[6] = {0, grid.dims[0] - 1, 0, grid.dims[1] - 1, 0, grid.dims[2] - 1};
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), grid.origin.data(), 3);
  outInfo->Set(vtkDataObject::SPACING(), grid.spacing.data(), 3);
}
} // namespace mfvtk
