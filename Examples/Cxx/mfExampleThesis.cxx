// Reproduces the experiments of the thesis "3D Metric Fields" (MATH.md section 7) with the
// MetricFields VTK filters, writing the data (.vtu/.vti/.vtp) and pictures (.png) of one run:
//
//   mfExampleThesis --experiment layers2d --k 10 --depth 4 --out results/
//   mfExampleThesis --experiment constant --mesh Testing/Data/octopus-low.mesh --out results/
//
// Experiments: constant, layers2d, layers-iso, radial (the metric presets). The domain is the
// unit cube (meshed by TetGen) unless --mesh gives a Medit .mesh or .vtu tetrahedral mesh.
#include "mfScenes.h"

#include "vtkMFFrameField.h"
#include "vtkMFMeditReader.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFSingularities.h"
#include "vtkMFTetrahedralize.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <string>

namespace {
int presetFromName(const std::string& name)
{
  static const std::map<std::string, int> presets = {
    {"constant", vtkMFMetricField::PRESET_CONSTANT},
    {"layers2d", vtkMFMetricField::PRESET_LAYERS_2D},
    {"layers-iso", vtkMFMetricField::PRESET_LAYERS_ISOTROPIC},
    {"radial", vtkMFMetricField::PRESET_RADIAL},
  };
  const auto it = presets.find(name);
  if (it == presets.end()) {
    std::cerr << "unknown experiment '" << name << "' (constant, layers2d, layers-iso, radial)\n";
    std::exit(2);
  }
  return it->second;
}

template<typename Writer>
void write(vtkDataObject* data, const std::string& path)
{
  vtkNew<Writer> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary(); // appended data does not read back with Debian 12's expat
  writer->Write();
}

double fieldValue(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : -1.0;
}

void render(vtkRenderer* renderer, const std::string& path)
{
  auto window = mfscenes::makeWindow(renderer, 800, 640);
  mfscenes::writePNG(window, path);
}
} // namespace

int main(int argc, char* argv[])
{
  std::string experiment = "layers2d", out = ".", mesh;
  double k = 10.0;
  int depth = 4, steps = 300;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--experiment" && hasValue)
      experiment = argv[++i];
    else if (arg == "--k" && hasValue)
      k = std::atof(argv[++i]);
    else if (arg == "--depth" && hasValue)
      depth = std::atoi(argv[++i]);
    else if (arg == "--steps" && hasValue)
      steps = std::atoi(argv[++i]);
    else if (arg == "--mesh" && hasValue)
      mesh = argv[++i];
    else if (arg == "--out" && hasValue)
      out = argv[++i];
    else {
      std::cerr << "usage: mfExampleThesis [--experiment constant|layers2d|layers-iso|radial] "
                   "[--k K] [--depth D] [--steps N] [--mesh FILE.mesh|FILE.vtu] [--out DIR]\n";
      return 2;
    }
  }
  vtkSMPTools::SetBackend("STDThread");
  const int preset = presetFromName(experiment);
  std::string name = experiment;
  if (preset != vtkMFMetricField::PRESET_CONSTANT)
    name += "-k" + std::to_string(static_cast<int>(k));
  if (!mesh.empty()) {
    const auto slash = mesh.find_last_of('/');
    name +=
      "-" + mesh.substr(slash == std::string::npos ? 0 : slash + 1,
                        mesh.find_last_of('.') - (slash == std::string::npos ? 0 : slash + 1));
  }
  name += "-d" + std::to_string(depth);
  const std::string prefix = out + "/" + name;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();

  // 1. The tetrahedral domain.
  vtkSmartPointer<vtkAlgorithm> source;
  if (mesh.empty()) {
    auto mesher = vtkSmartPointer<vtkMFTetrahedralize>::New(); // the unit cube
    mesher->SetMaxVolume(1e-4);
    source = mesher;
  } else if (mesh.size() > 4 && mesh.compare(mesh.size() - 4, 4, ".vtu") == 0) {
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    reader->SetFileName(mesh.c_str());
    source = reader;
  } else {
    auto reader = vtkSmartPointer<vtkMFMeditReader>::New();
    reader->SetFileName(mesh.c_str());
    source = reader;
  }
  // 2. The metric A = g^(1/2) at the mesh vertices.
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputConnection(source->GetOutputPort());
  metric->SetSourceToPreset();
  metric->SetPreset(preset);
  metric->SetK(k);
  // 3. Rotation coefficients between neighbouring voxel centres.
  vtkNew<vtkMFRotationCoefficients> coefficients;
  coefficients->SetInputConnection(metric->GetOutputPort());
  coefficients->SetDepth(depth);
  // The vertex-recovered W: second order in every direction (docs/frames-layers2d.md).
  coefficients->SetSchemeToRecovered();
  // 4. The frame field (MBO), boundary normals from the mesh.
  vtkNew<vtkMFFrameField> frames;
  frames->SetInputConnection(coefficients->GetOutputPort());
  frames->SetBoundaryMeshConnection(metric->GetOutputPort());
  frames->SetMaximumIterations(steps);
  // 5. Singular curves.
  vtkNew<vtkMFSingularities> singularities;
  singularities->SetInputConnection(frames->GetOutputPort());
  singularities->Update();
  if (singularities->GetOutput()->GetFieldData()->GetArray("NumberOfCurves") == nullptr) {
    std::cerr << "the pipeline failed (see the errors above)\n";
    return 1;
  }
  timer->StopTimer();

  vtkUnstructuredGrid* meshOut = metric->GetOutput();
  vtkImageData* framesOut = frames->GetOutput();
  vtkPolyData* curves = singularities->GetOutput();
  write<vtkXMLUnstructuredGridWriter>(meshOut, prefix + "-mesh.vtu");
  write<vtkXMLImageDataWriter>(framesOut, prefix + "-frames.vti");
  write<vtkXMLPolyDataWriter>(curves, prefix + "-singularities.vtp");

  double bounds[6];
  meshOut->GetBounds(bounds);
  const double size = bounds[1] - bounds[0];
  // About 8 glyphs along each axis.
  const int stride = depth >= 2 ? 1 << (depth - 2) : 1;
  {
    vtkNew<vtkRenderer> r;
    mfscenes::addMetricSlice(r, meshOut, 1, 0);
    render(r, prefix + "-metric.png");
  }
  {
    vtkNew<vtkRenderer> r;
    mfscenes::addFrameGlyphs(r, framesOut, stride);
    render(r, prefix + "-glyphs.png");
  }
  {
    vtkNew<vtkRenderer> r;
    mfscenes::addStreamlines(r, framesOut, 0, 2 * stride);
    render(r, prefix + "-streamlines.png");
  }
  {
    vtkNew<vtkRenderer> r;
    mfscenes::addSingularityTubes(r, curves, 0.006 * size);
    mfscenes::addOutline(r, meshOut);
    render(r, prefix + "-singularities.png");
  }
  std::cout << name << ": " << framesOut->GetNumberOfPoints() << " voxels, "
            << fieldValue(framesOut, "Iterations") << " iterations, final energy "
            << fieldValue(framesOut, "FinalEnergy") << ", " << fieldValue(curves, "NumberOfCurves")
            << " singular curves (" << fieldValue(curves, "Valence3Curves") << " valence 3, "
            << fieldValue(curves, "Valence5Curves") << " valence 5), total length "
            << fieldValue(curves, "TotalLength") << ", pipeline " << timer->GetElapsedTime()
            << " s -> " << prefix << "-*\n";
  return 0;
}
