// metricfields run: the whole pipeline (mesh, metric, coefficients, frames, singularities) with
// every stage's output written to a folder and a one-line summary. Each step is set up by the
// same function as its stage subcommand (mfcliSteps.h), so `run` computes what the stage-by-stage
// commands compute from the same options.
#include "mfcli.h"
#include "mfcliFramesFile.h"
#include "mfcliOptions.h"
#include "mfcliProvenance.h"
#include "mfcliRunFolder.h"
#include "mfcliSteps.h"
#include "mfcliSummary.h"

#include "vtkMFAdaptiveFrameField.h"
#include "vtkMFFrameField.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFSingularities.h"
#include "vtkMFTetrahedralize.h"
#include "vtkMFVoxelLayout.h"

#include "mfError.h"
#include "mfInputFile.h"
#include "mfVoxelLayout.h"

#include "vtkAlgorithm.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace {
// The filters of the pipeline, all set from the options before any of them runs, so that a bad
// option is refused before the meshing starts.
struct Pipeline
{
  vtkNew<vtkMFTetrahedralize> mesher;
  vtkNew<vtkMFMetricField> metric;
  vtkNew<vtkMFRotationCoefficients> coefficients;
  vtkNew<vtkMFFrameField> frames;
  vtkNew<vtkMFSingularities> singularities;
  vtkNew<vtkMFAdaptiveFrameField> adaptive;
};

// The uniform pipeline's own output option (the octree writes no coefficients image).
const mfcli::Option kNoIntermediates = {
  "--no-intermediates",
  0,
  "",
  "no coefficients.vti (frames.vti then holds the transports, for `singularities`)"};

bool isMeshFile(const std::string& path)
{
  const std::string ext = mfcli::extension(path);
  return ext == ".vtu" || ext == ".vtk" || ext == ".mesh";
}

// The octree pipeline takes only --depth, --scheme, --cell-metric, --eps, --steps, --max-memory and
// --max-normal-blend (the same boundary-normal rule for leaves as for voxels) of the uniform one's
// solve options, and the uniform one none of the octree's: a given option that
// would be ignored is refused, so that no run silently differs from what its command line asks
// for. The uniform-only options are those of the steps the octree replaces (the grid layout,
// frames, singularities), read from their option blocks so that a new option is covered.
void refuseInapplicable(const mfcli::Arguments& args)
{
  const bool adaptive = args.has("--adaptive");
  for (const mfcli::Option& o : mfcli::adaptiveOptions()) {
    if (!adaptive && o.name != "--adaptive" && args.has(o.name))
      throw mfcli::UsageError(o.name + " applies to the octree only: add --adaptive");
  }
  if (!adaptive)
    return;
  const std::vector<mfcli::Option> uniform = mfcli::join({mfcli::voxelLayoutOptions(),
                                                          mfcli::frameOptions(),
                                                          mfcli::singularityOptions(),
                                                          {kNoIntermediates}});
  for (const mfcli::Option& o : uniform) {
    if (o.name != "--steps" && o.name != "--max-normal-blend" && o.name != "--max-memory" &&
        args.has(o.name))
      throw mfcli::UsageError(o.name +
                              " applies to the uniform grid only; --adaptive does not use it");
  }
}

void configure(const mfcli::Arguments& args, Pipeline& p)
{
  refuseInapplicable(args);
  if (args.has("--box") == !args.positional.empty()) {
    throw mfcli::UsageError("give either --box X0 Y0 Z0 X1 Y1 Z1 or one mesh / surface file");
  }
  if (!args.has("--box")) {
    args.expectPositional(1, "a mesh (.vtu, .vtk, .mesh) or a closed surface");
    // A tet mesh is used as it is: TetGen's options would be ignored.
    for (const char* name : {"--max-volume", "--quality"}) {
      if (isMeshFile(args.positional[0]) && args.has(name))
        throw mfcli::UsageError(std::string(name) +
                                " applies to --box or a surface (TetGen); the tet mesh '" +
                                args.positional[0] + "' is used as it is");
    }
  }
  args.required("--preset"); // the one metric source of `run`
  mfcli::configureMetric(args, p.metric);
  if (args.has("--adaptive")) {
    mfcli::configureAdaptive(args, p.adaptive);
    mfcli::configureMesher(args, p.mesher);
    return;
  }
  if (!args.has("--depth") && !args.has("--voxel-size")) {
    throw mfcli::UsageError("--depth D is required, between 0 and 10 (2^(D+1) voxels along the "
                            "longest side), or --voxel-size H");
  }
  mfcli::configureCoefficients(args, p.coefficients);
  p.frames->SetDepth(p.coefficients->GetDepth()); // for the memory estimate
  mfcli::configureFrames(args, p.frames);
  mfcli::configureSingularities(args, p.singularities);
  mfcli::configureMesher(args, p.mesher);
}

