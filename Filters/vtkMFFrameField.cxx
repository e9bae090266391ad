#include "vtkMFFrameField.h"

#include "vtkMFArrays.h"
#include "vtkMFFrameOptimizerOptions.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFVoxelLayout.h"

#include "mfBoundarySurface.h"
#include "mfConnection.h"
#include "mfError.h"
#include "mfFrameOptimizer.h"
#include "mfMetric.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <vtksys/SystemInformation.hxx>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <new>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMFFrameField);

static_assert(vtkMFFrameField::INITIAL_IDENTITY == static_cast<int>(mf::InitialField::Identity) &&
                vtkMFFrameField::INITIAL_RANDOM == static_cast<int>(mf::InitialField::Random),
              "vtkMFFrameField::InitialFieldType must follow mf::InitialField");

namespace {
const char* const kRotationNames[3] = {"RotationXPlus", "RotationYPlus", "RotationZPlus"};

// Collects the errors of an internal filter (so that they are reported once, by this filter) and
// forwards its progress.
struct InnerFilterObserver
{
  std::string errors;
  vtkMFFrameField* owner = nullptr;
  double from = 0, to = 1;

  static void callback(vtkObject* caller, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<InnerFilterObserver*>(clientData);
    if (event == vtkCommand::ErrorEvent) {
      if (!self->errors.empty())
        self->errors += "; ";
      // Only the message: VTK's "ERROR: In file, line N\nclass (0x...): " prefix put the reason
      // on a second line.
      std::string text = static_cast<const char*>(callData);
      const auto newline = text.find('\n');
      const auto close = text.find("): ", newline == std::string::npos ? 0 : newline);
      if (text.compare(0, 5, "ERROR") == 0 && close != std::string::npos)
        text = text.substr(close + 3);
      while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        text.pop_back();
      self->errors += text;
    } else if (event == vtkCommand::ProgressEvent) {
      const double p = *static_cast<double*>(callData);
      self->owner->UpdateProgress(self->from + (self->to - self->from) * p);
      if (self->owner->GetAbortExecute())
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
};

// 3/4 of the physical memory (MiB), 4096 if it cannot be read. SystemInformation reports the
// memory only after RunMemoryCheck() (without it the limit was always the 4096 fallback).
double availableMemoryMiB()
{
  vtksys::SystemInformation info;
  info.RunMemoryCheck();
  const double total = static_cast<double>(info.GetTotalPhysicalMemory());
  return total > 0 ? 0.75 * total : 4096.0;
}

// ---- 1. validate (and, for a mesh input, compute the coefficients) ----------------------------

// The coefficients of a mesh input from an internal vtkMFRotationCoefficients (progress 0 to
// progressTo); nullptr when the user aborted. Throws mf::InputError.
vtkSmartPointer<vtkImageData> computeCoefficients(vtkMFFrameField* self,
                                                  vtkUnstructuredGrid* mesh,
                                                  double limit,
                                                  double progressTo)
{
  const int depth = self->GetDepth();
  if (!(self->GetVoxelSize() > 0) && (depth < 0 || depth > 10)) {
    throw mf::InputError("Depth must be in [0, 10] (2^(Depth+1) voxels along the longest side); "
                         "got " +
                         std::to_string(depth) + ".");
  }
  const mf::VoxelLayout layout = mfvtk::voxelLayoutOf(self);
  std::array<double, 6> box;
  mesh->GetBounds(box.data());
  const mf::VoxelGrid grid = mf::layVoxelGrid(box, layout);
  const double voxels = static_cast<double>(grid.voxelCount());
  const double need = vtkMFFrameField::EstimateMemory(voxels, true, self->GetSinglePrecision());
  if (need > limit) {
    std::ostringstream msg;
    if (layout.voxelSize > 0)
      msg << "voxel size " << layout.voxelSize;
    else
      msg << "depth " << depth;
    msg << " means " << grid.dims[0] << " x " << grid.dims[1] << " x " << grid.dims[2] << " = "
        << voxels << " voxels and needs about " << std::lround(need)
        << " MiB, more than the limit of " << std::lround(limit)
        << " MiB (MaximumMemory; 0 = 3/4 of the physical memory); refused before allocating. Use "
           "a smaller Depth or a larger VoxelSize.";
    throw mf::InputError(msg.str());
  }
  vtkNew<vtkMFRotationCoefficients> coef;
  vtkNew<vtkUnstructuredGrid> copy;
  copy->ShallowCopy(mesh);
  coef->SetInputData(copy);
  coef->SetDepth(depth);
  coef->SetVoxelSize(layout.voxelSize);
  coef->SetStretchedVoxels(layout.stretched);
  coef->SetScheme(self->GetCoefficientScheme());
  coef->SetCellMetric(self->GetCoefficientCellMetric());
  coef->SetUseAllCores(self->GetUseAllCores());
  coef->SetThreadNumber(self->GetThreadNumber());
  InnerFilterObserver observer;
  observer.owner = self;
  observer.from = 0.0;
  observer.to = progressTo;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(&InnerFilterObserver::callback);
  cb->SetClientData(&observer);
  coef->AddObserver(vtkCommand::ErrorEvent, cb);
  coef->AddObserver(vtkCommand::ProgressEvent, cb);
  // The executive's follow-up ("returned failure for request") adds nothing to the message.
  vtkNew<vtkCallbackCommand> swallow;
  swallow->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  coef->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, swallow);
  coef->Update();
  if (!observer.errors.empty()) {
    throw mf::InputError("rotation coefficients failed: " + observer.errors);
  }
  if (self->GetAbortExecute()) {
    return nullptr;
  }
  return coef->GetOutput();
}

// Refuses a coefficients grid too large for the optimisation before anything is allocated.
void checkOptimizationMemory(vtkImageData* coefficients, double limit, bool singlePrecision)
{
  int dims[3];
  coefficients->GetDimensions(dims);
  const double voxels = static_cast<double>(dims[0]) * dims[1] * dims[2];
  const double need = vtkMFFrameField::EstimateMemory(voxels, false, singlePrecision);
  if (need > limit) {
    std::ostringstream msg;
    msg << "the grid " << dims[0] << " x " << dims[1] << " x " << dims[2] << " needs about "
        << std::lround(need) << " MiB for the optimisation, more than the limit of "
        << std::lround(limit) << " MiB (MaximumMemory); refused before allocating";
    throw mf::InputError(msg.str());
  }
}

// ---- 2. convert the arrays -------------------------------------------------------------------

// The raw values of a double array of `comps` components (read in place by the kernel), or null
// for another type, which is then copied.
const double* doubleView(vtkDataArray* a)
{
  vtkDoubleArray* d = vtkDoubleArray::SafeDownCast(a);
  return d ? d->GetPointer(0) : nullptr;
}

// The kernel's input. The transports and A stay in the image's double arrays, PairValid in its
// unsigned char array (viewed, not copied: the image outlives the optimisation); only other array
// types are decoded into the kernel's vectors.
mf::FrameFieldInput decodeCoefficients(vtkImageData* image)
{
  const char* const kind = "coefficients";
  const char* const producer = "vtkMFRotationCoefficients";
  mf::FrameFieldInput in;
  in.grid = mfvtk::voxelGridOf(image, kind);
  vtkDataArray* rotation[3];
  for (int a = 0; a < 3; ++a)
    rotation[a] = mfvtk::imagePointArray(image, kRotationNames[a], 4, kind, producer);
  vtkDataArray* mask = mfvtk::imagePointArray(image, "Mask", 1, kind, producer);
  vtkDataArray* metric = mfvtk::imagePointArray(image, "MetricSqrt", 9, kind, producer);
  vtkDataArray* valid = mfvtk::imagePointArray(image, "PairValid", 3, kind, nullptr);
  const vtkIdType n = image->GetNumberOfPoints();
  in.mask.resize(static_cast<std::size_t>(n));
  in.metricView = doubleView(metric);
  if (!in.metricView)
    in.metricSqrt.resize(static_cast<std::size_t>(n));
  if (auto* bytes = vtkUnsignedCharArray::SafeDownCast(valid)) {
    in.pairValidView = bytes->GetPointer(0);
    valid = nullptr; // nothing to decode
  }
  for (int a = 0; a < 3; ++a) {
    in.transportView[a] = doubleView(rotation[a]);
    if (!in.transportView[a])
      in.transport[a].resize(static_cast<std::size_t>(n));
    if (valid)
      in.pairValid[a].resize(static_cast<std::size_t>(n));
  }
  for (vtkIdType v = 0; v < n; ++v) {
    in.mask[v] = mask->GetComponent(v, 0) != 0 ? 1 : 0;
    if (!in.metricView) {
      double m[9];
      metric->GetTuple(v, m);
      in.metricSqrt[v] = mf::matrixFromRowMajor9(m);
    }
    for (int a = 0; a < 3; ++a) {
      if (!in.transportView[a]) {
        double q[4];
        rotation[a]->GetTuple(v, q);
        in.transport[a][v] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      }
      if (valid)
        in.pairValid[a][v] = valid->GetComponent(v, a) != 0 ? 1 : 0;
    }
  }
  return in;
}

// Boundary triangles of a tet mesh (its outer surface; triangles only), each with the vertex of
// its tet off the face (orients it outward exactly, mf::classifyFeatureEdges).
mf::BoundarySurface boundarySurface(vtkUnstructuredGrid* mesh,
                                    const mf::FeatureEdgeOptions& features)
{
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(mesh);
  surface->PassThroughCellIdsOn();
  surface->Update();
  vtkPolyData* poly = surface->GetOutput();
  vtkDataArray* cellIds = poly->GetCellData()->GetArray(surface->GetOriginalCellIdsName());
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  std::vector<Eigen::Vector3d> inside;
  vtkCellArray* polys = poly->GetPolys();
  vtkNew<vtkIdList> ids, tet;
  polys->InitTraversal();
  vtkIdType cell = 0;
  const vtkIdType firstPoly = poly->GetNumberOfVerts() + poly->GetNumberOfLines();
  while (polys->GetNextCell(ids)) {
    if (ids->GetNumberOfIds() != 3) {
      std::ostringstream msg;
      msg << "boundary mesh: boundary face " << cell << " has " << ids->GetNumberOfIds()
          << " points (a tetrahedral mesh has triangular faces)";
      throw mf::InputError(msg.str());
    }
    std::array<Eigen::Vector3d, 3> t;
    for (int k = 0; k < 3; ++k) {
      double p[3];
      poly->GetPoint(ids->GetId(k), p);
      t[k] = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    triangles.push_back(t);
    // The tet's vertex that is none of the face's (by coordinates: the surface renumbers points).
    if (cellIds) {
      mesh->GetCellPoints(static_cast<vtkIdType>(cellIds->GetComponent(firstPoly + cell, 0)), tet);
      for (vtkIdType k = 0; k < tet->GetNumberOfIds(); ++k) {
        double p[3];
        mesh->GetPoint(tet->GetId(k), p);
        const Eigen::Vector3d x(p[0], p[1], p[2]);
        if (x != t[0] && x != t[1] && x != t[2]) {
          inside.push_back(x);
          break;
        }
      }
    }
    ++cell;
  }
  if (triangles.empty()) {
    throw mf::InputError("boundary mesh: it has no boundary faces (no tetrahedra?)");
  }
  if (inside.size() != triangles.size())
    inside.clear(); // not a plain tet mesh: orient by propagation instead
  return mf::BoundarySurface(std::move(triangles), features, inside);
}

// ---- 3. the kernel ---------------------------------------------------------------------------

mf::FrameFieldResult optimize(const mf::FrameFieldInput& in, const mf::FrameOptimizerOptions& opt)
{
  try {
    return mf::optimizeFrameField(in, opt);
  } catch (const std::bad_alloc&) {
    throw mf::InputError("out of memory while optimising the frame field");
  }
}

// ---- 4. the output ---------------------------------------------------------------------------

// Frees v's memory (v = {} would not: it assigns an empty initializer list and keeps the
// capacity).
template<class T>
void release(std::vector<T>& v)
{
  std::vector<T>().swap(v);
}

// Frame, Rotation, SH (float arrays with singlePrecision: SH is then the optimiser's float work
// vector, exactly), Energy, Mask, Constraint, and
// (passCoefficients) the coefficients. Each result vector is freed as soon as its array is filled,
// so that the result and the output are not held twice (the output arrays are the largest part of
// the run's memory).
void fillPointData(vtkImageData* output,
                   vtkImageData* coefficients,
                   const mf::FrameFieldInput& in,
                   mf::FrameFieldResult& result,
                   bool passCoefficients,
                   bool singlePrecision)
{
  output->CopyStructure(coefficients);
  const vtkIdType n = coefficients->GetNumberOfPoints();
  auto make = [n](vtkDataArray* a, const char* name, int comps) {
    a->SetName(name);
    a->SetNumberOfComponents(comps);
    a->SetNumberOfTuples(n);
  };
  vtkNew<vtkDoubleArray> energy;
  vtkNew<vtkUnsignedCharArray> mask, constraint;
  vtkSmartPointer<vtkDataArray> frame, rotation, sh;
  for (vtkSmartPointer<vtkDataArray>* a : {&frame, &rotation, &sh}) {
    if (singlePrecision)
      *a = vtkSmartPointer<vtkFloatArray>::New();
    else
      *a = vtkSmartPointer<vtkDoubleArray>::New();
  }
  make(sh, "SH", 9);
  for (vtkIdType v = 0; v < n; ++v)
    sh->SetTuple(v, result.sh[v].data());
  release(result.sh);
  make(energy, "Energy", 1);
  for (vtkIdType v = 0; v < n; ++v)
    energy->SetValue(v, result.localEnergy[v]);
  release(result.localEnergy);
  make(mask, "Mask", 1);
  make(constraint, "Constraint", 1);
  for (vtkIdType v = 0; v < n; ++v) {
    mask->SetValue(v, in.mask[v]);
    constraint->SetValue(v, static_cast<unsigned char>(result.kind[v]));
  }
  release(result.kind);
  make(frame, "Frame", 9);
  make(rotation, "Rotation", 9);
  for (vtkIdType v = 0; v < n; ++v) {
    const Eigen::Matrix3d R = result.rotation[v].toRotationMatrix();
    double r9[9], f9[9];
    mf::matrixToRowMajor9(R, r9);
    if (in.mask[v] != 0) {
      mf::matrixToRowMajor9(Eigen::Matrix3d(in.metricAt(v).ldlt().solve(R)), f9);
    } else {
      std::fill(f9, f9 + 9, 0.0);
    }
    frame->SetTuple(v, f9);
    rotation->SetTuple(v, r9);
  }
  release(result.rotation);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(frame);
  pd->AddArray(rotation);
  pd->AddArray(sh);
  pd->AddArray(energy);
  pd->AddArray(mask);
  pd->AddArray(constraint);
  for (const char* name :
       {kRotationNames[0], kRotationNames[1], kRotationNames[2], "PairValid", "MetricSqrt"}) {
    vtkDataArray* a = coefficients->GetPointData()->GetArray(name);
    if (a && passCoefficients)
      pd->AddArray(a);
  }
  pd->SetActiveScalars("Energy");
}

// The feature edges (lines) and corners (vertices) of the boundary surface.
void fillFeatureEdges(vtkPolyData* out,
                      const mf::FeatureEdges& f,
                      const mf::FeatureEdgeOptions& options)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::vector<vtkIdType> id(f.points.size(), -1);
  auto point = [&](int v) {
    if (id[static_cast<std::size_t>(v)] < 0)
      id[static_cast<std::size_t>(v)] =
        points->InsertNextPoint(f.points[static_cast<std::size_t>(v)].data());
    return id[static_cast<std::size_t>(v)];
  };
  vtkNew<vtkCellArray> verts, lines;
  vtkNew<vtkUnsignedCharArray> kind;
  vtkNew<vtkDoubleArray> dihedral;
  kind->SetName("FeatureKind");
  dihedral->SetName("Dihedral");
  // VTK orders cell data vertices first, then lines.
  for (int c : f.corners) {
    const vtkIdType p = point(c);
    verts->InsertNextCell(1, &p);
    kind->InsertNextValue(5);
    dihedral->InsertNextValue(0.0);
  }
  for (int e : f.featureEdges) {
    const mf::SurfaceEdge& edge = f.edges[static_cast<std::size_t>(e)];
    const vtkIdType p[2] = {point(edge.vertices[0]), point(edge.vertices[1])};
    lines->InsertNextCell(2, p);
    kind->InsertNextValue(static_cast<unsigned char>(edge.kind));
    dihedral->InsertNextValue(edge.dihedral);
  }
  out->SetPoints(points);
  out->SetVerts(verts);
  out->SetLines(lines);
  out->GetCellData()->AddArray(kind);
  out->GetCellData()->AddArray(dihedral);
  out->GetCellData()->SetActiveScalars("FeatureKind");
  vtkFieldData* fd = out->GetFieldData();
  mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), "ConvexEdges", f.count(mf::FeatureKind::Convex));
  mfvtk::addFieldValue(
    fd, vtkNew<vtkIntArray>(), "ConcaveEdges", f.count(mf::FeatureKind::Concave));
  mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), "Corners", static_cast<int>(f.corners.size()));
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "FeatureAngle", options.featureAngle);
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "RoundingWidth", options.roundingWidth);
}

