#include "vtkMFFrameStreamlines.h"

#include "vtkMFFrameGridSampling.h"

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

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMFFrameStreamlines);

namespace {
// The unit candidate +-F_i/|F_i| of one frame best aligned with `direction`; its cosine in `score`.
Eigen::Vector3d alignedVector(const Eigen::Matrix3d& F,
                              const Eigen::Vector3d& direction,
                              double& score)
{
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  score = -1.0;
  for (int i = 0; i < 3; ++i) {
    const double norm = F.col(i).norm();
    if (norm <= 0.0) {
      continue;
    }
    const Eigen::Vector3d v = F.col(i) / norm;
    const double c = v.dot(direction);
    if (std::abs(c) > score) {
      score = std::abs(c);
      best = c >= 0.0 ? v : Eigen::Vector3d(-v);
    }
  }
  return best;
}

class Tracer
{
public:
  explicit Tracer(const mfvtk::FrameGrid& grid) : Grid(grid) {}

  // Direction of the field at x matched to `direction`; false outside the valid voxels.
  bool sample(const Eigen::Vector3d& x,
              const Eigen::Vector3d& direction,
              Eigen::Vector3d& result) const
  {
    int base[3];
    double frac[3];
    for (int k = 0; k < 3; ++k) {
      const double u = (x[k] - Grid.origin[k]) / Grid.spacing[k];
      if (Grid.dims[k] == 1) {
        base[k] = 0;
        frac[k] = 0.0;
        continue;
      }
      if (!(u >= 0.0 && u <= Grid.dims[k] - 1)) {
        return false;
      }
      base[k] = std::min(static_cast<int>(u), Grid.dims[k] - 2);
      frac[k] = u - base[k];
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weightSum = 0.0;
    for (int c = 0; c < 8; ++c) {
      const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      const double w =
        (di ? frac[0] : 1 - frac[0]) * (dj ? frac[1] : 1 - frac[1]) * (dk ? frac[2] : 1 - frac[2]);
      if (w == 0.0) {
        continue;
      }
      const int i = std::min(base[0] + di, Grid.dims[0] - 1);
      const int j = std::min(base[1] + dj, Grid.dims[1] - 1);
      const int k = std::min(base[2] + dk, Grid.dims[2] - 1);
      const vtkIdType id = Grid.index(i, j, k);
      if (!Grid.mask[id]) {
        // Leaving the domain: stop at the last valid voxel rather than extrapolate.
        return false;
      }
      double score;
      sum += w * alignedVector(Grid.frames[id], direction, score);
      weightSum += w;
    }
    const double norm = sum.norm();
    if (weightSum <= 0.0 || norm < 1e-3 * weightSum) {
      return false;
    }
    result = sum / norm;
    return true;
  }

  // Integrates from x along `direction`; appends the points (excluding x itself).
  void trace(Eigen::Vector3d x,
             Eigen::Vector3d direction,
             double h,
             int maxSteps,
             std::vector<Eigen::Vector3d>& out) const
  {
    for (int step = 0; step < maxSteps; ++step) {
      Eigen::Vector3d k1, k2;
      if (!sample(x, direction, k1) || !sample(x + 0.5 * h * k1, k1, k2)) {
        return;
      }
      // A turn of more than 45 degrees in one step means we reached a singular curve.
      if (k2.dot(direction) < std::cos(M_PI / 4)) {
        return;
      }
      x += h * k2;
      direction = k2;
      out.push_back(x);
    }
  }

private:
  const mfvtk::FrameGrid& Grid;
};
} // namespace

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
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* frames = this->GetInputArrayToProcess(0, inputVector, association);
  mfvtk::FrameGrid grid;
  if (!mfvtk::frameGridFromInput(this, inputVector, frames, association, grid))
    return 0;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  std::vector<Eigen::Vector3d> seeds;
  if (seedsInput) {
    for (vtkIdType i = 0; i < seedsInput->GetNumberOfPoints(); ++i) {
      Eigen::Vector3d x;
      seedsInput->GetPoint(i, x.data());
      seeds.push_back(x);
    }
  } else {
    for (int k = this->SeedStride / 2; k < grid.dims[2]; k += this->SeedStride)
      for (int j = this->SeedStride / 2; j < grid.dims[1]; j += this->SeedStride)
        for (int i = this->SeedStride / 2; i < grid.dims[0]; i += this->SeedStride)
          if (grid.mask[grid.index(i, j, k)])
            seeds.push_back(grid.position(i, j, k));
  }

  const double h = this->StepLength * std::min({grid.spacing[0], grid.spacing[1], grid.spacing[2]});
  Tracer tracer(grid);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> seedIds;
  seedIds->SetName("SeedId");
  vtkNew<vtkDoubleArray> lengths;
  lengths->SetName("Length");
  std::vector<Eigen::Vector3d> forward, backward;
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    if (s % 64 == 0) {
      this->UpdateProgress(static_cast<double>(s) / seeds.size());
      if (this->GetAbortExecute()) {
        break;
      }
    }
    // Starting direction: frame vector `Direction` of the nearest valid voxel.
    int ijk[3];
    for (int k = 0; k < 3; ++k) {
      const double u = (seeds[s][k] - grid.origin[k]) / grid.spacing[k];
      ijk[k] = std::clamp(static_cast<int>(std::lround(u)), 0, grid.dims[k] - 1);
    }
    const vtkIdType id = grid.index(ijk[0], ijk[1], ijk[2]);
    const Eigen::Vector3d start = grid.frames[id].col(this->Direction);
    if (!grid.mask[id] || start.norm() <= 0.0) {
      continue;
    }
    const Eigen::Vector3d d = start.normalized();
    forward.clear();
    backward.clear();
    tracer.trace(seeds[s], d, h, this->MaximumNumberOfSteps, forward);
    tracer.trace(seeds[s], -d, h, this->MaximumNumberOfSteps, backward);
    if (forward.empty() && backward.empty()) {
      continue;
    }
    std::vector<vtkIdType> ids;
    for (auto it = backward.rbegin(); it != backward.rend(); ++it)
      ids.push_back(points->InsertNextPoint(it->data()));
    ids.push_back(points->InsertNextPoint(seeds[s].data()));
    for (const auto& x : forward)
      ids.push_back(points->InsertNextPoint(x.data()));
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    seedIds->InsertNextValue(static_cast<vtkIdType>(s));
    lengths->InsertNextValue(h * static_cast<double>(ids.size() - 1));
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
