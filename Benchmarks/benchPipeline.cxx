// Benchmark (not a test): the whole pipeline on a tet mesh of the unit cube with the
// thesis's 2D-analogue metric (k = 10): metric (vtkMFMetricField), rotation coefficients
// (vtkMFRotationCoefficients), frame field (vtkMFFrameField, MBO with up to --steps diffusion
// steps per level) and singular curves (vtkMFSingularities). The target: depth 5 (64^3 voxels),
// 300 steps, under 10 s wall on the 2-core machine.
//
//   benchPipeline [--mesh FILE.mesh] [--depths D0 D1] [--steps N] [--preset NAME] [--k K]
//                 [--scheme NAME] [--threads N] [--single-level]
//                 [--identity-tolerance T] [--double-precision]
//
// Default mesh: Testing/Data/cubeM.mesh (21,877 tets; reading it is not timed), scheme
// mf::kDefaultConnectionScheme (recovered); --threads 0: all cores; --identity-tolerance: the
// frame field's IdentityTransportTolerance (default 0); --double-precision: SinglePrecision off
// (on by default, as in the filter).
// Per depth it prints the wall
// time of every stage and of the four together, the optimiser's iterations per level, the final
// energy, the singular curves, and the peak resident memory of that depth: the high-water mark is
// reset before each stage through /proc/self/clear_refs (Linux), so each figure is the stage's own
// peak, printed with the resident memory before and after it, next to
// vtkMFFrameField::EstimateMemory's estimate (what the memory refusal compares). CPU times
// (getrusage, all threads) are printed beside the wall times: on a loaded shared machine the wall
// time measures the other jobs too.
//
// Before the depths it measures the machine: a STREAM-like triad a = b + s c over 3 x 128 MiB on
// the same threads (24 bytes per element counted, as STREAM does), and one D(R) v applied from
// cached Euler phases (192 bytes per transport, the old optimiser's table) against one applied
// from the quaternion (32 bytes, what the optimiser reads), from ZYZ Euler angles (24 bytes, 3
// cos/sin pairs per application), from the quaternion four at a time in SIMD lanes
// (mf::applyWignerBatch, what --double-precision runs) and eight at a time in float lanes
// (mf::applyWignerBatchFloat, what the compact default runs), streaming over 2^20 transports.
// Per depth, the finest level's heat steps and projections are converted to bytes moved (the
// model in kHeatBytes...) and GB/s, to compare with the triad.
#include "benchCommon.h"

#include "vtkMFFrameField.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFSingularities.h"

#include "mfFrameLevels.h"
#include "mfParallel.h"
#include "mfRandom.h"
#include "mfRotation.h"
#include "mfSphericalHarmonics.h"
#include "mfWignerBatch.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

namespace {
bool failed(vtkAlgorithm* a)
{
  return a->GetErrorCode() != 0;
}

int usage()
{
  std::fprintf(stderr,
               "usage: benchPipeline [--mesh FILE.mesh] [--depths D0 D1] [--steps N] [--preset "
               "constant|layers2d|layers-iso|radial] [--k K] [--scheme NAME] "
               "[--threads N] [--single-level] [--identity-tolerance T] [--double-precision]\n");
  return 2;
}

// Bytes per voxel that one pass of the finest level moves through memory (read + written,
// counting each array once per pass: neighbours' values come from cache in the sweep; write
// allocation not counted, as in the triad), for the optimiser's layout (mfFrameOptimizer.cxx).
// Heat step start: reads x (72), the 3 own transports (96), link/mask/kind bytes (3); writes
// r, p (144). One CG iteration: Laplacian pass reads p (72), transports (96), 3 bytes, writes q
// (72); residual pass reads r, q (144), writes r (72); update pass reads x, p, r (216), writes
// x, p (144), 2 bytes. Projection: reads x (72), the rotation (32), 2 bytes; writes both (104).
// Those are the double path's; the compact default stores vectors (36) and rotations (16) in
// float, the transports stay double.
struct PassBytes
{
  double heatStart, cgIteration, projection;
};
PassBytes passBytes(bool singlePrecision)
{
  const double v = singlePrecision ? 36 : 72, rot = singlePrecision ? 16 : 32;
  return {v + 96 + 3 + 2 * v,
          (v + 96 + 3 + v) + (2 * v + v + 1) + (3 * v + 2 * v + 2),
          v + rot + 2 + v + rot};
}

// Best of 5 STREAM-like triads over 3 arrays of 2^24 doubles on the given threads, in GB/s.
double triadGBs(int threads)
{
  const long long n = 1LL << 24;
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const mf::ParallelFor pf = mf::threadParallelFor(threads);
  mf::BlockLoop blocks(pf, n);
  double best = 0;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t = std::chrono::steady_clock::now();
    blocks.run([&](long long lo, long long hi) {
      for (long long i = lo; i < hi; ++i)
        a[i] = b[i] + 3.0 * c[i];
    });
    best = std::max(best, 24.0 * n / bench::seconds(t) / 1e9);
  }
  return best + 0 * a[n / 2]; // keeps the stores
}

