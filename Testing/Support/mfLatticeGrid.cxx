#include "mfLatticeGrid.h"

#include "mfTestMeshes.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkNew.h"
#include "vtkPoints.h"

namespace mftest {
vtkSmartPointer<vtkUnstructuredGrid> latticeGrid(int n,
                                                 bool flipHalf,
                                                 const double lo[3],
                                                 const double hi[3])
{
  const Eigen::Vector3d from = lo ? Eigen::Vector3d(lo[0], lo[1], lo[2]) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d to = hi ? Eigen::Vector3d(hi[0], hi[1], hi[2]) : Eigen::Vector3d::Ones();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Eigen::Vector3d& x : latticePoints(n, from, to))
    points->InsertNextPoint(x.data());
  vtkNew<vtkCellArray> cells;
  for (const auto& t : kuhnTets(n, flipHalf)) {
    const vtkIdType ids[4] = {t[0], t[1], t[2], t[3]};
    cells->InsertNextCell(4, ids);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(VTK_TETRA, cells);
  return grid;
}
} // namespace mftest
