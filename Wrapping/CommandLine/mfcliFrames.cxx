// metricfields frames: the octahedral frame field in the metric (vtkMFFrameField), from a
// coefficients image or directly from a tet mesh with MetricSqrt.
#include "mfcli.h"
#include "mfcliFramesFile.h"
#include "mfcliOptions.h"
#include "mfcliProvenance.h"
#include "mfcliSteps.h"
#include "mfcliSummary.h"

#include "vtkMFFrameField.h"

#include "mfBoundarySurface.h"
#include "mfError.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

namespace mfcli {
std::vector<Option> frameOptions()
{
  // The defaults are the filter's.
  vtkNew<vtkMFFrameField> d;
  return {
    withDefault(
      "--steps", "N", "diffusion steps per grid level, at most", d->GetMaximumIterations()),
    withDefault(
      "--tau-mult", "T", "coarsest-level step tau = T / (lambda_1 s^E)", d->GetTauMultiplier()),
    withDefault("--tau-exp", "E", "schedule exponent", d->GetTauExponent()),
    withDefault(
      "--refine-tau", "R", "finer levels: tau = R / s^E in grid units", d->GetRefineTau()),
    withDefault(
      "--tolerance", "T", "early stop: relative energy or field change", d->GetRelativeTolerance()),
    withDefault("--feature-angle",
                "DEG",
                "sharp feature edges (fully fixed frames): faces' normals at least DEG apart",
                d->GetFeatureAngle()),
    withDefault("--rounding-width",
                "W",
                "roundings narrower than W (length) count as sharp: frames aligned with all their "
                "normals (0: off)",
                d->GetRoundingWidth()),
    {"--boundary-voxels",
     1,
     "crossing|neighbour",
     "boundary voxels: those the surface crosses (default) or with a masked neighbour"},
    withDefault("--max-normal-blend",
                "DEG",
                "off the features: the mean normal in the voxel if within DEG of the nearest "
                "triangle's, else that one (0: nearest, 90: mean)",
                d->GetMaximumNormalBlend()),
    {"--single-level", 0, "", "no coarse-to-fine (slower)"},
    {"--double-precision",
     0,
     "",
     "double work vectors and Frame/Rotation/SH arrays: about 40 % more memory, the field to its "
     "last bits (default: float storage, computing in double but D(R) v in float; docs/memory.md)"},
    {"--single-precision", 0, "", "float storage (the default; kept for older command lines)"},
    {"--random-start", 1, "SEED", "start from random frames (default: the identity)"},
    {"--max-memory",
     1,
     "MIB",
     "refuse grids (and octrees of run --adaptive) needing more (default: 3/4 of the RAM)"},
    {"--all-arrays",
     0,
     "",
     "the frames image also holds the coefficients' arrays (transports, PairValid, MetricSqrt)"},
  };
}

void configureFrames(const Arguments& args, vtkMFFrameField* filter)
{
  filter->SetMaximumIterations(steps(args, filter->GetMaximumIterations()));
  auto positive = [&](const char* name, double fallback) {
    const double v = args.real(name, fallback);
    if (!(v > 0) || v > 1e12) {
      throw UsageError(std::string(name) + " must be in (0, 1e12], got " + number(v));
    }
    return v;
  };
  filter->SetTauMultiplier(positive("--tau-mult", filter->GetTauMultiplier()));
  filter->SetRefineTau(positive("--refine-tau", filter->GetRefineTau()));
  const double exponent = args.real("--tau-exp", filter->GetTauExponent());
  if (!(exponent >= 0) || exponent > 100) {
    throw UsageError("--tau-exp must be in [0, 100]");
  }
  filter->SetTauExponent(exponent);
  const double tol = args.real("--tolerance", filter->GetRelativeTolerance());
  if (!(tol >= 0) || tol > 1) {
    throw UsageError("--tolerance must be in [0, 1]");
  }
  filter->SetRelativeTolerance(tol);
  filter->SetFeatureAngle(featureAngle(args, filter->GetFeatureAngle()));
  filter->SetRoundingWidth(roundingWidth(args, filter->GetRoundingWidth()));
  // A misspelt choice is a usage error that names the option and the accepted values.
  auto choice = [&](const char* name, auto parse) {
    try {
      return parse(args.string(name));
    } catch (const mf::InputError& e) {
      throw UsageError(std::string(name) + ": " + e.what());
    }
  };
  if (args.has("--boundary-voxels"))
    filter->SetBoundaryVoxels(choice("--boundary-voxels", mf::layerFromName) ==
                                  mf::BoundaryVoxelOptions::Layer::MaskedNeighbour
                                ? vtkMFFrameField::BOUNDARY_NEIGHBOUR
                                : vtkMFFrameField::BOUNDARY_CROSSING);
  filter->SetMaximumNormalBlend(maxNormalBlend(args));
  filter->SetCoarseToFine(!args.has("--single-level"));
  if (args.has("--double-precision") && args.has("--single-precision"))
    throw UsageError("give --double-precision or --single-precision, not both");
  filter->SetSinglePrecision(!args.has("--double-precision"));
  if (args.has("--random-start")) {
    filter->SetInitialField(vtkMFFrameField::INITIAL_RANDOM);
    filter->SetSeed(static_cast<int>(args.integer("--random-start", 1)));
  }
  filter->SetMaximumMemory(maximumMemory(args));
  // The coefficient arrays live in the coefficients image; only asked for, they are repeated.
  filter->SetPassCoefficientArrays(args.has("--all-arrays"));
  applyThreads(filter);
}
} // namespace mfcli