// CPU seconds of the calling thread (the loaded machine's other jobs do not count).
double threadSeconds()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Coupled pairs of a coefficients image (both voxels inside, PairValid) and how many of them
// have a transport the optimiser applies as a D(R) v (mf::isIdentityTransport at the given
// tolerance; twice per Laplacian).
void countTransports(vtkImageData* image, double tolerance, long long* links, long long* rotated)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* mask = image->GetPointData()->GetArray("Mask");
  vtkDataArray* valid = image->GetPointData()->GetArray("PairValid");
  const char* names[3] = {"RotationXPlus", "RotationYPlus", "RotationZPlus"};
  *links = *rotated = 0;
  const long long stride[3] = {1, dims[0], static_cast<long long>(dims[0]) * dims[1]};
  for (int a = 0; a < 3; ++a) {
    vtkDataArray* q = image->GetPointData()->GetArray(names[a]);
    for (long long v = 0; v < image->GetNumberOfPoints(); ++v) {
      const long long c = (v / stride[a]) % dims[a];
      if (c + 1 >= dims[a] || mask->GetComponent(v, 0) == 0 ||
          mask->GetComponent(v + stride[a], 0) == 0 || (valid && valid->GetComponent(v, a) == 0))
        continue;
      ++*links;
      double t[4];
      q->GetTuple(v, t);
      if (!mf::isIdentityTransport(Eigen::Quaterniond(t[0], t[1], t[2], t[3]),
                                   tolerance * tolerance))
        ++*rotated;
    }
  }
}

