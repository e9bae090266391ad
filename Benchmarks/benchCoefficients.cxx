// Benchmark (not a test): rotation coefficients on the unit cube with the thesis's 2D-analogue
// metric (k = 10), through vtkMFRotationCoefficients, for depths 3 to 6 (the target: depth 5,
// 64^3 voxels, about 786k segments, under 3 s wall on the 2-core machine).
//
//   benchCoefficients [--mesh FILE.mesh] [--depths D0 D1] [--threads N] [--scheme NAME]
//                     [--eps E] [--repeat R]
//
// Default mesh: Testing/Data/cubeM.mesh (TetGen -pq1.4a0.0001 on the unit cube, 21,877 tets);
// default scheme mf::kDefaultConnectionScheme (recovered); --threads 0: all cores.
// Per depth it prints the wall time of the filter's RequestData (best of --repeat runs), the
// segments per second, tets visited and W evaluations per segment, and the process's peak
// resident memory (VmHWM). Depths run in increasing order, so the high-water mark after each
// depth is that depth's peak (each grid is larger than all before it).
#include "benchCommon.h"

#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {
int usage()
{
  std::fprintf(stderr,
               "usage: benchCoefficients [--mesh FILE.mesh] [--depths D0 D1] "
               "[--threads N] [--scheme NAME] [--eps E] "
               "[--repeat R]\n");
  return 2;
}
} // namespace

int main(int argc, char** argv)
{
  bench::CommonOptions common(3, 6);
  int repeat = 1;
  double eps = 1e-6;
  const bool parsed = common.parse(argc, argv, [&](const std::string& a, bench::Arguments& args) {
    const char* v = nullptr;
    if (a == "--repeat" && (v = args.next())) {
      repeat = std::max(1, std::atoi(v));
    } else if (a == "--eps" && (v = args.next())) {
      eps = std::atof(v);
    } else {
      return false;
    }
    return true;
  });
  if (!parsed)
    return usage();
  const int threadCount = bench::setUpThreads(common.threads);

  auto input = bench::readMesh(common.mesh);
  if (!input)
    return 1;
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputData(input);
  metric->SetSourceToPreset();
  metric->SetPreset(vtkMFMetricField::PRESET_LAYERS_2D);
  metric->SetK(10.0);
  metric->Update();
  vtkUnstructuredGrid* mesh = metric->GetOutput();
  std::printf("mesh %s: %lld points, %lld tets; metric layers2d k = 10; scheme %s, eps %g, "
              "%d threads\n",
              common.mesh.c_str(),
              static_cast<long long>(mesh->GetNumberOfPoints()),
              static_cast<long long>(mesh->GetNumberOfCells()),
              bench::schemeName(common.scheme),
              eps,
              threadCount);
  std::printf("%5s %8s %10s %9s %12s %11s %10s %11s\n",
              "depth",
              "voxels",
              "segments",
              "wall_s",
              "segments/s",
              "tets/seg",
              "W/seg",
              "peak_MiB");
  for (int d = common.firstDepth; d <= common.lastDepth; ++d) {
    double best = 1e300;
    vtkNew<vtkMFRotationCoefficients> coefficients;
    coefficients->SetInputData(mesh);
    coefficients->SetDepth(d);
    coefficients->SetEpsilon(eps);
    coefficients->SetScheme(common.scheme);
    bench::applyThreads(coefficients.Get(), common.threads);
    for (int r = 0; r < repeat; ++r) {
      coefficients->Modified();
      const auto t0 = std::chrono::steady_clock::now();
      coefficients->Update();
      best = std::min(best, bench::seconds(t0));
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
                bench::peakMiB());
    std::fflush(stdout);
  }
  return 0;
}
