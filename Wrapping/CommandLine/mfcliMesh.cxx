// metricfields mesh: tetrahedral mesh of a box or of a closed surface (vtkMFTetrahedralize).
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliSteps.h"

#include "vtkMFTetrahedralize.h"

#include "mfError.h"
#include "mfMeshingInput.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <sstream>

namespace mfcli {
namespace {
// Tets of at most this fraction of the box volume by default (about 22,000 tets for a cube, like
// Testing/Data/cubeM.mesh). The metric is linear per tet, so the tets must resolve the layers:
// with TetGen's 1e-3 (about 2,900 tets) the depth-4 field of the thesis layers has 54 singular
// pieces instead of 22 (8 lines and their one-voxel jogs).
constexpr double kBoxVolumeFraction = 1e-4;
} // namespace

std::vector<Option> meshOptions()
{
  vtkNew<vtkMFTetrahedralize> defaults;
  return {
    {"--box", 6, "X0 Y0 Z0 X1 Y1 Z1", "mesh this axis-aligned box (corners) instead of a file"},
    {"--max-volume",
     1,
     "V",
     "maximum tet volume (default " + number(kBoxVolumeFraction) + " x the box's, " +
       number(defaults->GetMaxVolume()) + " for a surface; <= 0: none)"},
    withDefault(
      "--quality", "Q", "radius-edge ratio bound, <= 0: off", defaults->GetRadiusEdgeRatio()),
  };
}

void configureMesher(const Arguments& args, vtkMFTetrahedralize* mesher)
{
  mesher->SetRadiusEdgeRatio(args.real("--quality", mesher->GetRadiusEdgeRatio()));
  if (args.has("--box")) {
    const std::vector<double> b = args.reals("--box");
    // A box TetGen cannot mesh (flat, non-finite, 1e-100 wide: it crashed) is a bad option value.
    try {
      mf::requireMeshableExtent(
        Eigen::Vector3d(b[0], b[1], b[2]), Eigen::Vector3d(b[3], b[4], b[5]), "--box");
    } catch (const mf::InputError& e) {
      throw UsageError(e.what());
    }
    mesher->SetBounds(b[0], b[3], b[1], b[4], b[2], b[5]);
    const double volume = std::abs((b[3] - b[0]) * (b[4] - b[1]) * (b[5] - b[2]));
    mesher->SetMaxVolume(args.real("--max-volume", kBoxVolumeFraction * volume));
  } else {
    mesher->SetMaxVolume(args.real("--max-volume", mesher->GetMaxVolume()));
  }
}
} // namespace mfcli

namespace {
std::string runMesh(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  vtkNew<vtkMFTetrahedralize> mesher;
  mfcli::configureMesher(args, mesher);
  if (args.has("--box")) {
    if (!args.positional.empty()) {
      throw mfcli::UsageError("give either --box or a surface file, not both");
    }
  } else {
    args.expectPositional(1, "a surface file or --box");
    mesher->SetInputData(mfcli::readSurface(args.positional[0]));
  }
  vtkUnstructuredGrid* mesh = mfcli::runStep<vtkUnstructuredGrid>(mesher, "meshing", output);
  std::ostringstream summary;
  summary << "mesh: " << mesh->GetNumberOfPoints() << " points, " << mesh->GetNumberOfCells()
          << " tets -> " << output;
  return summary.str();
}

mfcli::Registrar registrar(
  {"mesh",
   "tetrahedral mesh of a box or a closed surface (TetGen)",
   "  metricfields mesh --box X0 Y0 Z0 X1 Y1 Z1 [--max-volume V] [--quality Q] -o OUT.vtu\n"
   "  metricfields mesh SURFACE.(stl|obj|ply|off|vtp) [--max-volume V] [--quality Q] -o OUT.vtu",
   mfcli::join({mfcli::meshOptions(), {{"-o", 1, "OUT", "output mesh (.vtu, .vtk or .mesh)"}}}),
   runMesh});
} // namespace