// The optimisation report, after the input image's field data.
void fillFieldData(vtkFieldData* fd,
                   vtkFieldData* inputFieldData,
                   const mf::FrameFieldResult& result)
{
  fd->PassData(inputFieldData);
  mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), "Iterations", result.totalIterations);
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "FinalEnergy", result.finalEnergy);
  mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), "Aborted", result.aborted ? 1 : 0);
  vtkNew<vtkDoubleArray> history;
  history->SetName("EnergyHistory");
  history->SetNumberOfTuples(static_cast<vtkIdType>(result.energyHistory.size()));
  for (std::size_t k = 0; k < result.energyHistory.size(); ++k)
    history->SetValue(static_cast<vtkIdType>(k), result.energyHistory[k]);
  fd->AddArray(history);
  vtkNew<vtkIntArray> levelDims, levelIts, levelCG;
  vtkNew<vtkDoubleArray> levelSettled, levelCold; // counts summed over iterations (> 2^31 possible)
  vtkNew<vtkDoubleArray> levelSeconds, levelHeat, levelProjection, levelHeatCpu, levelProjectionCpu;
  levelDims->SetName("LevelDimensions");
  levelDims->SetNumberOfComponents(3);
  levelIts->SetName("LevelIterations");
  levelCG->SetName("LevelCGIterations");
  levelSeconds->SetName("LevelSeconds");
  levelHeat->SetName("LevelHeatSeconds");
  levelProjection->SetName("LevelProjectionSeconds");
  levelHeatCpu->SetName("LevelHeatCPUSeconds");
  levelProjectionCpu->SetName("LevelProjectionCPUSeconds");
  levelSettled->SetName("LevelSettledProjections");
  levelCold->SetName("LevelColdProjections");
  for (const auto& l : result.levels) {
    levelDims->InsertNextTypedTuple(l.dims.data());
    levelIts->InsertNextValue(l.iterations);
    levelCG->InsertNextValue(l.cgIterations);
    levelSeconds->InsertNextValue(l.seconds);
    levelHeat->InsertNextValue(l.heatSeconds);
    levelProjection->InsertNextValue(l.projectionSeconds);
    levelHeatCpu->InsertNextValue(l.heatCpuSeconds);
    levelProjectionCpu->InsertNextValue(l.projectionCpuSeconds);
    levelSettled->InsertNextValue(static_cast<double>(l.settledProjections));
    levelCold->InsertNextValue(static_cast<double>(l.coldProjections));
  }
  for (vtkDataArray* a : {static_cast<vtkDataArray*>(levelDims),
                          static_cast<vtkDataArray*>(levelIts),
                          static_cast<vtkDataArray*>(levelCG),
                          static_cast<vtkDataArray*>(levelSeconds),
                          static_cast<vtkDataArray*>(levelHeat),
                          static_cast<vtkDataArray*>(levelProjection),
                          static_cast<vtkDataArray*>(levelHeatCpu),
                          static_cast<vtkDataArray*>(levelProjectionCpu),
                          static_cast<vtkDataArray*>(levelSettled),
                          static_cast<vtkDataArray*>(levelCold)})
    fd->AddArray(a);
}
} // namespace

