// Rendered-image regression test of the examples' scenes (Examples/Cxx/mfScenes.h).
//
//   TestRenderScenes <scene> [--perturb] -V <baseline.png> -T <temp dir>   compare
//   TestRenderScenes <scene> --write <baseline.png>                        regenerate
//
// Baselines are regenerated with scripts/update-baselines.sh, never by editing a threshold.
// --perturb renders a deliberately changed scene (camera turned by 4 degrees); the suite checks
// that it FAILS against the unperturbed baseline, proving the comparison has teeth.
#include "mfScenes.h"

#include "vtkMFConnection.h"
#include "vtkMFFrameField.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFSingularities.h"
#include "vtkMFTetrahedralize.h"

#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkUnstructuredGrid.h"

#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <string>

namespace {
vtkSmartPointer<vtkUnstructuredGrid> cubeWithMetric(int preset, double k)
{
  vtkNew<vtkMFTetrahedralize> mesher;
  mesher->SetMaxVolume(0.002);
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputConnection(mesher->GetOutputPort());
  metric->SetSourceToPreset();
  metric->SetPreset(preset);
  metric->SetK(k);
  metric->Update();
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->ShallowCopy(metric->GetOutput());
  return mesh;
}

// The whole pipeline on the unit cube at a small depth. One thread, so that the optimiser's
// floating-point reductions, and hence the image, are reproducible.
struct PipelineResult
{
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
  vtkSmartPointer<vtkImageData> frames;
  vtkSmartPointer<vtkPolyData> singularities;
};

PipelineResult cubePipeline(int preset, double k, int depth)
{
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(1);
  PipelineResult result;
  result.mesh = cubeWithMetric(preset, k);
  vtkNew<vtkMFRotationCoefficients> coefficients;
  coefficients->SetInputData(result.mesh);
  coefficients->SetDepth(depth);
  // The vertex-recovered W: second order in every direction (docs/frames-layers2d.md).
  coefficients->SetSchemeToRecovered();
  vtkNew<vtkMFFrameField> frames;
  frames->SetInputConnection(coefficients->GetOutputPort());
  frames->SetBoundaryMeshData(result.mesh);
  vtkNew<vtkMFSingularities> singularities;
  singularities->SetInputConnection(frames->GetOutputPort());
  singularities->Update();
  result.frames = frames->GetOutput();
  result.singularities = singularities->GetOutput();
  return result;
}

const std::map<std::string, std::function<void(vtkRenderer*)>>& scenes()
{
  static const std::map<std::string, std::function<void(vtkRenderer*)>> registry = {
    {"metric-slice",
     [](vtkRenderer* renderer) {
       // The thesis's 2D analogue (k = 10): A_xx across the slice y = 1/2.
       mfscenes::addMetricSlice(
         renderer, cubeWithMetric(vtkMFMetricField::PRESET_LAYERS_2D, 10.0), 1, 0);
     }},
    {"metric-slice-radial",
     [](vtkRenderer* renderer) {
       mfscenes::addMetricSlice(
         renderer, cubeWithMetric(vtkMFMetricField::PRESET_RADIAL, 10.0), 2, 0);
     }},
    {"glyphs-layers2d",
     [](vtkRenderer* renderer) {
       const auto r = cubePipeline(vtkMFMetricField::PRESET_LAYERS_2D, 10.0, 2);
       mfscenes::addFrameGlyphs(renderer, r.frames, 1);
     }},
    {"streamlines-layers2d",
     [](vtkRenderer* renderer) {
       const auto r = cubePipeline(vtkMFMetricField::PRESET_LAYERS_2D, 10.0, 3);
       mfscenes::addStreamlines(renderer, r.frames, 0, 4);
     }},
    {"singularities-layers2d",
     [](vtkRenderer* renderer) {
       const auto r = cubePipeline(vtkMFMetricField::PRESET_LAYERS_2D, 10.0, 3);
       mfscenes::addSingularityTubes(renderer, r.singularities, 0.008);
       mfscenes::addOutline(renderer, r.mesh);
     }},
  };
  return registry;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2 || !scenes().count(argv[1])) {
    std::cerr << "usage: TestRenderScenes <scene> [--perturb] -V baseline.png -T dir\n"
                 "       TestRenderScenes <scene> --write baseline.png\nscenes:";
    for (const auto& s : scenes())
      std::cerr << " " << s.first;
    std::cerr << "\n";
    return 2;
  }
  bool perturb = false;
  const char* writePath = nullptr;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--perturb"))
      perturb = true;
    if (!std::strcmp(argv[i], "--write") && i + 1 < argc)
      writePath = argv[i + 1];
  }
  vtkNew<vtkRenderer> renderer;
  scenes().at(argv[1])(renderer);
  auto window = mfscenes::makeWindow(renderer, 400, 320);
  if (perturb) {
    renderer->GetActiveCamera()->Azimuth(4.0);
  }
  if (writePath) {
    mfscenes::writePNG(window, writePath);
    std::cout << "wrote " << writePath << "\n";
    return 0;
  }
  window->Render();
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return result == vtkTesting::PASSED ? 0 : 1;
}
