// Benchmark (not a test): the whole pipeline of issue 4 on a tet mesh of the unit cube with the
// thesis's 2D-analogue metric (k = 10): metric (vtkMFMetricField), rotation coefficients
// (vtkMFRotationCoefficients), frame field (vtkMFFrameField, MBO with up to --steps diffusion
// steps per level) and singular curves (vtkMFSingularities). Issue 4's target: depth 5 (64^3
// voxels), 300 steps, under 10 s wall on the 2-core machine.
//
//   benchPipeline [--mesh FILE.mesh] [--depths D0 D1] [--steps N] [--preset NAME] [--k K]
//                 [--scheme thesis|recovered|constant] [--threads N] [--single-level]
//
// Default mesh: Testing/Data/cubeM.mesh (21,877 tets; reading it is not timed), scheme recovered
// (the `metricfields run` default). Per depth it prints the wall time of every stage and of the
// four together, the optimiser's iterations per level, the final energy, the singular curves, and
// the peak resident memory of that depth: the high-water mark is reset before each depth through
// /proc/self/clear_refs (Linux), so each figure is the depth's own peak. CPU times (getrusage,
// all threads) are printed beside the wall times: on a loaded shared machine the wall time
// measures the other jobs too.
#include "vtkMFFrameField.h"
#include "vtkMFMeditReader.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFSingularities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace {
// Peak resident set size (VmHWM) in MiB, and its reset (write "5" to clear_refs).
double peakMiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.compare(0, 6, "VmHWM:") == 0)
      return std::atof(line.c_str() + 6) / 1024.0;
  }
  return -1;
}

void resetPeak()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
}

// CPU time of the process (all threads), so that the figures mean something on a shared machine.
double cpuSeconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool failed(vtkAlgorithm* a)
{
  return a->GetErrorCode() != 0;
}

int usage()
{
  std::fprintf(stderr,
               "usage: benchPipeline [--mesh FILE.mesh] [--depths D0 D1] [--steps N] [--preset "
               "constant|layers2d|layers-iso|radial] [--k K] [--scheme thesis|recovered|constant] "
               "[--threads N] [--single-level]\n");
  return 2;
}
} // namespace

