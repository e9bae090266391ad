#include "vtkMFRotationCoefficients.h"

#include "vtkMFArrays.h"
#include "vtkMFProgress.h"
#include "vtkMFTetMeshConversion.h"
#include "vtkMFThreads.h"
#include "vtkMFVoxelLayout.h"

#include "mfCellMetric.h"
#include "mfConnection.h"
#include "mfError.h"
#include "mfRotationCoefficients.h"
#include "mfTetMesh.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMFRotationCoefficients);

namespace {
const char* const kRotationNames[3] = {"RotationXPlus", "RotationYPlus", "RotationZPlus"};

static_assert(vtkMFRotationCoefficients::THESIS == static_cast<int>(mf::ConnectionScheme::Thesis) &&
                vtkMFRotationCoefficients::RECOVERED ==
                  static_cast<int>(mf::ConnectionScheme::Recovered) &&
                vtkMFRotationCoefficients::CENTROID ==
                  static_cast<int>(mf::ConnectionScheme::Centroid) &&
                vtkMFRotationCoefficients::PIECEWISE_CONSTANT ==
                  static_cast<int>(mf::ConnectionScheme::PiecewiseConstant),
              "vtkMFRotationCoefficients::SchemeType follows mf::ConnectionScheme");
static_assert(vtkMFRotationCoefficients::CELL_METRIC_MEAN ==
                  static_cast<int>(mf::CellMetric::VertexMean) &&
                vtkMFRotationCoefficients::CELL_METRIC_EDGE_LENGTHS ==
                  static_cast<int>(mf::CellMetric::EdgeLengths),
              "vtkMFRotationCoefficients::CellMetricType follows mf::CellMetric");

/// Adds a point array of `components` per voxel to the image; returns its memory.
template<class ArrayT>
typename ArrayT::ValueType* addPointArray(vtkImageData* image, const char* name, int components)
{
  vtkNew<ArrayT> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(image->GetNumberOfPoints());
  image->GetPointData()->AddArray(array);
  return array->GetPointer(0);
}

/// The image of the grid with its point arrays allocated: the kernel writes into them directly.
mf::RotationCoefficientArrays allocateOutput(const mf::VoxelGrid& grid, vtkImageData* output)
{
  output->SetExtent(0, grid.dims[0] - 1, 0, grid.dims[1] - 1, 0, grid.dims[2] - 1);
  output->SetOrigin(grid.origin.data());
  output->SetSpacing(grid.spacing.data());
  mf::RotationCoefficientArrays arrays;
  for (int a = 0; a < 3; ++a) {
    arrays.rotations[a] = addPointArray<vtkDoubleArray>(output, kRotationNames[a], 4);
  }
  arrays.pairValid = addPointArray<vtkUnsignedCharArray>(output, "PairValid", 3);
  arrays.mask = addPointArray<vtkUnsignedCharArray>(output, "Mask", 1);
  arrays.metricSqrt = addPointArray<vtkDoubleArray>(output, "MetricSqrt", 9);
  output->GetPointData()->SetActiveScalars("Mask");
  return arrays;
}

/// The kernel's options from the filter's properties; progress and abort go through the filter.
mf::RotationCoefficientOptions kernelOptions(vtkMFRotationCoefficients* self)
{
  mf::RotationCoefficientOptions options;
  options.epsilon = self->GetEpsilon();
  options.maximumSubdivisionDepth = self->GetMaximumSubdivisionDepth();
  options.parallelFor = vtkMFSMPParallelFor(self->GetUseAllCores(), self->GetThreadNumber());
  options.progress = mfvtk::kernelProgress(self, 0.02, 1.0, mfvtk::OnAbort::DiscardOutput);
  return options;
}

/// grid = lay(); false (with an error) if it throws mf::InputError or the grid has more than
/// MaximumNumberOfVoxels voxels.
bool layGrid(vtkMFRotationCoefficients* self,
             const std::function<mf::VoxelGrid()>& lay,
             mf::VoxelGrid& grid)
{
  try {
    grid = lay();
  } catch (const mf::InputError& e) {
    vtkErrorWithObjectMacro(self, << e.what());
    return false;
  }
  const std::array<int, 3>& d = grid.dims;
  const double voxels = static_cast<double>(d[0]) * d[1] * d[2];
  if (voxels > static_cast<double>(self->GetMaximumNumberOfVoxels())) {
    vtkErrorWithObjectMacro(self,
                            "The grid " << d[0] << " x " << d[1] << " x " << d[2] << " has "
                                        << voxels << " voxels, more than MaximumNumberOfVoxels = "
                                        << self->GetMaximumNumberOfVoxels()
                                        << " (about 170 bytes each); refusing before allocating.");
    return false;
  }
  return true;
}

/// The field data: the voxel box, the parameters, the counts.
void addFieldData(vtkMFRotationCoefficients* self,
                  const mf::VoxelGrid& grid,
                  const mf::RotationCoefficientCounts& result,
                  vtkImageData* output)
{
  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkDoubleArray> boundsArray;
  boundsArray->SetName("VoxelBounds");
  boundsArray->SetNumberOfTuples(6);
  const Eigen::Vector3d lo = grid.corner(0, 0, 0);
  const Eigen::Vector3d hi = grid.corner(grid.dims[0], grid.dims[1], grid.dims[2]);
  for (int a = 0; a < 3; ++a) {
    boundsArray->SetValue(2 * a, lo[a]);
    boundsArray->SetValue(2 * a + 1, hi[a]);
  }
  fd->AddArray(boundsArray);
  const mf::VoxelLayout layout = mfvtk::voxelLayoutOf(self);
  const bool fromDepth = layout.dimensions[0] == 0 && layout.voxelSize == 0;
  mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), "Depth", fromDepth ? self->GetDepth() : -1);
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "Epsilon", self->GetEpsilon());
  mfvtk::addConnectionScheme(fd, self->GetScheme());
  const std::pair<const char*, long long> counts[] = {
    {"InvalidPairs", result.invalidPairs},
    {"SubdivisionCapHits", result.statistics.depthCapHits},
    {"WEvaluations", result.statistics.evaluations},
    {"TetsVisited", result.tetsVisited}};
  for (const auto& c : counts) {
    mfvtk::addFieldValue(fd, vtkNew<vtkIdTypeArray>(), c.first, static_cast<double>(c.second));
  }
}
} // namespace

