// metricfields run: the whole pipeline (mesh, metric, coefficients, frames, singularities) with
// every stage's output written to a folder and a one-line summary. Each step is set up by the
// same function as its stage subcommand (mfcliSteps.h), so `run` computes what the stage-by-stage
// commands compute from the same options.
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliProvenance.h"
#include "mfcliRunFolder.h"
#include "mfcliSteps.h"
#include "mfcliSummary.h"

#include "vtkMFFrameField.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFSingularities.h"
#include "vtkMFTetrahedralize.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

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
};

bool isMeshFile(const std::string& path)
{
  const std::string ext = mfcli::extension(path);
  return ext == ".vtu" || ext == ".vtk" || ext == ".mesh";
}

void configure(const mfcli::Arguments& args, Pipeline& p)
{
  if (args.has("--box") == !args.positional.empty()) {
    throw mfcli::UsageError("give either --box X0 Y0 Z0 X1 Y1 Z1 or one mesh / surface file");
  }
  if (!args.has("--box")) {
    args.expectPositional(1, "a mesh (.vtu, .vtk, .mesh) or a closed surface");
  }
  args.required("--preset"); // the one metric source of `run`
  mfcli::configureMetric(args, p.metric);
  if (!args.has("--depth")) {
    throw mfcli::UsageError("--depth D is required, between 0 and 10 (2^(D+1) voxels per axis)");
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

// Refuses before the coefficients allocate anything if the whole pipeline cannot fit.
void checkMemory(Pipeline& p)
{
  const int depth = p.coefficients->GetDepth();
  const double voxels = std::pow(8.0, static_cast<double>(depth + 1));
  const double need = vtkMFFrameField::EstimateMemory(voxels, true);
  const double limit = p.frames->GetMaximumMemory();
  if (limit > 0 && need > limit) {
    std::ostringstream msg;
    msg << "depth " << depth << " needs about " << std::lround(need)
        << " MiB, more than --max-memory " << limit << " MiB";
    throw mfcli::Failure(msg.str());
  }
}

// --dry-run: the estimate checkMemory and the frame filter compare with the limit.
std::string dryRun(Pipeline& p)
{
  const int depth = p.coefficients->GetDepth();
  const double voxels = std::pow(8.0, static_cast<double>(depth + 1));
  std::ostringstream s;
  s << "run --dry-run: depth " << depth << " = " << std::llround(voxels)
    << " voxels, estimated peak memory "
    << std::lround(vtkMFFrameField::EstimateMemory(voxels, true)) << " MiB";
  if (p.frames->GetMaximumMemory() > 0)
    s << " (--max-memory " << p.frames->GetMaximumMemory() << " MiB)";
  s << "; nothing computed";
  return s.str();
}

// Runs a step's filter, stamps its output with the mesh it derives from and writes it to the
// folder (committed at the end of the run); returns the output as a T.
template<typename T>
T* step(vtkAlgorithm* filter,
        const std::string& stage,
        const mfcli::MeshStamp& mesh,
        mfcli::RunFolder* folder,
        const std::string& name)
{
  mfcli::update(filter, stage);
  T* output = T::SafeDownCast(filter->GetOutputDataObject(0));
  mfcli::stamp(output, mesh);
  if (folder) {
    folder->write(output, name);
  }
  return output;
}

std::string runPipeline(const mfcli::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  if (!args.has("--dry-run"))
    args.required("-o");
  Pipeline p;
  configure(args, p);
  if (args.has("--dry-run")) {
    checkMemory(p);
    return dryRun(p);
  }
  // The folder only once there is a mesh: a missing or bad input leaves nothing behind.
  const vtkSmartPointer<vtkUnstructuredGrid> mesh = meshStep(args, p);
  const std::string outdir = args.required("-o");
  mfcli::RunFolder folder(outdir);

  // 2. metric
  p.metric->SetInputData(mesh);
  mfcli::update(p.metric, "metric");
  vtkUnstructuredGrid* withMetric = p.metric->GetOutput();
  const mfcli::MeshStamp stamp = mfcli::stampOf(withMetric);
  folder.write(withMetric, "mesh.vtu");

  // 3. coefficients
  checkMemory(p);
  p.coefficients->SetInputData(withMetric);
  // --no-intermediates: the coefficients stay in memory only (they are a third of the output and
  // only `frames` reads them back); mesh.vtu is still written, `export` needs it.
  vtkImageData* coefficients =
    step<vtkImageData>(p.coefficients,
                       "coefficients",
                       stamp,
                       args.has("--no-intermediates") ? nullptr : &folder,
                       "coefficients.vti");

  // 4. frames (boundary normals from the mesh's boundary faces)
  p.frames->SetInputData(coefficients);
  p.frames->SetBoundaryMeshData(withMetric);
  vtkImageData* field = step<vtkImageData>(p.frames, "frames", stamp, &folder, "frames.vti");

  // 5. singularities
  p.singularities->SetInputData(field);
  vtkPolyData* curves =
    step<vtkPolyData>(p.singularities, "singularities", stamp, &folder, "singularities.vtp");

  folder.commit("run", args, stamp);
  const double wall =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream s;
  s << "run: " << field->GetNumberOfPoints() << " voxels (" << mfcli::insideVoxels(field)
    << " inside), " << mfcli::fieldValue(field, "Iterations") << " iterations, final energy "
    << mfcli::fieldValue(field, "FinalEnergy") << ", " << mfcli::curveSummary(curves) << ", wall "
    << std::fixed << std::setprecision(2) << wall << " s -> " << outdir;
  return s.str();
}

std::vector<mfcli::Option> options()
{
  return mfcli::join({
    mfcli::meshOptions(),
    mfcli::presetOptions(),
    {
      {"--depth", 1, "D", "2^(D+1) voxels per axis (required)"},
      mfcli::schemeOption(),
      mfcli::epsilonOption(),
    },
    mfcli::frameOptions(),
    mfcli::singularityOptions(),
    {{"-o",
      1,
      "OUTDIR",
      "folder for mesh.vtu, coefficients.vti, frames.vti, singularities.vtp, manifest.json"},
     {"--no-intermediates", 0, "", "do not write coefficients.vti (frames and curves only)"},
     {"--dry-run", 0, "", "print the depth's memory estimate and exit (no -o needed)"}},
  });
}

mfcli::Registrar registrar(
  {"run",
   "the whole pipeline: mesh, metric, coefficients, frames, singularities",
   "  metricfields run --box X0 Y0 Z0 X1 Y1 Z1 --preset P [--k K] --depth D [--steps N] -o OUTDIR\n"
   "  metricfields run MESH|SURFACE --preset P [--k K] --depth D [--steps N] -o OUTDIR\n"
   "  (add --no-intermediates to skip coefficients.vti)",
   options(),
   runPipeline});
} // namespace
