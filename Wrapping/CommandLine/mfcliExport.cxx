// metricfields export: the frame field resampled onto the tets of a mesh, for the hex-meshing
// tools that read a Medit .mesh plus a .fra frame file (and optionally a .perm matching file).
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliProvenance.h"
#include "mfcliSignals.h"

#include "vtkMFTetMeshConversion.h"

#include "mfAtomicFile.h"
#include "mfConnection.h"
#include "mfError.h"
#include "mfFrameExport.h"
#include "mfFrameFiles.h"
#include "mfMedit.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVariant.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <system_error>

namespace {
mf::SHGrid shGridFromImage(vtkImageData* image)
{
  vtkDataArray* sh = image->GetPointData()->GetArray("SH");
  if (!sh || sh->GetNumberOfComponents() != 9) {
    throw mfcli::Failure("the frames image has no 9-component point array 'SH' (is it the output "
                         "of metricfields frames?)");
  }
  vtkDataArray* mask = image->GetPointData()->GetArray("Mask");
  mf::SHGrid grid;
  int dims[3];
  image->GetDimensions(dims);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a) {
    grid.dims[a] = dims[a];
    grid.origin[a] = origin[a];
    grid.spacing[a] = spacing[a];
  }
  const vtkIdType n = image->GetNumberOfPoints();
  grid.sh.resize(static_cast<std::size_t>(n));
  grid.mask.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i) {
    bool finite = true;
    for (int c = 0; c < 9; ++c) {
      grid.sh[i][c] = sh->GetComponent(i, c);
      finite = finite && std::isfinite(grid.sh[i][c]);
    }
    grid.mask[i] = finite && (!mask || mask->GetComponent(i, 0) != 0.0);
  }
  return grid;
}

// The connection the frames were made with: the field array ConnectionScheme that the
// coefficients put on their image and the frames pass on; the default scheme without one.
mf::ConnectionScheme schemeOfFrames(vtkImageData* image)
{
  vtkAbstractArray* name = image->GetFieldData()->GetAbstractArray("ConnectionScheme");
  if (!name || name->GetNumberOfValues() < 1) {
    return mf::kDefaultConnectionScheme;
  }
  try {
    return mf::connectionSchemeFromName(name->GetVariantValue(0).ToString());
  } catch (const mf::InputError& e) {
    throw mfcli::Failure("the frames image's field array ConnectionScheme: " +
                         std::string(e.what()));
  }
}

std::string stem(const std::string& path)
{
  const std::string ext = mfcli::extension(path);
  return ext.empty() ? path : path.substr(0, path.size() - ext.size());
}