// 1. mesh: a mesh file as it is, else TetGen on the box or the surface.
vtkSmartPointer<vtkUnstructuredGrid> meshStep(const mfcli::Arguments& args, Pipeline& p)
{
  if (!args.has("--box")) {
    const std::string& input = args.positional[0];
    if (isMeshFile(input)) {
      return mfcli::readMesh(input);
    }
    p.mesher->SetInputData(mfcli::readSurface(input));
  }
  mfcli::update(p.mesher, "meshing");
  return p.mesher->GetOutput();
}

// The grid the coefficients will lay over a mesh of bounding box `bounds` (or their --bounds).
mf::VoxelGrid plannedGrid(Pipeline& p, const double bounds[6])
{
  vtkMFRotationCoefficients* c = p.coefficients;
  std::array<double, 6> box;
  std::copy(bounds, bounds + 6, box.begin());
  if (c->GetUseCustomBounds())
    std::copy(c->GetBounds(), c->GetBounds() + 6, box.begin());
  try {
    return mf::layVoxelGrid(box, mfvtk::voxelLayoutOf(c));
  } catch (const mf::InputError& e) {
    throw mfcli::Failure(e.what());
  }
}

// The bounding box of the input, without meshing it (--dry-run): the --box, the mesh file's
// points, or the surface's (the tets of a surface fill it).
std::array<double, 6> inputBounds(const mfcli::Arguments& args)
{
  std::array<double, 6> box;
  if (args.has("--box")) {
    const std::vector<double> b = args.reals("--box");
    box = {{b[0], b[3], b[1], b[4], b[2], b[5]}};
  } else if (isMeshFile(args.positional[0])) {
    mfcli::readMesh(args.positional[0])->GetBounds(box.data());
  } else {
    mfcli::readSurface(args.positional[0])->GetBounds(box.data());
  }
  return box;
}

std::string gridWords(const mf::VoxelGrid& g)
{
  std::ostringstream s;
  s << g.dims[0] << " x " << g.dims[1] << " x " << g.dims[2] << " = " << g.voxelCount()
    << " voxels";
  return s.str();
}

// The memory limit's words in a message: the given --max-memory or the default.
std::string limitWords(double given)
{
  std::ostringstream s;
  if (given > 0)
    s << "--max-memory " << given << " MiB";
  else
    s << "the limit of " << std::lround(mf::defaultMemoryLimit() / (1024.0 * 1024.0))
      << " MiB (3/4 of the RAM; --max-memory sets it)";
  return s.str();
}

// Refuses before anything is computed a grid that a later stage would refuse: more voxels than
// the coefficients accept, or more memory than the limit the frame filter applies (--max-memory,
// else 3/4 of the RAM), so that --dry-run says what the run will do.
void checkMemory(Pipeline& p, const mf::VoxelGrid& grid)
{
  const double voxels = static_cast<double>(grid.voxelCount());
  const double cap = static_cast<double>(p.coefficients->GetMaximumNumberOfVoxels());
  if (voxels > cap) {
    std::ostringstream msg;
    msg << "the grid " << gridWords(grid) << " has more than the " << std::llround(cap)
        << " voxels the coefficients accept (MaximumNumberOfVoxels): use a smaller --depth or a "
           "larger --voxel-size";
    throw mfcli::Failure(msg.str());
  }
  const double need = vtkMFFrameField::EstimateMemory(voxels, true, p.frames->GetSinglePrecision());
  const double given = p.frames->GetMaximumMemory();
  const double limit = given > 0 ? given : mf::defaultMemoryLimit() / (1024.0 * 1024.0);
  if (need > limit) {
    std::ostringstream msg;
    msg << "the grid " << gridWords(grid) << " needs about " << std::lround(need)
        << " MiB, more than " << limitWords(given);
    throw mfcli::Failure(msg.str());
  }
}