// ---------------------------------------------------------------------------------------------
vtkMFFrameField::vtkMFFrameField()
{
  // The kernel's defaults, so that the filter, the CLI and the kernel tests agree.
  const mf::FrameOptimizerOptions defaults;
  this->CoefficientScheme = static_cast<int>(mf::kDefaultConnectionScheme);
  this->MaximumIterations = defaults.maxIterations;
  this->TauMultiplier = defaults.tauMult;
  this->TauExponent = defaults.tauExp;
  this->RefineTau = defaults.refineTau;
  this->RelativeTolerance = defaults.relativeTolerance;
  this->CGMaximumIterations = defaults.cgMaxIterations;
  this->CGTolerance = defaults.cgTolerance;
  this->IdentityTransportTolerance = defaults.identityTolerance;
  this->CoarseToFine = defaults.coarseToFine;
  this->CoarsestSize = defaults.coarsestSize;
  this->MaximumCoarseHolonomy = defaults.maxCoarseHolonomy;
  this->InitialField = static_cast<int>(defaults.initialField);
  this->Seed = static_cast<int>(defaults.seed);
  this->FeatureAngle = mf::FeatureEdgeOptions().featureAngle;
  this->RoundingWidth = mf::FeatureEdgeOptions().roundingWidth;
  this->MaximumNormalBlend = mf::BoundaryVoxelOptions().maxBlend;
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkPolyData* vtkMFFrameField::GetFeatureEdges()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkMFFrameField::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

void vtkMFFrameField::SetBoundaryMeshData(vtkDataObject* mesh)
{
  this->SetInputData(1, mesh);
}

void vtkMFFrameField::SetBoundaryMeshConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

double vtkMFFrameField::EstimateMemory(double voxels, bool withCoefficients, bool singlePrecision)
{
  // The larger of the optimiser's peak (mf::frameOptimizerBytes, plus the decoded mask: 1 B per
  // voxel; the transports, A and PairValid are read in place) and the output's (226 B per
  // voxel, 118 B with float Frame, Rotation and SH, filled after the optimiser's work vectors are
  // freed), plus what vtkMFSingularities adds to the output (40 B). The coefficients image (172 B:
  // 3 quaternions, A, Mask, PairValid) counts when it is computed here, and 40 MiB for the process
  // itself (libraries, the mesh), so that the estimate is of the resident peak (benchPipeline
  // prints both).
  const double n = std::min(voxels, 9e18);
  const double optimizer =
    1.0 * n + mf::frameOptimizerBytes(static_cast<long long>(n), singlePrecision);
  const double output = (singlePrecision ? 118.0 + 40.0 : 226.0 + 40.0) * n;
  const double bytes =
    n * (withCoefficients ? 172.0 : 0.0) + std::max(optimizer, output) + 40.0 * 1024 * 1024;
  return bytes / (1024.0 * 1024.0);
}

int vtkMFFrameField::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0) {
    info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkMFFrameField::RequestInformation(vtkInformation*,
                                        vtkInformationVector** inputVector,
                                        vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT())) {
    // Image input: the same grid.
    int extent[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    if (inInfo->Has(vtkDataObject::ORIGIN()))
      outInfo->CopyEntry(inInfo, vtkDataObject::ORIGIN());
    if (inInfo->Has(vtkDataObject::SPACING()))
      outInfo->CopyEntry(inInfo, vtkDataObject::SPACING());
    return 1;
  }
  // Mesh input: the grid the internal coefficients will have (cubic voxels: from the mesh's box).
  // Depth is unused when VoxelSize is given (mf::VoxelLayout::validate checks the rest).
  if (!(this->VoxelSize > 0) && (this->Depth < 0 || this->Depth > 10)) {
    vtkErrorMacro("Depth must be in [0, 10] (2^(Depth+1) voxels along the longest side); got "
                  << this->Depth << ".");
    return 0;
  }
  try {
    mfvtk::setGridInformation(
      outInfo, mfvtk::informationGrid(this, inputVector, mfvtk::voxelLayoutOf(this), nullptr));
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

int vtkMFFrameField::RequestUpdateExtent(vtkInformation*,
                                         vtkInformationVector** inputVector,
                                         vtkInformationVector*)
{
  // The optimisation is global: always the whole input.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT())) {
    int extent[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  }
  return 1;
}

int vtkMFFrameField::RequestData(vtkInformation*,
                                 vtkInformationVector** inputVector,
                                 vtkInformationVector* outputVector)
{
  vtkDataObject* input0 = vtkDataObject::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* boundaryMesh = vtkUnstructuredGrid::GetData(inputVector[1], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkPolyData* features = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  features->Initialize();

  vtkSmartPointer<vtkImageData> coefficients = vtkImageData::SafeDownCast(input0);
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::SafeDownCast(input0);
  if (!coefficients && !mesh) {
    vtkErrorMacro("input 0 must be a coefficients image or a tetrahedral mesh");
    return 0;
  }
  const double limit = this->MaximumMemory > 0 ? this->MaximumMemory : availableMemoryMiB();
  const double progressCoefficients = mesh ? 0.4 : 0.0;
  try {
    const mf::FeatureEdgeOptions featureOptions{this->FeatureAngle, this->RoundingWidth};
    featureOptions.validate();
    mf::BoundaryVoxelOptions boundary;
    boundary.layer = this->BoundaryVoxels == BOUNDARY_NEIGHBOUR
                       ? mf::BoundaryVoxelOptions::Layer::MaskedNeighbour
                       : mf::BoundaryVoxelOptions::Layer::SurfaceCrossing;
    boundary.maxBlend = this->MaximumNormalBlend;
    boundary.validate();
    if (mesh) {
      boundaryMesh = mesh;
      coefficients = computeCoefficients(this, mesh, limit, progressCoefficients);
      if (!coefficients) {
        return 1; // aborted
      }
    }
    checkOptimizationMemory(coefficients, limit, this->SinglePrecision);
    mf::FrameFieldInput in = decodeCoefficients(coefficients);
    if (boundaryMesh && boundaryMesh->GetNumberOfCells() > 0) {
      in.surface = boundarySurface(boundaryMesh, featureOptions);
      fillFeatureEdges(features, in.surface.features(), featureOptions);
      in.boundary = boundary;
    }
    mf::FrameFieldResult result =
      optimize(in, mfvtk::frameOptimizerOptions(this, progressCoefficients, 1.0));
    fillPointData(
      output, coefficients, in, result, this->PassCoefficientArrays, this->SinglePrecision);
    fillFieldData(output->GetFieldData(), coefficients->GetFieldData(), result);
    if (boundaryMesh && boundaryMesh->GetNumberOfCells() > 0) { // export classifies the same
      mfvtk::addFieldValue(
        output->GetFieldData(), vtkNew<vtkDoubleArray>(), "FeatureAngle", this->FeatureAngle);
      mfvtk::addFieldValue(
        output->GetFieldData(), vtkNew<vtkDoubleArray>(), "RoundingWidth", this->RoundingWidth);
    }
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFFrameField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Depth: " << this->Depth << "\n"
     << indent << "VoxelSize: " << this->VoxelSize << "\n"
     << indent << "StretchedVoxels: " << this->StretchedVoxels << "\n"
     << indent << "FeatureAngle: " << this->FeatureAngle << "\n"
     << indent << "RoundingWidth: " << this->RoundingWidth << "\n"
     << indent << "BoundaryVoxels: " << this->BoundaryVoxels << "\n"
     << indent << "MaximumNormalBlend: " << this->MaximumNormalBlend << "\n"
     << indent << "CoefficientScheme: " << this->CoefficientScheme << "\n"
     << indent << "CoefficientCellMetric: " << this->CoefficientCellMetric << "\n"
     << indent << "MaximumIterations: " << this->MaximumIterations << "\n"
     << indent << "TauMultiplier: " << this->TauMultiplier << "\n"
     << indent << "TauExponent: " << this->TauExponent << "\n"
     << indent << "RefineTau: " << this->RefineTau << "\n"
     << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n"
     << indent << "CGMaximumIterations: " << this->CGMaximumIterations << "\n"
     << indent << "CGTolerance: " << this->CGTolerance << "\n"
     << indent << "IdentityTransportTolerance: " << this->IdentityTransportTolerance << "\n"
     << indent << "SinglePrecision: " << this->SinglePrecision << "\n"
     << indent << "CoarseToFine: " << this->CoarseToFine << "\n"
     << indent << "CoarsestSize: " << this->CoarsestSize << "\n"
     << indent << "MaximumCoarseHolonomy: " << this->MaximumCoarseHolonomy << "\n"
     << indent << "InitialField: " << this->InitialField << "\n"
     << indent << "Seed: " << this->Seed << "\n"
     << indent << "MaximumMemory: " << this->MaximumMemory << "\n"
     << indent << "PassCoefficientArrays: " << this->PassCoefficientArrays << "\n"
     << indent << "UseAllCores: " << this->UseAllCores << "\n"
     << indent << "ThreadNumber: " << this->ThreadNumber << "\n";
}
