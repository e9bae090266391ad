#include "vtkMFMeditReader.h"

#include "mfError.h"
#include "mfMedit.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkMFMeditReader);

vtkMFMeditReader::vtkMFMeditReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkMFMeditReader::~vtkMFMeditReader()
{
  this->SetFileName(nullptr);
}

int vtkMFMeditReader::RequestData(vtkInformation*,
                                  vtkInformationVector**,
                                  vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  if (!this->FileName || !*this->FileName) {
    vtkErrorMacro("No FileName set.");
    return 0;
  }
  mf::MeditMesh mesh;
  try {
    mesh = mf::readMedit(this->FileName);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  if (mesh.tetrahedra.empty()) {
    // Hexahedra, Quadrilaterals etc. are skipped by the parser, so say what was looked for.
    vtkErrorMacro("Medit file '" << this->FileName
                                 << "' contains no tetrahedra (a Tetrahedra section is required; "
                                    "other element sections are skipped).");
    return 0;
  }
  this->UpdateProgress(0.5);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.vertices[i].data());
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(mesh.tetrahedra.size()),
                       4 * static_cast<vtkIdType>(mesh.tetrahedra.size()));
  vtkNew<vtkIntArray> refs;
  refs->SetName("MeditReference");
  refs->SetNumberOfTuples(static_cast<vtkIdType>(mesh.tetrahedra.size()));
  for (std::size_t c = 0; c < mesh.tetrahedra.size(); ++c) {
    const auto& t = mesh.tetrahedra[c];
    const vtkIdType ids[4] = {t[0], t[1], t[2], t[3]};
    cells->InsertNextCell(4, ids);
    refs->SetValue(static_cast<vtkIdType>(c), mesh.tetrahedronRefs[c]);
  }
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, cells);
  output->GetCellData()->AddArray(refs);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFMeditReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