// --dry-run: the estimate checkMemory and the frame filter compare with the limit.
std::string dryRun(Pipeline& p, const mf::VoxelGrid& grid)
{
  const double voxels = static_cast<double>(grid.voxelCount());
  std::ostringstream s;
  s << "run --dry-run: ";
  if (p.coefficients->GetVoxelSize() > 0)
    s << "voxel size " << p.coefficients->GetVoxelSize();
  else
    s << "depth " << p.coefficients->GetDepth();
  s << ": " << gridWords(grid) << " (spacing " << grid.spacing[0] << " " << grid.spacing[1] << " "
    << grid.spacing[2] << "), estimated peak memory "
    << std::lround(vtkMFFrameField::EstimateMemory(voxels, true, p.frames->GetSinglePrecision()))
    << " MiB";
  if (p.frames->GetMaximumMemory() > 0)
    s << " (--max-memory " << p.frames->GetMaximumMemory() << " MiB)";
  else
    s << " (limit " << std::lround(mf::defaultMemoryLimit() / (1024.0 * 1024.0))
      << " MiB, 3/4 of the RAM)";
  s << "; nothing computed";
  return s.str();
}

// run --adaptive: the size of the octree, counted on its coarse levels before any fine one is
// allocated (vtkMFAdaptiveFrameField::EstimateSize); refused (Failure) above the memory limit.
// Returns the --dry-run line.
std::string checkAdaptiveMemory(Pipeline& p, vtkUnstructuredGrid* withMetric)
{
  vtkMFAdaptiveFrameField* a = p.adaptive;
  a->SetInputData(withMetric);
  if (!a->EstimateSize(withMetric))
    throw mfcli::Failure("run --adaptive: the size of the octree cannot be estimated");
  std::ostringstream leaves;
  leaves << "an estimated " << std::llround(a->GetEstimatedLeaves()) << " leaves";
  if (a->GetEstimateLacksSingularBand())
    leaves << " without the singular criterion's band (known after the first pass; checked again "
              "then)";
  if (a->GetEstimatedFirstPassLeaves() > 0)
    leaves << ", " << std::llround(a->GetEstimatedFirstPassLeaves()) << " in the first pass";
  const double need = a->GetEstimatedMemory();
  const double given = a->GetMaximumMemory();
  const double limit = given > 0 ? given : mf::defaultMemoryLimit() / (1024.0 * 1024.0);
  if (need > limit) {
    std::ostringstream msg;
    msg << "the octree of --adaptive --depth " << a->GetDepth() << " has " << leaves.str()
        << " and needs about " << std::llround(need) << " MiB, more than " << limitWords(given)
        << ": use a smaller --depth, fewer or shallower criteria, or a smaller --resample-depth";
    throw mfcli::Failure(msg.str());
  }
  std::ostringstream s;
  s << "run --adaptive --dry-run: depth " << a->GetDepth() << ": " << leaves.str() << ", "
    << std::llround(a->GetEstimatedResampledVoxels()) << " resampled voxels, estimated peak memory "
    << std::llround(need) << " MiB (" << (given > 0 ? "--max-memory " : "limit ")
    << std::llround(limit) << " MiB" << (given > 0 ? "" : ", 3/4 of the RAM")
    << "); meshed and the metric assigned, nothing solved";
  return s.str();
}

