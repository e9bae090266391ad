#include "vtkMFFrameStreamlines.h"

#include "vtkMFFrameGridSampling.h"

#include "mfFrameStreamlines.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMFFrameStreamlines);

vtkMFFrameStreamlines::vtkMFFrameStreamlines()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, "Frame");
}

void vtkMFFrameStreamlines::SetSourceConnection(vtkAlgorithmOutput* algOutput)
{
  this->SetInputConnection(1, algOutput);
}

int vtkMFFrameStreamlines::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0) {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  } else {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkMFFrameStreamlines::RequestData(vtkInformation*,
                                       vtkInformationVector** inputVector,
                                       vtkInformationVector* outputVector)
{
  vtkDataSet* seedsInput =
    this->GetNumberOfInputConnections(1) > 0 ? vtkDataSet::GetData(inputVector[1]) : nullptr;
  // The clamping setter lets NaN through (every comparison with it is false).
  if (!std::isfinite(this->StepLength)) {
    vtkErrorMacro("StepLength must be a finite number in [1e-3, 10], got " << this->StepLength
                                                                           << ".");
    return 0;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* frames = this->GetInputArrayToProcess(0, inputVector, association);
  mf::FrameGrid grid;
  if (!mfvtk::frameGridFromInput(this, inputVector, frames, association, grid))
    return 0;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  std::vector<Eigen::Vector3d> seeds;
  if (seedsInput) {
    for (vtkIdType i = 0; i < seedsInput->GetNumberOfPoints(); ++i) {
      Eigen::Vector3d x;
      seedsInput->GetPoint(i, x.data());
      if (!x.allFinite()) {
        vtkErrorMacro("seed point " << i << " has a non-finite coordinate.");
        return 0;
      }
      seeds.push_back(x);
    }
  } else {
    seeds = mf::gridSeeds(grid, this->SeedStride);
  }
  mf::StreamlineOptions options;
  options.direction = this->Direction;
  options.stepLength = this->StepLength;
  options.maxSteps = this->MaximumNumberOfSteps;
  const std::vector<mf::Streamline> streamlines =
    mf::frameStreamlines(grid, seeds, options, [this](double p) {
      this->UpdateProgress(p);
      return !this->GetAbortExecute();
    });

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> seedIds;
  seedIds->SetName("SeedId");
  vtkNew<vtkDoubleArray> lengths;
  lengths->SetName("Length");
  for (const mf::Streamline& line : streamlines) {
    lines->InsertNextCell(static_cast<vtkIdType>(line.points.size()));
    for (const Eigen::Vector3d& x : line.points)
      lines->InsertCellPoint(points->InsertNextPoint(x.data()));
    seedIds->InsertNextValue(static_cast<vtkIdType>(line.seed));
    lengths->InsertNextValue(line.length);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(seedIds);
  output->GetCellData()->AddArray(lengths);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFFrameStreamlines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Direction: " << this->Direction << "\n";
  os << indent << "StepLength: " << this->StepLength << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
  os << indent << "SeedStride: " << this->SeedStride << "\n";
}
