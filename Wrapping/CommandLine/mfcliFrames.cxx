// metricfields frames: the octahedral frame field in the metric (vtkMFFrameField), from a
// coefficients image or directly from a tet mesh with MetricSqrt.
#include "mfcli.h"

#include "vtkMFFrameField.h"

#include "mfConnection.h"
#include "mfError.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <sstream>

namespace mfcli {
// Shared with `run`: the optimiser options of the command line.
void applyFrameOptions(const Arguments& args, vtkMFFrameField* filter)
{
  const long long steps = args.integer("--steps", filter->GetMaximumIterations());
  if (steps < 1 || steps > 1000000) {
    throw UsageError("--steps must be between 1 and 1000000");
  }
  filter->SetMaximumIterations(static_cast<int>(steps));
  auto positive = [&](const char* name, double fallback) {
    const double v = args.real(name, fallback);
    if (!(v > 0) || v > 1e12) {
      throw UsageError(std::string(name) + " must be > 0");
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
  filter->SetCoarseToFine(!args.has("--single-level"));
  if (args.has("--random-start")) {
    filter->SetInitialField(vtkMFFrameField::INITIAL_RANDOM);
    filter->SetSeed(static_cast<int>(args.integer("--random-start", 1)));
  }
  const double memory = args.real("--max-memory", 0.0);
  if (!(memory >= 0)) {
    throw UsageError("--max-memory must be >= 0 (MiB; 0 = 3/4 of the physical memory)");
  }
  filter->SetMaximumMemory(memory);
}

std::string frameSummary(vtkImageData* frames)
{
  int dims[3];
  frames->GetDimensions(dims);
  vtkDataArray* mask = frames->GetPointData()->GetArray("Mask");
  long long inside = 0;
  for (vtkIdType i = 0; mask && i < mask->GetNumberOfTuples(); ++i) {
    inside += mask->GetTuple1(i) != 0.0 ? 1 : 0;
  }
  vtkFieldData* fd = frames->GetFieldData();
  std::ostringstream s;
  s << dims[0] << " x " << dims[1] << " x " << dims[2] << " voxels (" << inside << " inside), "
    << fd->GetArray("Iterations")->GetTuple1(0) << " iterations (";
  vtkDataArray* ld = fd->GetArray("LevelDimensions");
  vtkDataArray* li = fd->GetArray("LevelIterations");
  for (vtkIdType l = 0; ld && li && l < li->GetNumberOfTuples(); ++l) {
    s << (l ? ", " : "") << ld->GetComponent(l, 0) << "^3: " << li->GetTuple1(l);
  }
  s << "), final energy " << fd->GetArray("FinalEnergy")->GetTuple1(0);
  if (fd->GetArray("Aborted")->GetTuple1(0) != 0) {
    s << " (aborted)";
  }
  return s.str();
}

const std::vector<Option>& frameOptions()
{
  static const std::vector<Option> options = {
    {"--steps", 1, "N", "diffusion steps per grid level, at most (default 300)"},
    {"--tau-mult", 1, "T", "coarsest-level step tau = T / (lambda_1 s^E) (default 50)"},
    {"--tau-exp", 1, "E", "schedule exponent (default 3)"},
    {"--refine-tau", 1, "R", "finer levels: tau = R / s^E in grid units (default 4)"},
    {"--tolerance", 1, "T", "early stop: relative energy or field change (default 1e-4)"},
    {"--single-level", 0, "", "no coarse-to-fine (slower)"},
    {"--random-start", 1, "SEED", "start from random frames (default: the identity)"},
    {"--max-memory", 1, "MIB", "refuse grids needing more (default: 3/4 of the RAM)"},
  };
  return options;
}
} // namespace mfcli

namespace {
int runFrames(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.expectPositional(1, "a coefficients image (.vti) or a tet mesh with MetricSqrt");
  vtkNew<vtkMFFrameField> filter;
  mfcli::applyFrameOptions(args, filter);
  const std::string& input = args.positional[0];
  if (mfcli::extension(input) == ".vti") {
    if (args.has("--depth") || args.has("--scheme")) {
      throw mfcli::UsageError(
        "--depth and --scheme apply to a mesh input (a .vti image has its grid and transports)");
    }
    // Keep the reference: the reader's output dies with the last smart pointer.
    const vtkSmartPointer<vtkDataObject> data = mfcli::readXML(input);
    vtkImageData* image = vtkImageData::SafeDownCast(data);
    if (!image) {
      throw mfcli::Failure("'" + input + "' does not hold an image");
    }
    filter->SetInputData(image);
    if (args.has("--mesh")) {
      filter->SetBoundaryMeshData(mfcli::readMesh(args.string("--mesh")));
    }
  } else {
    if (args.has("--mesh")) {
      throw mfcli::UsageError("--mesh applies to a .vti input (a mesh input is its own boundary)");
    }
    const long long depth = args.integer("--depth", filter->GetDepth());
    if (depth < 0 || depth > 10) {
      throw mfcli::UsageError("--depth must be between 0 and 10 (2^(D+1) voxels per axis)");
    }
    filter->SetDepth(static_cast<int>(depth));
    try {
      filter->SetCoefficientScheme(
        static_cast<int>(mf::connectionSchemeFromName(args.string("--scheme", "recovered"))));
    } catch (const mf::InputError& e) {
      throw mfcli::UsageError(e.what());
    }
    filter->SetInputData(mfcli::readMesh(input));
  }
  mfcli::update(filter, "frames");
  vtkImageData* frames = filter->GetOutput();
  mfcli::write(frames, output);
  mfcli::info("frames: " + mfcli::frameSummary(frames) + " -> " + output);
  return mfcli::ExitOk;
}

std::vector<mfcli::Option> options()
{
  std::vector<mfcli::Option> o = {
    {"--depth", 1, "D", "mesh input: 2^(D+1) voxels per axis (default 4)"},
    {"--scheme", 1, "S", "mesh input: connection recovered (default), thesis, constant"},
    {"--mesh", 1, "MESH", ".vti input: tet mesh whose boundary gives the normals"},
  };
  for (const auto& f : mfcli::frameOptions())
    o.push_back(f);
  o.push_back({"-o", 1, "FRAMES.vti", "output image"});
  return o;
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