// Wall and CPU time of each stage, split into computing and writing its file (--timings: the
// folder's fsynced temporary and the manifest's hash; the commit's renames and manifest on a row
// of their own), so that the I/O share of a run stays visible. The CPU time (all threads) tells on
// a loaded machine what the stage costs: writing is single-threaded, so there its CPU time is its
// idle wall time. A background write counts on its stage's row only for its setup on this
// thread, and on the "wait" row for the time the run waited for it before the commit; its own
// wall and CPU time (overlapping the later stages, whose CPU column includes it) are listed below
// the table.
class StageTimes
{
public:
  /// The time since the last mark was stage `stage`'s computation.
  void computed(const std::string& stage)
  {
    this->rows.push_back({stage, this->lap(), {0.0, 0.0}});
  }
  /// Writes `data` as the run folder's file `name`: adds to the last stage's write time.
  void write(mfcli::RunFolder& folder, vtkDataObject* data, const std::string& name)
  {
    folder.write(data, name);
    this->rows.back().write += this->lap();
  }
  /// Starts writing `image` as the run folder's file `name` on a worker thread.
  void writeInBackground(mfcli::RunFolder& folder, vtkImageData* image, const std::string& name)
  {
    folder.writeInBackground(image, name);
    this->rows.back().write += this->lap();
  }
  /// Waits for the folder's background writes (the "wait" row).
  void waited(mfcli::RunFolder& folder)
  {
    folder.finish();
    this->rows.push_back({"wait", {0.0, 0.0}, this->lap()});
    this->background = folder.backgroundTimes();
  }
  /// The time since the last mark was the folder's commit (renames, manifest).
  void committed() { this->rows.push_back({"commit", {0.0, 0.0}, this->lap()}); }
  double wall() const { return seconds(this->start, Clock::now()); }
  std::string table() const
  {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3)
      << "stage             compute     write  (cpu: compute     write)\n";
    Lap compute, write;
    const auto row = [&s](const std::string& name, const Lap& c, const Lap& w) {
      s << std::left << std::setw(14) << name << std::right << std::setw(10) << c.wall << " s"
        << std::setw(8) << w.wall << " s" << std::setw(15) << c.cpu << " s" << std::setw(8) << w.cpu
        << " s\n";
    };
    for (const Row& r : this->rows) {
      row(r.stage, r.compute, r.write);
      compute += r.compute;
      write += r.write;
    }
    row("total", compute, write);
    const double wall = this->wall();
    for (const mfcli::RunFolder::BackgroundTime& b : this->background) {
      s << "in the background: " << std::left << std::setw(18) << b.name << std::right
        << std::setprecision(3) << b.wall << " s (cpu " << b.cpu << " s)\n";
    }
    s << "wall " << wall << " s, writing " << std::setprecision(1)
      << (wall > 0 ? 100.0 * write.wall / wall : 0.0) << " % of it";
    return s.str();
  }

private:
  using Clock = std::chrono::steady_clock;
  struct Lap
  {
    double wall = 0, cpu = 0;
    Lap& operator+=(const Lap& o)
    {
      this->wall += o.wall;
      this->cpu += o.cpu;
      return *this;
    }
  };
  struct Row
  {
    std::string stage;
    Lap compute, write;
  };
  static double seconds(Clock::time_point a, Clock::time_point b)
  {
    return std::chrono::duration<double>(b - a).count();
  }
  static double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
  Lap lap()
  {
    const Clock::time_point now = Clock::now();
    const double cpu = cpuSeconds();
    const Lap l{seconds(this->last, now), cpu - this->lastCpu};
    this->last = now;
    this->lastCpu = cpu;
    return l;
  }
  Clock::time_point start = Clock::now(), last = start;
  double lastCpu = cpuSeconds();
  std::vector<Row> rows;
  std::vector<mfcli::RunFolder::BackgroundTime> background;
};

// Runs a step's filter as stage `stage` and stamps its output with the mesh it derives from;
// returns the output as a T.
template<typename T>
T* step(vtkAlgorithm* filter,
        const std::string& stage,
        const mfcli::MeshStamp& mesh,
        StageTimes& times)
{
  mfcli::update(filter, stage);
  T* output = T::SafeDownCast(filter->GetOutputDataObject(0));
  mfcli::stamp(output, mesh);
  times.computed(stage);
  return output;
}

