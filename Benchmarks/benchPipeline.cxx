// Benchmark (not a test): the whole pipeline on a tet mesh of the unit cube with the
// thesis's 2D-analogue metric (k = 10): metric (vtkMFMetricField), rotation coefficients
// (vtkMFRotationCoefficients), frame field (vtkMFFrameField, MBO with up to --steps diffusion
// steps per level) and singular curves (vtkMFSingularities). The target: depth 5 (64^3 voxels),
// 300 steps, under 10 s wall on the 2-core machine.
//
//   benchPipeline [--mesh FILE.mesh] [--depths D0 D1] [--steps N] [--preset NAME] [--k K]
//                 [--scheme thesis|recovered|constant] [--threads N] [--single-level]
//
// Default mesh: Testing/Data/cubeM.mesh (21,877 tets; reading it is not timed), scheme
// mf::kDefaultConnectionScheme (recovered); --threads 0: all cores. Per depth it prints the wall
// time of every stage and of the four together, the optimiser's iterations per level, the final
// energy, the singular curves, and the peak resident memory of that depth: the high-water mark is
// reset before each depth through /proc/self/clear_refs (Linux), so each figure is the depth's own
// peak. CPU times (getrusage, all threads) are printed beside the wall times: on a loaded shared
// machine the wall time measures the other jobs too.
#include "benchCommon.h"

#include "vtkMFFrameField.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFSingularities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {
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
  bench::CommonOptions common(5, 6);
  int steps = 300, preset = vtkMFMetricField::PRESET_LAYERS_2D;
  double k = 10;
  bool singleLevel = false;
  const bool parsed = common.parse(argc, argv, [&](const std::string& a, bench::Arguments& args) {
    const char* v = nullptr;
    if (a == "--steps" && (v = args.next())) {
      steps = std::atoi(v);
    } else if (a == "--k" && (v = args.next())) {
      k = std::atof(v);
    } else if (a == "--single-level") {
      singleLevel = true;
    } else if (a == "--preset" && (v = args.next())) {
      const std::string p = v;
      preset = p == "constant"     ? vtkMFMetricField::PRESET_CONSTANT
               : p == "layers2d"   ? vtkMFMetricField::PRESET_LAYERS_2D
               : p == "layers-iso" ? vtkMFMetricField::PRESET_LAYERS_ISOTROPIC
               : p == "radial"     ? vtkMFMetricField::PRESET_RADIAL
                                   : -1;
      return preset >= 0;
    } else {
      return false;
    }
    return true;
  });
  if (!parsed)
    return usage();
  if (common.firstDepth < 0 || common.lastDepth < common.firstDepth || common.lastDepth > 8 ||
      steps < 1)
    return usage();
  const int threadCount = bench::setUpThreads(common.threads);

  vtkSmartPointer<vtkUnstructuredGrid> mesh = bench::readMesh(common.mesh);
  if (!mesh)
    return 1;
  std::printf("mesh %s: %lld points, %lld tets; preset %d, k = %g, scheme %s, %d "
              "threads, up to "
              "%d steps per level%s\n",
              common.mesh.c_str(),
              static_cast<long long>(mesh->GetNumberOfPoints()),
              static_cast<long long>(mesh->GetNumberOfCells()),
              preset,
              k,
              bench::schemeName(common.scheme),
              threadCount,
              steps,
              singleLevel ? ", single level" : ", coarse to fine");

  for (int depth = common.firstDepth; depth <= common.lastDepth; ++depth) {
    bench::resetPeak();
    const double cpu0 = bench::cpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    vtkNew<vtkMFMetricField> metric;
    metric->SetInputData(mesh);
    metric->SetSourceToPreset();
    metric->SetPreset(preset);
    metric->SetK(k);
    metric->Update();
    const double tMetric = bench::seconds(start);
    const double cMetric = bench::cpuSeconds();

    auto t = std::chrono::steady_clock::now();
    vtkNew<vtkMFRotationCoefficients> coefficients;
    coefficients->SetInputData(metric->GetOutput());
    coefficients->SetDepth(depth);
    coefficients->SetScheme(common.scheme);
    bench::applyThreads(coefficients.Get(), common.threads);
    coefficients->Update();
    const double tCoefficients = bench::seconds(t);
    const double cCoefficients = bench::cpuSeconds();

    t = std::chrono::steady_clock::now();
    vtkNew<vtkMFFrameField> frames;
    frames->SetInputData(coefficients->GetOutput());
    frames->SetBoundaryMeshData(metric->GetOutput());
    frames->SetMaximumIterations(steps);
    frames->SetCoarseToFine(!singleLevel);
    bench::applyThreads(frames.Get(), common.threads);
    frames->Update();
    const double tFrames = bench::seconds(t);
    const double cFrames = bench::cpuSeconds();

    t = std::chrono::steady_clock::now();
    vtkNew<vtkMFSingularities> singular;
    singular->SetInputData(frames->GetOutput());
    singular->Update();
    const double tSingular = bench::seconds(t);
    const double total = bench::seconds(start);
    const double cEnd = bench::cpuSeconds();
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
                "valence 5, %d half-turn, %d other), total length %.4f\n",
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
                bench::peakMiB(),
                static_cast<int>(ff->GetArray("Iterations")->GetTuple1(0)),
                levels.c_str(),
                ff->GetArray("FinalEnergy")->GetTuple1(0),
                static_cast<int>(sf->GetArray("NumberOfCurves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("Valence3Curves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("Valence5Curves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("HalfTurnCurves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("OtherCurves")->GetTuple1(0)),
                sf->GetArray("TotalLength")->GetTuple1(0));
    std::fflush(stdout);
  }
  return 0;
}
