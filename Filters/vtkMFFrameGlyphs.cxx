#include "vtkMFFrameGlyphs.h"

#include "vtkMFFrameGridSampling.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Dense>

#include <algorithm>

vtkStandardNewMacro(vtkMFFrameGlyphs);

vtkMFFrameGlyphs::vtkMFFrameGlyphs()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, "Frame");
}

int vtkMFFrameGlyphs::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkMFFrameGlyphs::RequestData(vtkInformation*,
                                  vtkInformationVector** inputVector,
                                  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* frames = this->GetInputArrayToProcess(0, inputVector, association);
  mfvtk::FrameGrid grid;
  if (!mfvtk::frameGridFromInput(this, inputVector, frames, association, grid))
    return 0;

  double maxNorm = 0.0;
  for (std::size_t i = 0; i < grid.frames.size(); ++i) {
    if (grid.mask[i]) {
      maxNorm = std::max(maxNorm, grid.frames[i].colwise().norm().maxCoeff());
    }
  }
  if (maxNorm <= 0.0) {
    vtkErrorMacro("the frame field has no valid (unmasked, non-zero) frame");
    return 0;
  }
  const double sampleDistance =
    this->Stride * std::min({grid.spacing[0], grid.spacing[1], grid.spacing[2]});
  const double scale = this->ScaleFactor * sampleDistance / maxNorm;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkUnsignedCharArray> axis;
  axis->SetName("FrameAxis");
  // Corner c has bits (b0, b1, b2): centre + sum_i (b_i - 1/2) e_i. Faces as (axis, corners).
  // Each face is listed counter-clockwise seen from outside (outward normal for positive det F).
  static const int faces[6][5] = {{0, 0, 4, 6, 2},
                                  {0, 1, 3, 7, 5},
                                  {1, 0, 1, 5, 4},
                                  {1, 2, 6, 7, 3},
                                  {2, 0, 2, 3, 1},
                                  {2, 4, 5, 7, 6}};
  for (int k = 0; k < grid.dims[2]; k += this->Stride) {
    this->UpdateProgress(static_cast<double>(k) / grid.dims[2]);
    for (int j = 0; j < grid.dims[1]; j += this->Stride) {
      for (int i = 0; i < grid.dims[0]; i += this->Stride) {
        const vtkIdType id = grid.index(i, j, k);
        if (!grid.mask[id]) {
          continue;
        }
        const Eigen::Matrix3d edges = scale * grid.frames[id];
        const Eigen::Vector3d centre = grid.position(i, j, k);
        const vtkIdType base = points->GetNumberOfPoints();
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d x = centre + edges * Eigen::Vector3d((c & 1) ? 0.5 : -0.5,
                                                                     (c & 2) ? 0.5 : -0.5,
                                                                     (c & 4) ? 0.5 : -0.5);
          points->InsertNextPoint(x.data());
        }
        // Keep the faces outward-facing when F has negative determinant (a mirrored frame).
        const bool flip = edges.determinant() < 0.0;
        for (const auto& f : faces) {
          vtkIdType ids[4] = {base + f[1], base + f[2], base + f[3], base + f[4]};
          if (flip) {
            std::swap(ids[1], ids[3]);
          }
          quads->InsertNextCell(4, ids);
          axis->InsertNextValue(static_cast<unsigned char>(f[0]));
        }
      }
    }
  }
  output->SetPoints(points);
  output->SetPolys(quads);
  output->GetCellData()->AddArray(axis);
  output->GetCellData()->SetActiveScalars("FrameAxis");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFFrameGlyphs::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Stride: " << this->Stride << "\n";
  os << indent << "ScaleFactor: " << this->ScaleFactor << "\n";
}