// run --adaptive after the metric: the octree's leaves, the field resampled to a uniform grid
// and the singular graph, from one filter.
std::string adaptiveSteps(const mfcli::Arguments& args,
                          Pipeline& p,
                          const mfcli::MeshStamp& stamp,
                          mfcli::RunFolder& folder,
                          StageTimes& times)
{
  // The input is set by checkAdaptiveMemory: setting it again would make the filter count the
  // tree again.
  vtkUnstructuredGrid* leaves = step<vtkUnstructuredGrid>(p.adaptive, "adaptive", stamp, times);
  vtkImageData* image = p.adaptive->GetResampledOutput();
  vtkPolyData* curves = p.adaptive->GetSingularGraphOutput();
  mfcli::stamp(image, stamp);
  mfcli::stamp(curves, stamp);
  times.write(folder, leaves, "leaves.vtu");
  times.write(folder, mfcli::framesForFile(image), "frames.vti");
  times.write(folder, curves, "singularities.vtp");
  folder.commit("run", args, stamp);
  times.committed();
  if (args.has("--timings")) {
    std::ostringstream a;
    a << std::fixed << std::setprecision(3) << "adaptive: refine "
      << mfcli::fieldValue(leaves, "RefineSeconds") << " s, coefficients and MBO "
      << mfcli::fieldValue(leaves, "SolveSeconds") << " s, singular graph "
      << mfcli::fieldValue(leaves, "SingularSeconds") << " s";
    mfcli::info(times.table() + "\n" + a.str());
  }
  std::ostringstream s;
  s << "run --adaptive: " << std::llround(mfcli::fieldValue(leaves, "Leaves")) << " leaves ("
    << leaves->GetNumberOfCells() << " inside), " << mfcli::fieldValue(leaves, "Iterations")
    << " iterations, final energy " << mfcli::fieldValue(leaves, "FinalEnergy") << ", "
    << mfcli::curveSummary(curves) << ", wall " << std::fixed << std::setprecision(2)
    << times.wall() << " s -> " << args.required("-o");
  return s.str();
}

std::string runPipeline(const mfcli::Arguments& args)
{
  StageTimes times;
  if (!args.has("--dry-run"))
    args.required("-o");
  Pipeline p;
  configure(args, p);
  // Found only when the folder is made, after the meshing; a dry run that exits 0 is a run that
  // will start.
  if (args.has("-o"))
    mfcli::refuseNonFolder(args.string("-o"));
  const bool adaptive = args.has("--adaptive");
  if (args.has("--dry-run") && !adaptive) {
    const std::array<double, 6> box = inputBounds(args);
    const mf::VoxelGrid grid = plannedGrid(p, box.data());
    checkMemory(p, grid);
    return dryRun(p, grid);
  }
  // A box's grid is known before meshing it; any other as soon as its tets are there.
  if (args.has("--box") && !adaptive)
    checkMemory(p, plannedGrid(p, inputBounds(args).data()));
  // The folder only once there is a mesh with its metric (and an octree's size is known): a
  // missing or bad input leaves nothing behind.
  const vtkSmartPointer<vtkUnstructuredGrid> mesh = meshStep(args, p);
  if (!adaptive)
    checkMemory(p, plannedGrid(p, mesh->GetBounds()));
  times.computed("mesh");

  // 2. metric
  p.metric->SetInputData(mesh);
  mfcli::update(p.metric, "metric");
  vtkUnstructuredGrid* withMetric = p.metric->GetOutput();
  const mfcli::MeshStamp stamp = mfcli::stampOf(withMetric);
  times.computed("metric");
  if (adaptive) {
    const std::string estimate = checkAdaptiveMemory(p, withMetric);
    if (args.has("--dry-run"))
      return estimate;
    times.computed("estimate");
  }
  const std::string outdir = args.required("-o");
  mfcli::RunFolder folder(outdir);
  const bool intermediates = !args.has("--no-intermediates");
  times.write(folder, withMetric, "mesh.vtu");
  if (adaptive)
    return adaptiveSteps(args, p, stamp, folder, times);

  // 3. coefficients
  p.coefficients->SetInputData(withMetric);
  vtkImageData* coefficients = step<vtkImageData>(p.coefficients, "coefficients", stamp, times);
  // --no-intermediates: the coefficients stay in memory only; mesh.vtu is still written, `export`
  // needs it.
  // coefficients.vti and frames.vti are written while the next stage computes (both only read
  // the images); the run waits for them before its commit.
  if (intermediates)
    times.writeInBackground(folder, coefficients, "coefficients.vti");

  // 4. frames (boundary normals from the mesh's boundary faces). The coefficient arrays go into
  // frames.vti only when coefficients.vti does not hold them (or with --all-arrays).
  p.frames->SetInputData(coefficients);
  p.frames->SetBoundaryMeshData(withMetric);
  if (!intermediates)
    p.frames->SetPassCoefficientArrays(true);
  vtkImageData* field = step<vtkImageData>(p.frames, "frames", stamp, times);
  times.writeInBackground(folder, mfcli::framesForFile(field), "frames.vti");
  // The sharp features that fixed frames, for checking the classification in ParaView.
  mfcli::stamp(p.frames->GetFeatureEdges(), stamp);
  times.write(folder, p.frames->GetFeatureEdges(), "features.vtp");

  // 5. singularities, with the transports from the coefficients
  p.singularities->SetInputData(field);
  p.singularities->SetCoefficientsData(coefficients);
  vtkPolyData* curves = step<vtkPolyData>(p.singularities, "singularities", stamp, times);
  times.write(folder, curves, "singularities.vtp");
  times.waited(folder);

  folder.commit("run", args, stamp);
  times.committed();
  if (args.has("--timings"))
    mfcli::info(times.table());
  std::ostringstream s;
  s << "run: " << field->GetNumberOfPoints() << " voxels (" << mfcli::insideVoxels(field)
    << " inside), " << mfcli::fieldValue(field, "Iterations") << " iterations, final energy "
    << mfcli::fieldValue(field, "FinalEnergy") << ", " << mfcli::curveSummary(curves) << ", wall "
    << std::fixed << std::setprecision(2) << times.wall() << " s -> " << outdir;
  return s.str();
}