namespace {
std::string runFrames(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.expectPositional(1, "a coefficients image (.vti) or a tet mesh with MetricSqrt");
  const std::string& input = args.positional[0];
  vtkNew<vtkMFFrameField> filter;
  mfcli::configureFrames(args, filter);
  mfcli::MeshStamp stamp; // the mesh the frames derive from, stamped on the output
  if (mfcli::extension(input) == ".vti") {
    if (args.has("--depth") || args.has("--scheme")) {
      throw mfcli::UsageError(
        "--depth and --scheme apply to a mesh input (a .vti image has its grid and transports)");
    }
    if (args.has("--voxel-size") || args.has("--stretched")) {
      throw mfcli::UsageError("--voxel-size and --stretched apply to a mesh input (a .vti image "
                              "has its grid)");
    }
    const vtkSmartPointer<vtkImageData> image = mfcli::readImage(input);
    filter->SetInputData(image);
    stamp = mfcli::stampIn(image);
    if (args.has("--mesh")) {
      const std::string meshPath = args.string("--mesh");
      const vtkSmartPointer<vtkUnstructuredGrid> mesh = mfcli::readMesh(meshPath);
      mfcli::requireSameMesh(image, input, mesh, meshPath);
      filter->SetBoundaryMeshData(mesh);
    }
  } else {
    const std::string ext = mfcli::extension(input);
    if (ext != ".vtu" && ext != ".vtk" && ext != ".mesh") {
      // The mesh reader would list only the mesh formats, as if a .vti were not an input.
      throw mfcli::Failure("'" + input +
                           "' is neither a coefficients image (.vti) nor a tet mesh (.vtu, .vtk "
                           "or .mesh)");
    }
    if (args.has("--mesh")) {
      throw mfcli::UsageError("--mesh applies to a .vti input (a mesh input is its own boundary)");
    }
    const mfcli::GridChoice grid = mfcli::gridChoice(args, mfcli::kDefaultDepth);
    filter->SetDepth(grid.depth);
    filter->SetVoxelSize(grid.voxelSize);
    filter->SetStretchedVoxels(grid.stretched);
    filter->SetCoefficientScheme(static_cast<int>(mfcli::scheme(args)));
    const vtkSmartPointer<vtkUnstructuredGrid> mesh = mfcli::readMesh(input);
    stamp = mfcli::stampOf(mesh);
    filter->SetInputData(mesh);
    // No coefficients image holds them: the frames image keeps them, so `singularities` runs.
    filter->SetPassCoefficientArrays(true);
  }
  mfcli::update(filter, "frames");
  vtkImageData* frames = filter->GetOutput();
  mfcli::stamp(frames, stamp);
  mfcli::write(mfcli::framesForFile(frames), output);
  return "frames: " + mfcli::frameSummary(frames) + " -> " + output;
}

std::vector<mfcli::Option> options()
{
  const std::vector<mfcli::Option> meshInput = {
    mfcli::withDefault("--depth",
                       "D",
                       "mesh input: cubic voxels, 2^(D+1) along the longest side",
                       mfcli::kDefaultDepth),
    mfcli::voxelLayoutOptions("mesh input")[0],
    mfcli::voxelLayoutOptions("mesh input")[1],
    mfcli::schemeOption("mesh input"),
    {"--mesh", 1, "MESH", ".vti input: tet mesh whose boundary gives the normals"},
  };
  return mfcli::join({meshInput, mfcli::frameOptions(), {{"-o", 1, "FRAMES.vti", "output image"}}});
}

mfcli::Registrar registrar(
  {"frames",
   "octahedral frame field in the metric (MBO on the voxel grid, boundary-aligned)",
   "  metricfields frames COEFFS.vti [--mesh MESH] [--steps N] [options] -o FRAMES.vti\n"
   "  metricfields frames MESH.(vtu|vtk|mesh) [--depth D] [--steps N] [options] -o FRAMES.vti\n"
   "  (MESH must carry the point array MetricSqrt, see `metricfields metric`)",
   options(),
   runFrames});
} // namespace
