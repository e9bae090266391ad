// metricfields mesh: tetrahedral mesh of a box or of a closed surface (vtkMFTetrahedralize).
#include "mfcli.h"

#include "vtkMFTetrahedralize.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <sstream>

namespace {
int runMesh(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  vtkNew<vtkMFTetrahedralize> mesher;
  mesher->SetMaxVolume(args.real("--max-volume", mesher->GetMaxVolume()));
  mesher->SetRadiusEdgeRatio(args.real("--quality", mesher->GetRadiusEdgeRatio()));
  if (args.has("--box")) {
    if (!args.positional.empty()) {
      throw mfcli::UsageError("give either --box or a surface file, not both");
    }
    const std::vector<double> b = args.reals("--box");
    mesher->SetBounds(b[0], b[3], b[1], b[4], b[2], b[5]);
  } else {
    args.expectPositional(1, "a surface file or --box");
    mesher->SetInputData(mfcli::readSurface(args.positional[0]));
  }
  mfcli::update(mesher, "meshing");
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  mfcli::write(mesh, output);
  std::ostringstream summary;
  summary << "mesh: " << mesh->GetNumberOfPoints() << " points, " << mesh->GetNumberOfCells()
          << " tets -> " << output;
  mfcli::info(summary.str());
  return mfcli::ExitOk;
}

mfcli::Registrar registrar(
  {"mesh",
   "tetrahedral mesh of a box or a closed surface (TetGen)",
   "  metricfields mesh --box X0 Y0 Z0 X1 Y1 Z1 [--max-volume V] [--quality Q] -o OUT.vtu\n"
   "  metricfields mesh SURFACE.(stl|obj|ply|off|vtp) [--max-volume V] [--quality Q] -o OUT.vtu",
   {
     {"--box", 6, "X0 Y0 Z0 X1 Y1 Z1", "mesh this axis-aligned box (corners)"},
     {"--max-volume", 1, "V", "maximum tet volume (default 0.001; <= 0: no bound)"},
     {"--quality", 1, "Q", "radius-edge ratio bound (default 1.4; <= 0: off)"},
     {"-o", 1, "OUT", "output mesh (.vtu, .vtk or .mesh)"},
   },
   runMesh});
} // namespace
