#include "vtkMFFrameGlyphs.h"

#include "vtkMFFrameGridSampling.h"

#include "mfError.h"
#include "mfFrameGlyphs.h"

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

#include <cmath>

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
  // The clamping setter lets NaN through (every comparison with it is false).
  if (!std::isfinite(this->ScaleFactor)) {
    vtkErrorMacro("ScaleFactor must be a finite number in [1e-6, 100], got " << this->ScaleFactor
                                                                             << ".");
    return 0;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* frames = this->GetInputArrayToProcess(0, inputVector, association);
  mf::FrameGrid grid;
  if (!mfvtk::frameGridFromInput(this, inputVector, frames, association, grid))
    return 0;
  mf::GlyphMesh glyphs;
  try {
    glyphs = mf::frameGlyphs(
      grid, this->Stride, this->ScaleFactor, [this](double p) { this->UpdateProgress(p); });
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(glyphs.points.size()));
  for (std::size_t i = 0; i < glyphs.points.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), glyphs.points[i].data());
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkUnsignedCharArray> axis;
  axis->SetName("FrameAxis");
  for (std::size_t q = 0; q < glyphs.quads.size(); ++q) {
    const vtkIdType ids[4] = {static_cast<vtkIdType>(glyphs.quads[q][0]),
                              static_cast<vtkIdType>(glyphs.quads[q][1]),
                              static_cast<vtkIdType>(glyphs.quads[q][2]),
                              static_cast<vtkIdType>(glyphs.quads[q][3])};
    quads->InsertNextCell(4, ids);
    axis->InsertNextValue(glyphs.axis[q]);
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
