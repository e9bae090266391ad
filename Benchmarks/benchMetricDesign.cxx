// Benchmark (not a test): metric design and the curvature map on a tet mesh.
//
//   benchMetricDesign [--mesh FILE.mesh] [--threads N] [--repeat R]
//
// Constraints: the boundary at a fortieth of the bounding-box diagonal, the interior at an
// eighth (transition length a tenth of the diagonal). Prints, for the harmonic and the
// low-curvature design and for the curvature map (vtkMFMetricCurvature), the wall and CPU
// seconds of the filter (best of --repeat) and the process's peak resident memory (VmHWM).
#include "benchCommon.h"

#include "vtkMFMetricCurvature.h"
#include "vtkMFMetricDesign.h"

#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv)
{
  bench::CommonOptions common(0, 0);
  int repeat = 1;
  const bool parsed = common.parse(argc, argv, [&](const std::string& a, bench::Arguments& args) {
    const char* v = nullptr;
    if (a == "--repeat" && (v = args.next())) {
      repeat = std::max(1, std::atoi(v));
      return true;
    }
    return false;
  });
  if (!parsed) {
    std::fprintf(stderr,
                 "usage: benchMetricDesign [--mesh FILE.mesh] [--threads N] [--repeat R]\n");
    return 2;
  }
  const int threadCount = bench::setUpThreads(common.threads);
  auto input = bench::readMesh(common.mesh);
  if (!input)
    return 1;
  double b[6];
  input->GetBounds(b);
  const double diagonal = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                                    (b[5] - b[4]) * (b[5] - b[4]));
  std::printf("mesh %s: %lld points, %lld tets; boundary size %g, interior size %g; %d threads\n",
              common.mesh.c_str(),
              static_cast<long long>(input->GetNumberOfPoints()),
              static_cast<long long>(input->GetNumberOfCells()),
              diagonal / 40,
              diagonal / 8,
              threadCount);
  std::printf("%-16s %8s %8s %10s\n", "stage", "wall_s", "cpu_s", "peak_MiB");
  vtkNew<vtkMFMetricDesign> design;
  design->SetInputData(input);
  design->SetBoundarySize(diagonal / 40);
  design->SetInteriorSize(diagonal / 8);
  const auto time = [&](vtkAlgorithm* filter, const char* name) {
    double wall = 1e300, cpu = 1e300;
    for (int r = 0; r < repeat; ++r) {
      filter->Modified();
      const double c0 = bench::cpuSeconds();
      const auto t0 = std::chrono::steady_clock::now();
      filter->Update();
      wall = std::min(wall, bench::seconds(t0));
      cpu = std::min(cpu, bench::cpuSeconds() - c0);
    }
    std::printf("%-16s %8.3f %8.3f %10.1f\n", name, wall, cpu, bench::peakMiB());
    std::fflush(stdout);
  };
  design->SetModeToLowCurvature();
  time(design, "low-curvature");
  design->SetModeToHarmonic();
  time(design, "harmonic");
  vtkNew<vtkMFMetricCurvature> curvature;
  curvature->SetInputConnection(design->GetOutputPort());
  bench::applyThreads(curvature.Get(), common.threads);
  time(curvature, "curvature map");
  return 0;
}
