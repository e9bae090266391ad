// Benchmark (not a test): rotation coefficients on the unit cube with the thesis's 2D-analogue
// metric (k = 10), through vtkMFRotationCoefficients, for depths 3 to 6 (issue 3's target: depth
// 5, 64^3 voxels, about 786k segments, under 3 s wall on the 2-core machine).
//
//   benchCoefficients [--mesh FILE.mesh] [--depths D0 D1] [--threads N] [--scheme NAME]
//                     [--eps E] [--repeat R]
//
// Default mesh: Testing/Data/cubeM.mesh (TetGen -pq1.4a0.0001 on the unit cube, 21,877 tets).
// Per depth it prints the wall time of the filter's RequestData (best of --repeat runs), the
// segments per second, tets visited and W evaluations per segment, and the process's peak
// resident memory (getrusage ru_maxrss). Depths run in increasing order, so the high-water mark
// after each depth is that depth's peak (each grid is larger than all before it).
#include "vtkMFMeditReader.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {
double peakMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // ru_maxrss is in KiB on Linux
}

int usage()
{
  std::fprintf(stderr,
               "usage: benchCoefficients [--mesh FILE.mesh] [--depths D0 D1] "
               "[--threads N] [--scheme thesis|recovered|constant] [--eps E] "
               "[--repeat R]\n");
  return 2;
}
} // namespace

int main(int argc, char** argv)
{
  std::string meshPath = std::string(METRICFIELDS_DATA_DIR) + "/cubeM.mesh";
  int d0 = 3, d1 = 6, threads = 0, repeat = 1, scheme = vtkMFRotationCoefficients::THESIS;
  double eps = 1e-6;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const char* v = nullptr;
    if (a == "--mesh" && (v = next())) {
      meshPath = v;
    } else if (a == "--depths" && i + 2 < argc) {
      d0 = std::atoi(argv[++i]);
      d1 = std::atoi(argv[++i]);
    } else if (a == "--threads" && (v = next())) {
      threads = std::atoi(v);
    } else if (a == "--repeat" && (v = next())) {
      repeat = std::max(1, std::atoi(v));
    } else if (a == "--eps" && (v = next())) {
      eps = std::atof(v);
    } else if (a == "--scheme" && (v = next())) {
      scheme = std::strcmp(v, "recovered") == 0  ? vtkMFRotationCoefficients::RECOVERED
               : std::strcmp(v, "constant") == 0 ? vtkMFRotationCoefficients::CONSTANT_METRIC
                                                 : vtkMFRotationCoefficients::THESIS;
    } else {
      return usage();
    }
  }
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(threads);

  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName(meshPath.c_str());
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputConnection(reader->GetOutputPort());
  metric->SetSourceToPreset();
  metric->SetPreset(vtkMFMetricField::PRESET_LAYERS_2D);
  metric->SetK(10.0);
  metric->Update();
  vtkUnstructuredGrid* mesh = metric->GetOutput();
  if (mesh->GetNumberOfCells() == 0) {
    std::fprintf(stderr, "could not read %s\n", meshPath.c_str());
    return 1;
  }
  std::printf("mesh %s: %lld points, %lld tets; metric layers2d k = 10; scheme %d, eps %g, "
              "%d threads (%s)\n",
              meshPath.c_str(),
              static_cast<long long>(mesh->GetNumberOfPoints()),
              static_cast<long long>(mesh->GetNumberOfCells()),
              scheme,
              eps,
              vtkSMPTools::GetEstimatedNumberOfThreads(),
              vtkSMPTools::GetBackend());
  std::printf("%5s %8s %10s %9s %12s %11s %10s %11s\n",
              "depth",
              "voxels",
              "segments",
              "wall_s",
              "segments/s",
              "tets/seg",
              "W/seg",
              "peak_MiB");
  for (int d = d0; d <= d1; ++d) {
    double best = 1e300;
    vtkNew<vtkMFRotationCoefficients> coefficients;
    coefficients->SetInputData(mesh);
    coefficients->SetDepth(d);
    coefficients->SetEpsilon(eps);
    coefficients->SetScheme(scheme);
    for (int r = 0; r < repeat; ++r) {
      coefficients->Modified();
      const auto t0 = std::chrono::steady_clock::now();
      coefficients->Update();
      const auto t1 = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
    }
    vtkImageData* image = coefficients->GetOutput();
    const long long n = 2LL << d;
    const long long voxels = n * n * n, segments = 3 * (n - 1) * n * n;
    vtkFieldData* fd = image->GetFieldData();
    const double tets = fd->GetArray("TetsVisited")->GetTuple1(0);
    const double evals = fd->GetArray("WEvaluations")->GetTuple1(0);
    std::printf("%5d %8lld %10lld %9.3f %12.0f %11.2f %10.2f %11.1f\n",
                d,
                voxels,
                segments,
                best,
                segments / best,
                tets / segments,
                evals / segments,
                peakMiB());
    std::fflush(stdout);
  }
  return 0;
}
