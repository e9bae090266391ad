// metricfields singularities: the singular graph of a frame field (vtkMFSingularities), on a
// voxel grid or per tet on a tet mesh (a .mesh plus a .fra, optionally a .perm).
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliProvenance.h"
#include "mfcliSteps.h"
#include "mfcliSummary.h"

#include "vtkMFSingularities.h"

#include "mfAtomicFile.h"
#include "mfError.h"
#include "mfFrameFiles.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

namespace mfcli {
std::vector<Option> singularityOptions()
{
  vtkNew<vtkMFSingularities> defaults;
  return {
    withDefault("--alignment",
                "A",
                "curves whose quarter turns have |cos(axis, tangent)| < A are 'other'",
                defaults->GetAlignmentThreshold()),
    withDefault("--smoothing",
                "N",
                "smoothing passes for the curves' geometry, 0 = the voxel staircase",
                defaults->GetSmoothingIterations()),
    withDefault("--junction-core",
                "V",
                "contract 'other' links of at most V voxels (tets: mean edge lengths) between two "
                "junctions",
                defaults->GetJunctionCoreLength()),
    {"--raw-edges", 0, "", "write the singular dual edges instead of the curves (debugging)"},
  };
}

void configureSingularities(const Arguments& args, vtkMFSingularities* filter)
{
  const double alignment = args.real("--alignment", filter->GetAlignmentThreshold());
  if (!(alignment >= 0 && alignment <= 1)) {
    throw UsageError("--alignment must be in [0, 1]");
  }
  const long long smoothing = args.integer("--smoothing", filter->GetSmoothingIterations());
  if (smoothing < 0 || smoothing > 10000) {
    throw UsageError("--smoothing must be in [0, 10000]");
  }
  const double core = args.real("--junction-core", filter->GetJunctionCoreLength());
  if (!(core >= 0 && core <= 1000)) {
    throw UsageError("--junction-core must be in [0, 1000]");
  }
  filter->SetAlignmentThreshold(alignment);
  filter->SetSmoothingIterations(static_cast<int>(smoothing));
  filter->SetJunctionCoreLength(core);
  filter->SetOutputRawEdges(args.has("--raw-edges"));
}
} // namespace mfcli