// CPU ns per D(R) v over 2^20 random transports (one thread): from cached phases, from
// quaternions, from ZYZ angles, from quaternions four at a time (mf::applyWignerBatch, in runs
// of 32 as the optimiser calls it, what the double path runs) and eight at a time in float lanes
// on float vectors (mf::applyWignerBatchFloat, what the compact default runs).
void wignerRates(double* cachedNs,
                 double* onTheFlyNs,
                 double* anglesNs,
                 double* batchNs,
                 double* floatNs,
                 double* pairNs)
{
  const int n = 1 << 20;
  mf::SplitMix rng(7);
  std::vector<Eigen::Quaterniond> q(n);
  std::vector<mf::WignerD> d(n);
  std::vector<Eigen::Vector3d> angles(n);
  std::vector<mf::SH9> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    q[i] = mf::randomRotation(rng);
    d[i] = mf::WignerD(q[i]);
    angles[i] = d[i].eulerAngles();
    x[i] = mf::frameSH(mf::randomRotation(rng));
  }
  std::vector<mf::WignerBatchItem> items(n);
  std::vector<Eigen::Matrix<float, 9, 1>> xf(n), yf(n);
  std::vector<mf::WignerBatchItemF> itemsF(n);
  for (int i = 0; i < n; ++i) {
    items[i] = {q[i].w(), q[i].x(), q[i].y(), q[i].z(), x[i].data(), y[i].data()};
    xf[i] = x[i].cast<float>();
    itemsF[i] = {q[i].w(), q[i].x(), q[i].y(), q[i].z(), xf[i].data(), yf[i].data()};
  }
  // The same 2^20 applications as 2^19 transports applied both ways (applyWignerPairsFloat, the
  // optimiser's x links): item 2i's rotation on vector 2i (transposed) and on vector 2i + 1.
  std::vector<mf::WignerPairItemF> pairsF(n / 2);
  for (int i = 0; i < n / 2; ++i)
    pairsF[i] = {itemsF[2 * i], xf[2 * i + 1].data(), yf[2 * i + 1].data()};
  double best[6] = {1e30, 1e30, 1e30, 1e30, 1e30, 1e30};
  for (int rep = 0; rep < 3; ++rep) {
    double t = threadSeconds();
    for (int i = 0; i < n; ++i)
      y[i] = d[i].apply(x[i]);
    best[0] = std::min(best[0], (threadSeconds() - t) / n * 1e9);
    t = threadSeconds();
    for (int i = 0; i < n; ++i)
      y[i] = mf::WignerD(q[i]).apply(x[i]);
    best[1] = std::min(best[1], (threadSeconds() - t) / n * 1e9);
    t = threadSeconds();
    for (int i = 0; i < n; ++i)
      y[i] = mf::WignerD::fromEulerAngles(angles[i]).apply(x[i]);
    best[2] = std::min(best[2], (threadSeconds() - t) / n * 1e9);
    t = threadSeconds();
    for (int i = 0; i < n; i += 32)
      mf::applyWignerBatch(items.data() + i, 32, false);
    best[3] = std::min(best[3], (threadSeconds() - t) / n * 1e9);
    t = threadSeconds();
    for (int i = 0; i < n; i += 32)
      mf::applyWignerBatchFloat(itemsF.data() + i, 32, false);
    best[4] = std::min(best[4], (threadSeconds() - t) / n * 1e9);
    t = threadSeconds();
    for (int i = 0; i < n / 2; i += 16)
      mf::applyWignerPairsFloat(pairsF.data() + i, 16);
    best[5] = std::min(best[5], (threadSeconds() - t) / n * 1e9);
  }
  *cachedNs = best[0] + 0 * y[n / 2][0];
  *onTheFlyNs = best[1];
  *anglesNs = best[2];
  *batchNs = best[3];
  *floatNs = best[4];
  *pairNs = best[5];
}

// Resident memory around one stage: before, the stage's own peak, after (MiB).
struct StageMemory
{
  double before = 0, peak = 0, after = 0;
  void start()
  {
    bench::resetPeak();
    this->before = bench::residentMiB();
  }
  void stop()
  {
    this->peak = bench::peakMiB();
    this->after = bench::residentMiB();
  }
};
} // namespace