std::string runExport(const mfcli::Arguments& args)
{
  args.expectPositional(2, "a frames image and a tet mesh");
  const std::string output = args.required("-o");
  if (mfcli::extension(output) != ".fra") {
    throw mfcli::UsageError("the output must be a .fra file");
  }
  mf::TetBoundaryOptions boundary;
  boundary.align = !args.has("--sampled-boundary");
  const bool angleGiven = args.has("--feature-angle");
  const bool widthGiven = args.has("--rounding-width");
  if (!boundary.align && (angleGiven || widthGiven)) {
    throw mfcli::UsageError(std::string(angleGiven ? "--feature-angle" : "--rounding-width") +
                            " classifies the features the boundary tets are snapped to; "
                            "--sampled-boundary snaps none");
  }
  boundary.featureAngle = mfcli::featureAngle(args, boundary.featureAngle);
  boundary.roundingWidth = mfcli::roundingWidth(args, boundary.roundingWidth);
  const vtkSmartPointer<vtkImageData> image = mfcli::readImage(args.positional[0]);
  // The features the solver used: the frames image's FeatureAngle and RoundingWidth
  // (vtkMFFrameField), unless given.
  auto solverValue = [&](const char* name, bool given, double& value) {
    vtkDataArray* a = image->GetFieldData()->GetArray(name);
    if (given || !a || a->GetNumberOfTuples() < 1)
      return;
    value = a->GetComponent(0, 0);
    try {
      boundary.validate();
    } catch (const mf::InputError& e) {
      throw mfcli::Failure("the frames image's " + std::string(name) + ": " + e.what());
    }
  };
  solverValue("FeatureAngle", angleGiven, boundary.featureAngle);
  solverValue("RoundingWidth", widthGiven, boundary.roundingWidth);
  auto grid = mfcli::readMesh(args.positional[1]);
  mfcli::requireSameMesh(image, args.positional[0], grid, args.positional[1]);
  // All three names are checked before anything is written: a refusal of OUT.mesh after OUT.fra
  // was written would leave half an export.
  std::vector<std::string> outputs = {output, stem(output) + ".mesh"};
  if (args.has("--perm")) {
    outputs.push_back(stem(output) + ".perm");
  }
  for (const std::string& path : outputs) {
    // OUT.fra itself was checked by main(); a directory OUT.mesh would fail its rename after
    // OUT.fra's.
    mfcli::refuseDirectory(path, "export writes OUT.mesh and OUT.perm beside OUT.fra");
    try {
      mf::checkNotProtected(path);
    } catch (const mf::InputError& e) {
      throw mfcli::Failure(std::string(e.what()) +
                           "; export writes OUT.mesh and OUT.perm beside OUT.fra");
    }
  }
  // Frames made in a metric are F = A^-1 R: without the mesh's MetricSqrt the tets would get the
  // frames of A = I, silently wrong.
  // Frames made with A = I everywhere (the constant preset) are exact without it.
  const mfcli::MeshStamp from = mfcli::stampIn(image);
  const bool hasMetric = grid->GetPointData()->GetArray("MetricSqrt") != nullptr;
  const bool madeWithIdentity =
    !from.empty() && from.metric == mfcli::identityMetricHash(grid->GetNumberOfPoints());
  if (!hasMetric && !from.empty() && from.metric != "none" && !madeWithIdentity) {
    throw mfcli::Failure("'" + args.positional[0] + "' was computed with a metric, but '" +
                         args.positional[1] +
                         "' has no MetricSqrt: its tets would get the frames of A = I; give "
                         "the mesh with its metric (the run's mesh.vtu, or the output of "
                         "`metricfields metric`)");
  }
  try {
    const mf::TetMesh mesh = mfvtk::toTetMesh(grid);
    std::vector<Eigen::Matrix3d> vertexA(static_cast<std::size_t>(mesh.numberOfPoints()),
                                         Eigen::Matrix3d::Identity());
    vtkDataArray* metric = grid->GetPointData()->GetArray("MetricSqrt");
    if (metric) {
      vertexA = mfvtk::toMatrices(metric, mesh.numberOfPoints(), "MetricSqrt of the mesh");
    } else if (!madeWithIdentity) {
      std::cerr << "warning: the mesh has no MetricSqrt array; frames use A = I\n";
    }
    const bool perm = args.has("--perm");
    std::unique_ptr<mf::Connection> connection;
    if (perm) {
      connection = std::make_unique<mf::Connection>(mesh, vertexA, schemeOfFrames(image));
    }
    const mf::TetFrameField field = mf::resampleOntoTets(
      mesh, vertexA, shGridFromImage(image), connection.get(), mf::TransportSettings(), boundary);
    // The files belong together (a hex mesher pairs them by name): all are written and synced
    // before the first is renamed into place, so that a failure or a signal while writing leaves
    // the previous export whole, never a new .fra beside an old .mesh or .perm.
    mf::AtomicFile fraFile(outputs[0]), meshFile(outputs[1]);
    std::unique_ptr<mf::AtomicFile> permFile;
    mf::writeFra(fraFile, field.frames);
    mf::MeditMesh medit;
    medit.vertices = mesh.points;
    medit.tetrahedra = mesh.tets;
    mf::writeMedit(meshFile, medit);
    if (perm) {
      permFile = std::make_unique<mf::AtomicFile>(outputs[2]);
      mf::writePerm(*permFile, mesh.numberOfTets(), field.matchings);
    }
    fraFile.sync();
    meshFile.sync();
    if (permFile)
      permFile->sync();
    const std::string stalePerm = stem(output) + ".perm";
    bool removedPerm = false;
    {
      mfcli::CommitSection section; // a signal waits: the renames are never cut in half
      fraFile.commit(false);
      meshFile.commit(false);
      if (permFile)
        permFile->commit(false);
      // An earlier export's .perm would pair with the new frames without matching them.
      std::error_code error;
      removedPerm = !perm && !std::filesystem::is_directory(stalePerm, error) &&
                    std::filesystem::remove(stalePerm, error);
    }
    const std::string folder = std::filesystem::path(output).parent_path().string();
    mf::syncFolder(folder.empty() ? "." : folder);
    std::ostringstream summary;
    summary << "export: " << mesh.numberOfTets() << " tet frames -> " << output << " (+ "
            << stem(output) << ".mesh";
    if (perm) {
      summary << ", " << stem(output) << ".perm with " << field.matchings.size()
              << " non-identity face matchings (connection "
              << mf::connectionSchemeName(connection->scheme()) << ")";
      if (field.invalidTransports > 0)
        summary << "; " << field.invalidTransports << " faces left unmatched";
    }
    summary << "; boundary "
            << (boundary.align ? "snapped, feature angle " + mfcli::number(boundary.featureAngle) +
                                   (boundary.roundingWidth > 0
                                      ? ", rounding width " + mfcli::number(boundary.roundingWidth)
                                      : std::string())
                               : std::string("as sampled"));
    if (removedPerm)
      summary << "; removed the earlier export's " << stalePerm << ", which would not match";
    summary << ")";
    return summary.str();
  } catch (const mf::InputError& e) {
    throw mfcli::Failure(e.what());
  }
}

mfcli::Registrar registrar(
  {"export",
   "frame field on the tets of a mesh: .fra (+ .mesh, optional .perm) for CubeCover-style tools",
   "  metricfields export FRAMES.vti MESH.(vtu|vtk|mesh) [--perm] [--feature-angle DEG] "
   "[--rounding-width W | --sampled-boundary] -o OUT.fra\n"
   "  (--sampled-boundary snaps no boundary tet: it excludes both feature options)",
   {
     {"--perm",
      0,
      "",
      "also write OUT.perm: face matchings that are not the identity (without it, an earlier "
      "OUT.perm is removed)"},
     {"--feature-angle",
      1,
      "DEG",
      "sharp edges of the tets' boundary: faces' normals at least DEG apart; every tet touching "
      "one gets the frame its two faces fix (default: the FeatureAngle the frames were computed "
      "with, else " +
        mfcli::number(mf::FeatureEdgeOptions().featureAngle) + ")"},
     {"--rounding-width",
      1,
      "W",
      "roundings narrower than W count as sharp: a boundary tet there gets the frame aligned "
      "with all their normals (default: the RoundingWidth the frames were computed with, else 0, "
      "off)"},
     {"--sampled-boundary",
      0,
      "",
      "keep the sampled frames of the boundary tets (default: snapped onto the boundary, as the "
      "solver constrains boundary voxels)"},
     {"-o", 1, "OUT.fra", "output frame file; OUT.mesh (the tets, positively oriented) beside it"},
   },
   runExport});
} // namespace
