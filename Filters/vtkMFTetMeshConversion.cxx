#include "vtkMFTetMeshConversion.h"

#include "mfError.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <sstream>

namespace mfvtk {
mf::TetMesh toTetMesh(vtkDataSet* input)
{
  if (!input) {
    throw mf::InputError("no input mesh");
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  const vtkIdType numCells = input->GetNumberOfCells();
  if (numPoints == 0 || numCells == 0) {
    std::ostringstream msg;
    msg << "the input mesh is empty (" << numPoints << " points, " << numCells << " cells)";
    throw mf::InputError(msg.str());
  }
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(numPoints));
  for (vtkIdType i = 0; i < numPoints; ++i) {
    input->GetPoint(i, points[static_cast<std::size_t>(i)].data());
  }
  std::vector<std::array<int, 4>> tets(static_cast<std::size_t>(numCells));
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < numCells; ++c) {
    const int type = input->GetCellType(c);
    if (type != VTK_TETRA) {
      std::ostringstream msg;
      const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
      msg << "cell " << c << " is a " << (name ? name : "cell of unknown type") << " (type " << type
          << "); only tetrahedra (VTK_TETRA) are supported";
      throw mf::InputError(msg.str());
    }
    input->GetCellPoints(c, ids);
    for (int k = 0; k < 4; ++k) {
      tets[static_cast<std::size_t>(c)][k] = static_cast<int>(ids->GetId(k));
    }
  }
  return mf::TetMesh::create(std::move(points), std::move(tets));
}

std::vector<Eigen::Matrix3d> toMatrices(vtkDataArray* array,
                                        vtkIdType expectedTuples,
                                        const char* description)
{
  if (!array) {
    throw mf::InputError(std::string("missing array: ") + description);
  }
  const char* name = array->GetName() ? array->GetName() : "(unnamed)";
  if (array->GetNumberOfComponents() != 9) {
    std::ostringstream msg;
    msg << "array '" << name << "' (" << description << ") has " << array->GetNumberOfComponents()
        << " components; 9 (a row-major 3x3 matrix) expected";
    throw mf::InputError(msg.str());
  }
  if (array->GetNumberOfTuples() != expectedTuples) {
    std::ostringstream msg;
    msg << "array '" << name << "' (" << description << ") has " << array->GetNumberOfTuples()
        << " tuples; " << expectedTuples << " expected";
    throw mf::InputError(msg.str());
  }
  std::vector<Eigen::Matrix3d> result(static_cast<std::size_t>(expectedTuples));
  double tuple[9];
  for (vtkIdType i = 0; i < expectedTuples; ++i) {
    array->GetTuple(i, tuple);
    for (int k = 0; k < 9; ++k) {
      if (!std::isfinite(tuple[k])) {
        std::ostringstream msg;
        msg << "array '" << name << "' (" << description << ") has a non-finite value at tuple "
            << i << ", component " << k;
        throw mf::InputError(msg.str());
      }
      result[static_cast<std::size_t>(i)](k / 3, k % 3) = tuple[k];
    }
  }
  return result;
}

void fromTetMesh(const mf::TetMesh& mesh, vtkUnstructuredGrid* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.numberOfPoints());
  for (int i = 0; i < mesh.numberOfPoints(); ++i) {
    points->SetPoint(i, mesh.points[static_cast<std::size_t>(i)].data());
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(mesh.numberOfTets(), 4 * mesh.numberOfTets());
  for (const auto& t : mesh.tets) {
    const vtkIdType ids[4] = {t[0], t[1], t[2], t[3]};
    cells->InsertNextCell(4, ids);
  }
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, cells);
}
} // namespace mfvtk