std::vector<mfcli::Option> options()
{
  return mfcli::join({
    mfcli::meshOptions(),
    mfcli::presetOptions(),
    {
      {"--depth", 1, "D", "cubic voxels, 2^(D+1) along the longest side (or --voxel-size)"},
      mfcli::voxelLayoutOptions()[0],
      mfcli::voxelLayoutOptions()[1],
      mfcli::schemeOption(),
      mfcli::cellMetricOption(),
      mfcli::epsilonOption(),
    },
    mfcli::frameOptions(),
    mfcli::singularityOptions(),
    mfcli::adaptiveOptions(),
    {{"-o",
      1,
      "OUTDIR",
      "folder for mesh.vtu, coefficients.vti, frames.vti, features.vtp, singularities.vtp, "
      "manifest.json"},
     kNoIntermediates,
     {"--timings", 0, "", "print each stage's compute and write time"},
     {"--dry-run",
      0,
      "",
      "print the grid (--adaptive: the octree's estimated leaves) and its memory estimate and "
      "exit (no -o needed)"}},
  });
}

mfcli::Registrar registrar(
  {"run",
   "the whole pipeline: mesh, metric, coefficients, frames, singularities",
   "  metricfields run --box X0 Y0 Z0 X1 Y1 Z1 --preset P [--k K] --depth D [--steps N] -o OUTDIR\n"
   "  metricfields run MESH|SURFACE --preset P [--k K] --depth D [--steps N] -o OUTDIR\n"
   "  (--voxel-size H instead of --depth D: cubic voxels of edge H; --stretched: 2^(D+1) voxels\n"
   "  along every axis, the grids before cubic voxels)\n"
   "  metricfields run MESH|SURFACE --preset P --adaptive --depth D [--boundary-depth D]\n"
   "      [--interior-depth D] [--metric-depth D] [--holonomy-depth D] [--singular-depth D]\n"
   "      -o OUTDIR\n"
   "  (add --no-intermediates to skip coefficients.vti, --timings for the stage times)",
   options(),
   runPipeline});
} // namespace
