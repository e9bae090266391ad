#ifndef mfLatticeGrid_h
#define mfLatticeGrid_h
// The Kuhn lattice of mfTestMeshes.h as a vtkUnstructuredGrid of VTK_TETRA (double points), for
// the filter tests: the box [lo, hi] (default the unit cube) as an n^3 lattice of cubes, 6 tets
// each, point ids as mftest::latticeVertexId. With flipHalf every other tet is written negatively
// oriented, as Medit files often are.
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

namespace mftest {
vtkSmartPointer<vtkUnstructuredGrid> latticeGrid(int n,
                                                 bool flipHalf = false,
                                                 const double lo[3] = nullptr,
                                                 const double hi[3] = nullptr);
} // namespace mftest

#endif