vtkMFRotationCoefficients::vtkMFRotationCoefficients()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MetricSqrt");
  this->Scheme = static_cast<int>(mf::kDefaultConnectionScheme);
}

void vtkMFRotationCoefficients::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Depth: " << this->Depth << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "StretchedVoxels: " << this->StretchedVoxels << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "UseCustomBounds: " << this->UseCustomBounds << "\n";
  os << indent << "Bounds: " << this->Bounds[0] << " " << this->Bounds[1] << " " << this->Bounds[2]
     << " " << this->Bounds[3] << " " << this->Bounds[4] << " " << this->Bounds[5] << "\n";
  os << indent << "Epsilon: " << this->Epsilon << "\n";
  os << indent << "MaximumSubdivisionDepth: " << this->MaximumSubdivisionDepth << "\n";
  os << indent
     << "Scheme: " << mf::connectionSchemeName(static_cast<mf::ConnectionScheme>(this->Scheme))
     << "\n";
  os << indent
     << "CellMetric: " << mf::cellMetricName(static_cast<mf::CellMetric>(this->CellMetric)) << "\n";
  os << indent << "MaximumNumberOfVoxels: " << this->MaximumNumberOfVoxels << "\n";
  os << indent << "UseAllCores: " << this->UseAllCores << "\n";
  os << indent << "ThreadNumber: " << this->ThreadNumber << "\n";
}

int vtkMFRotationCoefficients::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkMFRotationCoefficients::RequestInformation(vtkInformation*,
                                                  vtkInformationVector** inputVector,
                                                  vtkInformationVector* outputVector)
{
  // With cubic voxels the extent depends on the mesh's bounding box (the input is brought up to
  // date for it); otherwise only on the parameters, and origin and spacing follow the mesh's box
  // in RequestData unless custom bounds are given.
  if (!this->ValidateParameters()) {
    return 0;
  }
  mf::VoxelGrid grid;
  if (!layGrid(
        this,
        [&] {
          return mfvtk::informationGrid(this,
                                        inputVector,
                                        mfvtk::voxelLayoutOf(this),
                                        this->UseCustomBounds ? this->Bounds : nullptr);
        },
        grid)) {
    return 0;
  }
  mfvtk::setGridInformation(outputVector->GetInformationObject(0), grid);
  return 1;
}

