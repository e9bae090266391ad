#ifndef mfLatticeGrid_h
#define mfLatticeGrid_h
// Test meshes with known vertex positions: the box [lo, hi] as an n^3 lattice of cubes, each split
// into 6 tets along its main diagonal, as a vtkUnstructuredGrid of VTK_TETRA (double points).
// With flipHalf every other tet is written negatively oriented, as Medit files often are.
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

namespace mftest {
inline vtkSmartPointer<vtkUnstructuredGrid> latticeGrid(int n,
                                                        bool flipHalf = false,
                                                        const double lo[3] = nullptr,
                                                        const double hi[3] = nullptr)
{
  const double zero[3] = {0.0, 0.0, 0.0}, one[3] = {1.0, 1.0, 1.0};
  lo = lo ? lo : zero;
  hi = hi ? hi : one;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const int c[3] = {i, j, k};
        double x[3];
        for (int a = 0; a < 3; ++a)
          x[a] = c[a] == n ? hi[a] : lo[a] + (hi[a] - lo[a]) * c[a] / n;
        points->InsertNextPoint(x);
      }
  const auto id = [n](const int c[3]) -> vtkIdType {
    return (static_cast<vtkIdType>(c[2]) * (n + 1) + c[1]) * (n + 1) + c[0];
  };
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  vtkNew<vtkCellArray> cells;
  vtkIdType count = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          vtkIdType t[4];
          t[0] = id(c);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            t[s + 1] = id(c);
          }
          if (flipHalf && (count % 2)) {
            std::swap(t[0], t[1]);
          }
          cells->InsertNextCell(4, t);
          ++count;
        }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(VTK_TETRA, cells);
  return grid;
}
} // namespace mftest

#endif