namespace {
// A per-tet field: the tets (.mesh, .vtu, .vtk) with the .fra frames as the cell array Frame and
// the .perm rows as the field array FaceMatchings.
std::string runTetSingularities(const mfcli::Arguments& args, const std::string& output)
{
  if (!args.has("--fra")) {
    throw mfcli::UsageError("a tet mesh needs its frames: --fra FRAMES.fra");
  }
  if (args.has("--coefficients")) {
    throw mfcli::UsageError("--coefficients goes with a frames image (.vti), not a tet mesh");
  }
  vtkSmartPointer<vtkUnstructuredGrid> grid = mfcli::readMesh(args.positional[0]);
  vtkNew<vtkUnstructuredGrid> tets;
  tets->ShallowCopy(grid);
  try {
    const std::string fra = args.string("--fra");
    const std::vector<Eigen::Matrix3d> frames = mf::readFra(fra);
    if (static_cast<vtkIdType>(frames.size()) != tets->GetNumberOfCells()) {
      throw mfcli::Failure(fra + " has " + std::to_string(frames.size()) + " frames for the " +
                           std::to_string(tets->GetNumberOfCells()) + " cells of " +
                           args.positional[0]);
    }
    vtkNew<vtkDoubleArray> frame;
    frame->SetName("Frame");
    frame->SetNumberOfComponents(9);
    frame->SetNumberOfTuples(static_cast<vtkIdType>(frames.size()));
    for (std::size_t t = 0; t < frames.size(); ++t)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          frame->SetComponent(static_cast<vtkIdType>(t), 3 * r + c, frames[t](r, c));
    tets->GetCellData()->AddArray(frame);
    if (args.has("--perm")) {
      const std::string perm = args.string("--perm");
      int count = 0;
      const std::vector<mf::FaceMatching> rows = mf::readPerm(perm, count);
      if (count != tets->GetNumberOfCells()) {
        throw mfcli::Failure(perm + " is for " + std::to_string(count) + " tets, " +
                             args.positional[0] + " has " +
                             std::to_string(tets->GetNumberOfCells()));
      }
      vtkNew<vtkIntArray> matchings;
      matchings->SetName("FaceMatchings");
      matchings->SetNumberOfComponents(5);
      for (const mf::FaceMatching& row : rows) {
        const int v[5] = {
          row.tetA, row.tetB, row.targetAxis[0], row.targetAxis[1], row.targetAxis[2]};
        matchings->InsertNextTypedTuple(v);
      }
      tets->GetFieldData()->AddArray(matchings);
    }
  } catch (const mf::InputError& e) {
    throw mfcli::Failure(e.what());
  }
  vtkNew<vtkMFSingularities> filter;
  mfcli::configureSingularities(args, filter);
  filter->SetInputData(tets);
  vtkPolyData* curves = mfcli::runStep<vtkPolyData>(filter, "singularities", output);
  return "singularities: " + mfcli::singularitySummary(curves) + "; " +
         mfcli::tetEdgeSummary(curves) + " -> " + output;
}

bool hasTransports(vtkImageData* image)
{
  vtkPointData* pd = image->GetPointData();
  return pd->GetArray("RotationXPlus") && pd->GetArray("RotationYPlus") &&
         pd->GetArray("RotationZPlus");
}

// The coefficients must be those the frames were computed from: the same source mesh and metric
// (provenance stamps; images without one, from other programs, are not checked).
void requireSameSource(vtkImageData* frames,
                       const std::string& framesPath,
                       vtkImageData* coefficients,
                       const std::string& coefficientsPath)
{
  const mfcli::MeshStamp a = mfcli::stampIn(frames), b = mfcli::stampIn(coefficients);
  if (!a.empty() && !b.empty() && (a.geometry != b.geometry || a.metric != b.metric)) {
    throw mfcli::Failure("'" + coefficientsPath + "' was computed from another mesh than '" +
                         framesPath + "' (their SourceMeshGeometry / SourceMeshMetric differ)");
  }
}

std::string runSingularities(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.expectPositional(1, "a frames image (.vti, from `metricfields frames`) or a tet mesh");
  const std::string& input = args.positional[0];
  const std::string ext = mfcli::extension(input);
  if (ext == ".mesh" || ext == ".vtu" || ext == ".vtk") {
    return runTetSingularities(args, output);
  }
  if (args.has("--fra") || args.has("--perm")) {
    throw mfcli::UsageError("--fra and --perm go with a tet mesh (.mesh, .vtu, .vtk), not a "
                            "frames image");
  }
  const vtkSmartPointer<vtkImageData> image = mfcli::readImage(input);
  vtkNew<vtkMFSingularities> filter;
  mfcli::configureSingularities(args, filter);
  filter->SetInputData(image);
  if (args.has("--coefficients")) {
    const std::string path = args.string("--coefficients");
    const vtkSmartPointer<vtkImageData> coefficients = mfcli::readImage(path);
    requireSameSource(image, input, coefficients, path);
    filter->SetCoefficientsData(coefficients);
  }
  try {
    mf::checkNotProtected(output); // before the refusal below, which is about the data
  } catch (const mf::InputError& e) {
    throw mfcli::Failure(e.what());
  }
  if (!args.has("--coefficients") && image->GetPointData()->GetArray("Rotation") &&
      !hasTransports(image)) {
    // Every frame field was optimised with transports: without them the curves would be those
    // of a flat grid, silently wrong in a curved metric.
    if (image->GetFieldData()->GetArray("Leaves")) {
      // The resampled frames of the octree: no coefficients image exists to point to.
      throw mfcli::Failure("'" + input +
                           "' is the frames of run --adaptive resampled to a uniform grid: it "
                           "has no transports, and no coefficients image was computed for it; "
                           "the run's singular graph is singularities.vtp beside it");
    }
    throw mfcli::Failure("'" + input +
                         "' has no transports (RotationXPlus/YPlus/ZPlus): give the "
                         "coefficients image it was computed from with --coefficients "
                         "COEFFS.vti (a frames image written beside one does not repeat them)");
  }
  vtkPolyData* curves =
    mfcli::runStep<vtkPolyData>(filter, "singularities", output, mfcli::stampIn(image));
  return "singularities: " + mfcli::singularitySummary(curves) + " -> " + output;
}

mfcli::Registrar registrar(
  {"singularities",
   "the singular graph of a frame field (junctions, ends, whole curves)",
   "  metricfields singularities FRAMES.vti [--coefficients COEFFS.vti] [--alignment A] "
   "[--smoothing N] -o SING.vtp\n"
   "  metricfields singularities MESH.(mesh|vtu|vtk) --fra FRAMES.fra [--perm MATCH.perm] "
   "[...] -o SING.vtp",
   mfcli::join({{{"--coefficients",
                  1,
                  "COEFFS.vti",
                  "the coefficients image of the frames (transports, MetricSqrt)"}},
                mfcli::singularityOptions(),
                {{"--fra", 1, "FRAMES.fra", "a per-tet frame field on MESH (as export writes)"},
                 {"--perm", 1, "MATCH.perm", "its face matchings (default: nearest of the 24)"},
                 {"-o", 1, "SING.vtp", "output: node vertices and one polyline per curve"}}}),
   runSingularities});
} // namespace