bool vtkMFRotationCoefficients::ValidateParameters()
{
  try {
    mfvtk::voxelLayoutOf(this).validate();
    kernelOptions(this).validate();
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return false;
  }
  if (this->UseCustomBounds) {
    for (int a = 0; a < 3; ++a) {
      const double lo = this->Bounds[2 * a], hi = this->Bounds[2 * a + 1];
      if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
        vtkErrorMacro("Bounds must satisfy min < max on every axis; axis " << a << " has [" << lo
                                                                           << ", " << hi << "].");
        return false;
      }
    }
  }
  try {
    mfvtk::cellMetricOf(this->CellMetric);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return false;
  }
  return true;
}

int vtkMFRotationCoefficients::RequestData(vtkInformation*,
                                           vtkInformationVector** inputVector,
                                           vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  if (!this->ValidateParameters()) { // before anything large is allocated
    return 0;
  }

  mf::TetMesh mesh;
  std::unique_ptr<mf::Connection> connection;
  int cellMetricFallbacks = 0;
  try {
    mesh = mfvtk::toTetMesh(input);
    int association = -1;
    vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
    connection = mfvtk::meshConnection(this->GetInputArrayInformation(0),
                                       array,
                                       association,
                                       input,
                                       mesh,
                                       static_cast<mf::ConnectionScheme>(this->Scheme),
                                       static_cast<mf::CellMetric>(this->CellMetric),
                                       &cellMetricFallbacks);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  this->UpdateProgress(0.02);

  std::array<double, 6> box;
  if (this->UseCustomBounds) {
    std::copy(this->Bounds, this->Bounds + 6, box.begin());
  } else {
    box = mf::meshBounds(mesh);
  }
  mf::VoxelGrid grid;
  if (!layGrid(
        this, [&] { return mf::layVoxelGrid(box, mfvtk::voxelLayoutOf(this)); }, grid)) {
    return 0;
  }
  // Announced in RequestInformation from the same box; set again in case the input changed since.
  mfvtk::setGridInformation(outputVector->GetInformationObject(0), grid);
  const mf::RotationCoefficientArrays arrays = allocateOutput(grid, output);
  mf::RotationCoefficientCounts result;
  try {
    result = mf::computeRotationCoefficients(mesh, *connection, grid, kernelOptions(this), arrays);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< "rotation coefficients failed: " << e.what());
    output->Initialize();
    return 0;
  }
  if (result.aborted) { // no partial result
    output->Initialize();
    return 1;
  }
  if (result.statistics.depthCapHits > 0) {
    vtkWarningMacro(<< result.statistics.depthCapHits
                    << " transport sub-steps reached the subdivision cap "
                    << this->MaximumSubdivisionDepth << " without meeting Epsilon = "
                    << this->Epsilon << " (W is rough at this scale, or Epsilon is too small).");
  }
  addFieldData(this, grid, result, output);
  if (this->Scheme == PIECEWISE_CONSTANT) {
    const bool given = input->GetCellData()->GetArray("MetricSqrt") != nullptr;
    vtkNew<vtkStringArray> rule;
    rule->SetName("CellMetric");
    rule->InsertNextValue(
      given ? "cell-array" : mf::cellMetricName(static_cast<mf::CellMetric>(this->CellMetric)));
    output->GetFieldData()->AddArray(rule);
    mfvtk::addFieldValue(
      output->GetFieldData(), vtkNew<vtkIntArray>(), "CellMetricFallbacks", cellMetricFallbacks);
    if (cellMetricFallbacks > 0) {
      vtkWarningMacro(<< cellMetricFallbacks << " of " << mesh.numberOfTets()
                      << " tets have edge lengths that fit no metric (a coarse tet in a strongly "
                         "varying metric); they keep the mean of their vertex values.");
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}
