// metricfields run: the whole pipeline (mesh, metric, coefficients, frames, singularities) with
// every stage's output written to a folder and a one-line summary.
#include "mfcli.h"

#include "vtkMFFrameField.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFSingularities.h"
#include "vtkMFTetrahedralize.h"

#include "mfConnection.h"
#include "mfError.h"
#include "mfMetric.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <system_error>

namespace mfcli {
void applyFrameOptions(const Arguments& args, vtkMFFrameField* filter);
const std::vector<Option>& frameOptions();
} // namespace mfcli

namespace {
int runPipeline(const mfcli::Arguments& args)
{
  const auto start = std::chrono::steady_clock::now();
  const std::string outdir = args.required("-o");
  const bool box = args.has("--box");
  if (box == !args.positional.empty()) {
    throw mfcli::UsageError("give either --box X0 Y0 Z0 X1 Y1 Z1 or one mesh / surface file");
  }
  if (!box) {
    args.expectPositional(1, "a mesh (.vtu, .vtk, .mesh) or a closed surface");
  }
  mf::MetricPreset preset;
  try {
    preset = mf::metricPresetFromName(args.required("--preset"));
  } catch (const mf::InputError& e) {
    throw mfcli::UsageError(e.what());
  }
  const long long depth = args.integer("--depth", -1);
  if (!args.has("--depth") || depth < 0 || depth > 10) {
    throw mfcli::UsageError("--depth D is required, between 0 and 10 (2^(D+1) voxels per axis)");
  }
  // The vertex-recovered connection by default: the thesis scheme's per-tet constant curl makes W
  // jump between the tets a voxel segment crosses, and on a TetGen box mesh the transports scatter
  // by tenths of a radian where they should vanish (the frame field then breaks into many short
  // singular pieces); the recovered W is continuous and second-order accurate (MATH.md 3).
  mf::ConnectionScheme scheme;
  try {
    scheme = mf::connectionSchemeFromName(args.string("--scheme", "recovered"));
  } catch (const mf::InputError& e) {
    throw mfcli::UsageError(e.what());
  }
  vtkNew<vtkMFFrameField> frames;
  mfcli::applyFrameOptions(args, frames);

  std::error_code ec;
  std::filesystem::create_directories(outdir, ec);
  if (ec) {
    throw mfcli::Failure("cannot create the output folder '" + outdir + "': " + ec.message());
  }
  const std::string dir = outdir + "/";

  // 1. mesh
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
  const std::string& input = box ? std::string() : args.positional[0];
  const std::string ext = box ? std::string() : mfcli::extension(input);
  if (!box && (ext == ".vtu" || ext == ".vtk" || ext == ".mesh")) {
    mesh = mfcli::readMesh(input);
  } else {
    vtkNew<vtkMFTetrahedralize> mesher;
    mesher->SetRadiusEdgeRatio(args.real("--quality", mesher->GetRadiusEdgeRatio()));
    if (box) {
      const std::vector<double> b = args.reals("--box");
      mesher->SetBounds(b[0], b[3], b[1], b[4], b[2], b[5]);
      // Default: tets of at most 1e-4 of the box volume (about 22,000 tets, like
      // Testing/Data/cubeM.mesh). The metric is linear per tet, so the tets must resolve the
      // layers: with `mesh`'s 1e-3 (about 2,900 tets) the depth-4 field of the thesis layers has
      // 54 singular pieces instead of 22 (8 lines and their one-voxel jogs).
      const double volume = std::abs((b[3] - b[0]) * (b[4] - b[1]) * (b[5] - b[2]));
      mesher->SetMaxVolume(args.real("--max-volume", 1e-4 * volume));
    } else {
      mesher->SetMaxVolume(args.real("--max-volume", mesher->GetMaxVolume()));
      mesher->SetInputData(mfcli::readSurface(input));
    }
    mfcli::update(mesher, "meshing");
    mesh = mesher->GetOutput();
  }

  // 2. metric
  vtkNew<vtkMFMetricField> metric;
  metric->SetSourceToPreset();
  metric->SetPreset(static_cast<int>(preset));
  metric->SetK(args.real("--k", mf::kDefaultPresetK));
  metric->SetInputData(mesh);
  mfcli::update(metric, "metric");
  vtkUnstructuredGrid* withMetric = metric->GetOutput();
  mfcli::write(withMetric, dir + "mesh.vtu");

  // 3. coefficients
  vtkNew<vtkMFRotationCoefficients> coefficients;
  coefficients->SetDepth(static_cast<int>(depth));
  coefficients->SetScheme(static_cast<int>(scheme));
  coefficients->SetEpsilon(args.real("--eps", coefficients->GetEpsilon()));
  coefficients->SetInputData(withMetric);
  // Refuse before the coefficients allocate anything if the whole pipeline cannot fit.
  const double voxels = std::pow(8.0, static_cast<double>(depth + 1));
  frames->SetDepth(static_cast<int>(depth));
  {
    const double need = vtkMFFrameField::EstimateMemory(voxels, true);
    const double limit = frames->GetMaximumMemory();
    if (limit > 0 && need > limit) {
      std::ostringstream msg;
      msg << "depth " << depth << " needs about " << std::lround(need)
          << " MiB, more than --max-memory " << limit << " MiB";
      throw mfcli::Failure(msg.str());
    }
  }
  mfcli::update(coefficients, "coefficients");
  vtkImageData* coef = coefficients->GetOutput();
  mfcli::write(coef, dir + "coefficients.vti");

  // 4. frames (boundary normals from the mesh's boundary faces)
  frames->SetInputData(coef);
  frames->SetBoundaryMeshData(withMetric);
  mfcli::update(frames, "frames");
  vtkImageData* field = frames->GetOutput();
  mfcli::write(field, dir + "frames.vti");

  // 5. singularities
  vtkNew<vtkMFSingularities> singular;
  singular->SetInputData(field);
  mfcli::update(singular, "singularities");
  vtkPolyData* curves = singular->GetOutput();
  mfcli::write(curves, dir + "singularities.vtp");

  const double wall =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int dims[3];
  field->GetDimensions(dims);
  vtkDataArray* mask = field->GetPointData()->GetArray("Mask");
  long long inside = 0;
  for (vtkIdType i = 0; i < mask->GetNumberOfTuples(); ++i) {
    inside += mask->GetTuple1(i) != 0.0 ? 1 : 0;
  }
  vtkFieldData* ff = field->GetFieldData();
  vtkFieldData* cf = curves->GetFieldData();
  std::ostringstream s;
  s << "run: " << dims[0] * dims[1] * dims[2] << " voxels (" << inside << " inside), "
    << ff->GetArray("Iterations")->GetTuple1(0) << " iterations, final energy "
    << ff->GetArray("FinalEnergy")->GetTuple1(0) << ", "
    << cf->GetArray("NumberOfCurves")->GetTuple1(0) << " singular curves ("
    << cf->GetArray("Valence3Curves")->GetTuple1(0) << " valence 3, "
    << cf->GetArray("Valence5Curves")->GetTuple1(0) << " valence 5, "
    << cf->GetArray("OtherCurves")->GetTuple1(0) << " other), total length "
    << cf->GetArray("TotalLength")->GetTuple1(0) << ", wall " << std::fixed << std::setprecision(2)
    << wall << " s -> " << outdir;
  mfcli::info(s.str());
  return mfcli::ExitOk;
}

std::vector<mfcli::Option> options()
{
  std::vector<mfcli::Option> o = {
    {"--box", 6, "X0 Y0 Z0 X1 Y1 Z1", "mesh this box (instead of a mesh or surface file)"},
    {"--max-volume", 1, "V", "tet volume bound when meshing (default 1e-4 of the box)"},
    {"--quality", 1, "Q", "radius-edge ratio bound when meshing (default 1.4)"},
    {"--preset", 1, "P", "metric: constant, layers2d, layers-iso or radial"},
    {"--k", 1, "K", "contrast of the layered / radial presets (default 10)"},
    {"--depth", 1, "D", "2^(D+1) voxels per axis (required)"},
    {"--scheme", 1, "S", "connection: recovered (default), thesis or constant"},
    {"--eps", 1, "E", "transport subdivision tolerance (default 1e-6)"},
  };
  for (const auto& f : mfcli::frameOptions())
    o.push_back(f);
  o.push_back({"-o",
               1,
               "OUTDIR",
               "folder for mesh.vtu, coefficients.vti, frames.vti, "
               "singularities.vtp"});
  return o;
}

mfcli::Registrar registrar(
  {"run",
   "the whole pipeline: mesh, metric, coefficients, frames, singularities",
   "  metricfields run --box X0 Y0 Z0 X1 Y1 Z1 --preset P [--k K] --depth D [--steps N] -o OUTDIR\n"
   "  metricfields run MESH|SURFACE --preset P [--k K] --depth D [--steps N] -o OUTDIR",
   options(),
   runPipeline});
} // namespace
