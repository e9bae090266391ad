// Meshes the unit cube with an installed MetricFields and checks the result.
#include <vtkMFTetrahedralize.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

#include <iostream>

int main()
{
  vtkNew<vtkMFTetrahedralize> mesher;
  mesher->SetMaxVolume(0.01);
  mesher->Update();
  const vtkIdType tets = mesher->GetOutput()->GetNumberOfCells();
  std::cout << "consumer: " << tets << " tets\n";
  return tets > 0 ? 0 : 1;
}