int main(int argc, char** argv)
{
  bench::CommonOptions common(5, 6);
  int steps = 300, preset = vtkMFMetricField::PRESET_LAYERS_2D;
  double k = 10;
  bool singleLevel = false, singlePrecision = true;
  double identityTolerance = 0;
  const bool parsed = common.parse(argc, argv, [&](const std::string& a, bench::Arguments& args) {
    const char* v = nullptr;
    if (a == "--steps" && (v = args.next())) {
      steps = std::atoi(v);
    } else if (a == "--k" && (v = args.next())) {
      k = std::atof(v);
    } else if (a == "--identity-tolerance" && (v = args.next())) {
      identityTolerance = std::atof(v);
    } else if (a == "--single-level") {
      singleLevel = true;
    } else if (a == "--double-precision") {
      singlePrecision = false;
    } else if (a == "--single-precision") { // the default; kept for older command lines
      singlePrecision = true;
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
              "%d steps per level%s%s\n",
              common.mesh.c_str(),
              static_cast<long long>(mesh->GetNumberOfPoints()),
              static_cast<long long>(mesh->GetNumberOfCells()),
              preset,
              k,
              bench::schemeName(common.scheme),
              threadCount,
              steps,
              singleLevel ? ", single level" : ", coarse to fine",
              singlePrecision ? "" : ", double precision");

  const double triad = triadGBs(common.threads);
  double cachedNs = 0, onTheFlyNs = 0, anglesNs = 0, batchNs = 0, floatNs = 0, pairNs = 0;
  wignerRates(&cachedNs, &onTheFlyNs, &anglesNs, &batchNs, &floatNs, &pairNs);
  std::printf("machine: STREAM-like triad %.2f GB/s on %d threads; D(R) v (1 thread, 2^20 "
              "transports streamed, CPU time): %.1f ns from cached phases (192 B each), %.1f ns "
              "from the quaternion (32 B), %.1f ns from ZYZ angles (24 B), %.1f ns from the "
              "quaternion four at a time (%s, what --double-precision runs), %.1f ns eight at "
              "a time in float (what the compact default runs), %.1f ns in float pairs (both "
              "ways of one transport, the x links)\n",
              triad,
              threadCount,
              cachedNs,
              onTheFlyNs,
              anglesNs,
              batchNs,
              mf::wignerBatchUsesAvx2() ? "AVX2" : "SSE2",
              floatNs,
              pairNs);

  for (int depth = common.firstDepth; depth <= common.lastDepth; ++depth) {
    StageMemory mMetric, mCoefficients, mFrames, mSingular;
    mMetric.start();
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
    mMetric.stop();

    mCoefficients.start();
    auto t = std::chrono::steady_clock::now();
    vtkNew<vtkMFRotationCoefficients> coefficients;
    coefficients->SetInputData(metric->GetOutput());
    coefficients->SetDepth(depth);
    coefficients->SetScheme(common.scheme);
    bench::applyThreads(coefficients.Get(), common.threads);
    coefficients->Update();
    const double tCoefficients = bench::seconds(t);
    const double cCoefficients = bench::cpuSeconds();
    mCoefficients.stop();

    mFrames.start();
    t = std::chrono::steady_clock::now();
    vtkNew<vtkMFFrameField> frames;
    frames->SetInputData(coefficients->GetOutput());
    frames->SetBoundaryMeshData(metric->GetOutput());
    frames->SetMaximumIterations(steps);
    frames->SetCoarseToFine(!singleLevel);
    frames->SetIdentityTransportTolerance(identityTolerance);
    frames->SetSinglePrecision(singlePrecision);
    bench::applyThreads(frames.Get(), common.threads);
    frames->Update();
    const double tFrames = bench::seconds(t);
    const double cFrames = bench::cpuSeconds();
    mFrames.stop();
    if (failed(frames)) {
      std::printf("depth %d: the frame field failed\n", depth);
      return 1;
    }

    mSingular.start();
    t = std::chrono::steady_clock::now();
    vtkNew<vtkMFSingularities> singular;
    singular->SetInputData(frames->GetOutput());
    singular->Update();
    const double tSingular = bench::seconds(t);
    const double total = bench::seconds(start);
    const double cEnd = bench::cpuSeconds();
    mSingular.stop();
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
    const double peak = std::max({mMetric.peak, mCoefficients.peak, mFrames.peak, mSingular.peak});
    std::printf("depth %d (%lld voxels): wall: metric %.3f s, coefficients %.3f s, frames %.3f s, "
                "singularities %.3f s, total %.3f s; cpu (all threads): %.2f / %.2f / %.2f / %.2f, "
                "total %.2f s; peak memory %.0f MiB (%.0f B per voxel)\n"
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
                peak,
                peak * 1048576.0 / static_cast<double>(n),
                static_cast<int>(ff->GetArray("Iterations")->GetTuple1(0)),
                levels.c_str(),
                ff->GetArray("FinalEnergy")->GetTuple1(0),
                static_cast<int>(sf->GetArray("NumberOfCurves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("Valence3Curves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("Valence5Curves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("HalfTurnCurves")->GetTuple1(0)),
                static_cast<int>(sf->GetArray("OtherCurves")->GetTuple1(0)),
                sf->GetArray("TotalLength")->GetTuple1(0));
    std::printf("  memory MiB (resident before / stage peak / after): metric %.0f / %.0f / %.0f, "
                "coefficients %.0f / %.0f / %.0f, frames %.0f / %.0f / %.0f, singularities %.0f / "
                "%.0f / %.0f; estimate (vtkMFFrameField::EstimateMemory, with coefficients) %.0f "
                "MiB\n",
                mMetric.before,
                mMetric.peak,
                mMetric.after,
                mCoefficients.before,
                mCoefficients.peak,
                mCoefficients.after,
                mFrames.before,
                mFrames.peak,
                mFrames.after,
                mSingular.before,
                mSingular.peak,
                mSingular.after,
                vtkMFFrameField::EstimateMemory(static_cast<double>(n), true, singlePrecision));
    // The finest level's rates against the triad (voxels of the whole grid: masked ones are
    // swept too).
    const vtkIdType f = li->GetNumberOfTuples() - 1;
    vtkDataArray* lcg = ff->GetArray("LevelCGIterations");
    vtkDataArray* lh = ff->GetArray("LevelHeatSeconds");
    vtkDataArray* lp = ff->GetArray("LevelProjectionSeconds");
    vtkDataArray* lsp = ff->GetArray("LevelSettledProjections");
    vtkDataArray* lcp = ff->GetArray("LevelColdProjections");
    long long links = 0, rotated = 0;
    countTransports(coefficients->GetOutput(), identityTolerance, &links, &rotated);
    std::printf("  transports: %lld coupled pairs, %lld (%.0f %%) not the identity: %.2f D(R) v "
                "per voxel per Laplacian\n",
                links,
                rotated,
                100.0 * static_cast<double>(rotated) / static_cast<double>(std::max(links, 1LL)),
                2.0 * static_cast<double>(rotated) / static_cast<double>(n));
    if (f >= 0 && lcg && lh && lp) {
      const PassBytes bytes = passBytes(singlePrecision);
      const double its = li->GetTuple1(f), cg = lcg->GetTuple1(f);
      const double heatBytes =
        static_cast<double>(n) * ((its + 1) * bytes.heatStart + cg * bytes.cgIteration);
      const double projectionBytes = static_cast<double>(n) * its * bytes.projection;
      std::printf(
        "  finest level: %d iterations, %d CG iterations; heat steps %.2f s wall, %.0f "
        "B per voxel per CG iteration, %.2f GB/s (%.0f %% of the triad); projections "
        "%.2f s wall, %.3f us per voxel per iteration, %.2f GB/s; %.1f %% of voxels x "
        "iterations started at an accepted point, %.1f %% fell back to the seeds\n",
        static_cast<int>(its),
        static_cast<int>(cg),
        lh->GetTuple1(f),
        bytes.cgIteration,
        heatBytes / std::max(lh->GetTuple1(f), 1e-9) / 1e9,
        100.0 * heatBytes / std::max(lh->GetTuple1(f), 1e-9) / 1e9 / triad,
        lp->GetTuple1(f),
        lp->GetTuple1(f) / std::max(its, 1.0) / static_cast<double>(n) * 1e6,
        projectionBytes / std::max(lp->GetTuple1(f), 1e-9) / 1e9,
        lsp ? 100.0 * lsp->GetTuple1(f) / std::max(its * static_cast<double>(n), 1.0) : 0.0,
        lcp ? 100.0 * lcp->GetTuple1(f) / std::max(its * static_cast<double>(n), 1.0) : 0.0);
      // The same from the CPU seconds (all threads), which a loaded machine does not inflate:
      // GB/s as if the threads had run without pause (bytes / (CPU s / threads)).
      vtkDataArray* lhc = ff->GetArray("LevelHeatCPUSeconds");
      vtkDataArray* lpc = ff->GetArray("LevelProjectionCPUSeconds");
      if (lhc && lpc) {
        const double hc = std::max(lhc->GetTuple1(f), 1e-9), pc = std::max(lpc->GetTuple1(f), 1e-9);
        const double perVoxelIteration = static_cast<double>(n) * std::max(its, 1.0);
        std::printf("  finest level, CPU (all threads): heat steps %.2f s, %.0f ns per voxel per "
                    "iteration for %.0f B moved, %.2f GB/s on %d threads' CPU time (%.0f %% of "
                    "the triad); projections %.2f s, %.0f ns per voxel per iteration for %.0f B, "
                    "%.2f GB/s\n",
                    hc,
                    hc / perVoxelIteration * 1e9,
                    heatBytes / perVoxelIteration,
                    heatBytes / (hc / threadCount) / 1e9,
                    threadCount,
                    100.0 * heatBytes / (hc / threadCount) / 1e9 / triad,
                    pc,
                    pc / perVoxelIteration * 1e9,
                    bytes.projection,
                    projectionBytes / (pc / threadCount) / 1e9);
      }
    }
    std::fflush(stdout);
  }
  return 0;
}