int main(int argc, char** argv)
{
  std::string meshPath = std::string(METRICFIELDS_DATA_DIR) + "/cubeM.mesh";
  int d0 = 5, d1 = 6, steps = 300, threads = 0, preset = vtkMFMetricField::PRESET_LAYERS_2D;
  int scheme = vtkMFRotationCoefficients::RECOVERED;
  double k = 10;
  bool singleLevel = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const char* v = nullptr;
    if (a == "--mesh" && (v = next())) {
      meshPath = v;
    } else if (a == "--depths" && (v = next())) {
      d0 = std::atoi(v);
      if (!(v = next()))
        return usage();
      d1 = std::atoi(v);
    } else if (a == "--steps" && (v = next())) {
      steps = std::atoi(v);
    } else if (a == "--k" && (v = next())) {
      k = std::atof(v);
    } else if (a == "--threads" && (v = next())) {
      threads = std::atoi(v);
    } else if (a == "--single-level") {
      singleLevel = true;
    } else if (a == "--preset" && (v = next())) {
      const std::string p = v;
      preset = p == "constant"     ? vtkMFMetricField::PRESET_CONSTANT
               : p == "layers2d"   ? vtkMFMetricField::PRESET_LAYERS_2D
               : p == "layers-iso" ? vtkMFMetricField::PRESET_LAYERS_ISOTROPIC
               : p == "radial"     ? vtkMFMetricField::PRESET_RADIAL
                                   : -1;
      if (preset < 0)
        return usage();
    } else if (a == "--scheme" && (v = next())) {
      const std::string s = v;
      scheme = s == "thesis"      ? vtkMFRotationCoefficients::THESIS
               : s == "recovered" ? vtkMFRotationCoefficients::RECOVERED
               : s == "constant"  ? vtkMFRotationCoefficients::CONSTANT_METRIC
                                  : -1;
      if (scheme < 0)
        return usage();
    } else {
      return usage();
    }
  }
  if (d0 < 0 || d1 < d0 || d1 > 8 || steps < 1)
    return usage();
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(threads);

  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName(meshPath.c_str());
  reader->Update();
  if (failed(reader))
    return 1;
  vtkUnstructuredGrid* mesh = reader->GetOutput();
  std::printf("mesh %s: %lld points, %lld tets; preset %d, k = %g, scheme %d, %d threads, up to "
              "%d steps per level%s\n",
              meshPath.c_str(),
              static_cast<long long>(mesh->GetNumberOfPoints()),
              static_cast<long long>(mesh->GetNumberOfCells()),
              preset,
              k,
              scheme,
              vtkSMPTools::GetEstimatedNumberOfThreads(),
              steps,
              singleLevel ? ", single level" : ", coarse to fine");

  for (int depth = d0; depth <= d1; ++depth) {
    resetPeak();
    const double cpu0 = cpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    vtkNew<vtkMFMetricField> metric;
    metric->SetInputData(mesh);
    metric->SetSourceToPreset();
    metric->SetPreset(preset);
    metric->SetK(k);
    metric->Update();
    const double tMetric = seconds(start);
    const double cMetric = cpuSeconds();

    auto t = std::chrono::steady_clock::now();
    vtkNew<vtkMFRotationCoefficients> coefficients;
    coefficients->SetInputData(metric->GetOutput());
    coefficients->SetDepth(depth);
    coefficients->SetScheme(scheme);
    coefficients->Update();
    const double tCoefficients = seconds(t);
    const double cCoefficients = cpuSeconds();

    t = std::chrono::steady_clock::now();
    vtkNew<vtkMFFrameField> frames;
    frames->SetInputData(coefficients->GetOutput());
    frames->SetBoundaryMeshData(metric->GetOutput());
    frames->SetMaximumIterations(steps);
    frames->SetCoarseToFine(!singleLevel);
    frames->Update();
    const double tFrames = seconds(t);
    const double cFrames = cpuSeconds();

    t = std::chrono::steady_clock::now();
    vtkNew<vtkMFSingularities> singular;
    singular->SetInputData(frames->GetOutput());
    singular->Update();
    const double tSingular = seconds(t);
    const double total = seconds(start);
    const double cEnd = cpuSeconds();
    if (failed(metric) || failed(coefficients) || failed(frames) || failed(singular)) {
      std::printf("depth %d: failed\n", depth);
      return 1;
    }
    vtkFieldData* ff = frames->GetOutput()->GetFieldData();
    vtkFieldData* sf = singular->GetOutput()->GetFieldData();
    std::string levels;
    vtkDataArray* ld = ff->GetArray("LevelDimensions");
    vtkDataArray* li = ff->GetArray("LevelIterations");
    vtkDataArray* ls = ff->GetArray("LevelSeconds");
    for (vtkIdType l = 0; l < li->GetNumberOfTuples(); ++l) {
      char sec[32];
      std::snprintf(sec, sizeof sec, " in %.2f s", ls->GetTuple1(l));
      levels += (l ? ", " : "") + std::to_string(static_cast<int>(ld->GetComponent(l, 0))) +
                "^3: " + std::to_string(static_cast<int>(li->GetTuple1(l))) + sec;
    }
    const long long n = 1LL << (3 * (depth + 1));
    std::printf("depth %d (%lld voxels): wall: metric %.3f s, coefficients %.3f s, frames %.3f s, "
                "singularities %.3f s, total %.3f s; cpu (all threads): %.2f / %.2f / %.2f / %.2f, "
                "total %.2f s; peak memory %.0f MiB\n"
                "  iterations %d (%s), final energy %.6g; %d singular curves (%d valence 3, %d "
                "valence 5, %d other), total length %.4f\n",
                depth,
                n,
                tMetric,
                tCoefficients,
                tFrames,
                tSingular,
                total,
                cMetric - cpu0,
                cCoefficients - cMetric,
                cFrames - cCoefficients,
                cEnd - cFrames,
                cEnd - cpu0,
                peakMiB(),
                static_cast<int>(ff->GetArray("Iterations")->GetTuple1(0)),
                levels.c_str(),
                ff->GetArray("FinalEnergy")->GetTuple1(0),
                static_cast<int>(sf->GetArray("NumberOfCurves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("Valence3Curves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("Valence5Curves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("OtherCurves")->GetTuple1(0)),
                sf->GetArray("TotalLength")->GetTuple1(0));
    std::fflush(stdout);
  }
  return 0;
}
