#include "vtkMFFrameField.h"

#include "vtkMFRotationCoefficients.h"
#include "vtkMFThreads.h"

#include "mfError.h"
#include "mfFrameOptimizer.h"
#include "mfMetric.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <vtksys/SystemInformation.hxx>

#include <atomic>
#include <cmath>
#include <cstring>
#include <exception>
#include <mutex>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkMFFrameField);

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
      self->errors += static_cast<const char*>(callData);
    } else if (event == vtkCommand::ProgressEvent) {
      const double p = *static_cast<double*>(callData);
      self->owner->UpdateProgress(self->from + (self->to - self->from) * p);
      if (self->owner->GetAbortExecute())
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
};

// Reads a point array of the coefficients image with the expected number of components.
vtkDataArray* requireArray(vtkImageData* image, const char* name, int components)
{
  vtkDataArray* a = image->GetPointData()->GetArray(name);
  if (!a) {
    throw mf::InputError(std::string("the coefficients image has no point array '") + name +
                         "' (expected the output of vtkMFRotationCoefficients)");
  }
  if (a->GetNumberOfComponents() != components ||
      a->GetNumberOfTuples() != image->GetNumberOfPoints()) {
    std::ostringstream msg;
    msg << "the point array '" << name << "' has " << a->GetNumberOfComponents()
        << " components and " << a->GetNumberOfTuples() << " tuples; expected " << components
        << " and " << image->GetNumberOfPoints();
    throw mf::InputError(msg.str());
  }
  return a;
}

mf::FrameFieldInput decodeCoefficients(vtkImageData* image)
{
  mf::FrameFieldInput in;
  int dims[3];
  image->GetDimensions(dims);
  if (image->GetNumberOfPoints() == 0) {
    throw mf::InputError("the coefficients image is empty");
  }
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  int extent[6];
  image->GetExtent(extent);
  for (int a = 0; a < 3; ++a) {
    in.grid.dims[a] = dims[a];
    in.grid.origin[a] = origin[a] + extent[2 * a] * spacing[a];
    in.grid.spacing[a] = spacing[a];
  }
  vtkDataArray* rotation[3];
  for (int a = 0; a < 3; ++a)
    rotation[a] = requireArray(image, kRotationNames[a], 4);
  vtkDataArray* mask = requireArray(image, "Mask", 1);
  vtkDataArray* metric = requireArray(image, "MetricSqrt", 9);
  vtkDataArray* valid = image->GetPointData()->GetArray("PairValid");
  if (valid) {
    requireArray(image, "PairValid", 3);
  }
  const vtkIdType n = image->GetNumberOfPoints();
  in.mask.resize(static_cast<std::size_t>(n));
  in.metricSqrt.resize(static_cast<std::size_t>(n));
  for (int a = 0; a < 3; ++a) {
    in.transport[a].resize(static_cast<std::size_t>(n));
    if (valid)
      in.pairValid[a].resize(static_cast<std::size_t>(n));
  }
  for (vtkIdType v = 0; v < n; ++v) {
    in.mask[v] = mask->GetComponent(v, 0) != 0 ? 1 : 0;
    double m[9];
    metric->GetTuple(v, m);
    in.metricSqrt[v] = mf::matrixFromRowMajor9(m);
    for (int a = 0; a < 3; ++a) {
      double q[4];
      rotation[a]->GetTuple(v, q);
      in.transport[a][v] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      if (valid)
        in.pairValid[a][v] = valid->GetComponent(v, a) != 0 ? 1 : 0;
    }
  }
  return in;
}

// Boundary triangles of a tet mesh (its outer surface; triangles only).
mf::BoundarySurface boundarySurface(vtkUnstructuredGrid* mesh)
{
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(mesh);
  surface->Update();
  vtkPolyData* poly = surface->GetOutput();
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  vtkCellArray* polys = poly->GetPolys();
  vtkNew<vtkIdList> ids;
  polys->InitTraversal();
  vtkIdType cell = 0;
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
    ++cell;
  }
  if (triangles.empty()) {
    throw mf::InputError("boundary mesh: it has no boundary faces (no tetrahedra?)");
  }
  return mf::BoundarySurface(std::move(triangles));
}

double availableMemoryMiB()
{
  vtksys::SystemInformation info;
  const double total = static_cast<double>(info.GetTotalPhysicalMemory());
  return total > 0 ? 0.75 * total : 4096.0;
}
} // namespace

// ---------------------------------------------------------------------------------------------
vtkMFFrameField::vtkMFFrameField()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

void vtkMFFrameField::SetBoundaryMeshData(vtkDataObject* mesh)
{
  this->SetInputData(1, mesh);
}

void vtkMFFrameField::SetBoundaryMeshConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

double vtkMFFrameField::EstimateMemory(double voxels, bool withCoefficients)
{
  // Decoded input 172 B per voxel, output arrays 226, the coefficients (when computed here) ~180,
  // plus the optimiser's own (mf::frameOptimizerBytes).
  const double perVoxel = 172.0 + 226.0 + (withCoefficients ? 180.0 : 0.0);
  const double bytes =
    voxels * perVoxel + mf::frameOptimizerBytes(static_cast<long long>(std::min(voxels, 9e18)));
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
  // Mesh input: the extent follows from Depth; origin and spacing from the mesh (RequestData).
  if (this->Depth < 0 || this->Depth > 10) {
    vtkErrorMacro("Depth must be in [0, 10] (2^(Depth+1) voxels per axis); got " << this->Depth
                                                                                 << ".");
    return 0;
  }
  const int n = 1 << (this->Depth + 1);
  const int extent[6] = {0, n - 1, 0, n - 1, 0, n - 1};
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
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
  output->Initialize();

  vtkSmartPointer<vtkImageData> coefficients = vtkImageData::SafeDownCast(input0);
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::SafeDownCast(input0);
  if (!coefficients && !mesh) {
    vtkErrorMacro("input 0 must be a coefficients image or a tetrahedral mesh");
    return 0;
  }
  if (mesh) {
    boundaryMesh = mesh;
  }
  const double limit = this->MaximumMemory > 0 ? this->MaximumMemory : availableMemoryMiB();

  // ---- 1. the coefficients (computed here for a mesh input) ----------------------------------
  const double progressCoefficients = mesh ? 0.4 : 0.0;
  if (mesh) {
    if (this->Depth < 0 || this->Depth > 10) {
      vtkErrorMacro("Depth must be in [0, 10] (2^(Depth+1) voxels per axis); got " << this->Depth
                                                                                   << ".");
      return 0;
    }
    const double voxels = std::pow(8.0, this->Depth + 1);
    const double need = EstimateMemory(voxels, true);
    if (need > limit) {
      vtkErrorMacro("depth " << this->Depth << " means " << voxels << " voxels and needs about "
                             << std::lround(need) << " MiB, more than the limit of "
                             << std::lround(limit)
                             << " MiB (MaximumMemory; 0 = 3/4 of the physical memory); refused "
                                "before allocating. Use a smaller Depth.");
      return 0;
    }
    vtkNew<vtkMFRotationCoefficients> coef;
    vtkNew<vtkUnstructuredGrid> copy;
    copy->ShallowCopy(mesh);
    coef->SetInputData(copy);
    coef->SetDepth(this->Depth);
    coef->SetScheme(this->CoefficientScheme);
    InnerFilterObserver observer;
    observer.owner = this;
    observer.from = 0.0;
    observer.to = progressCoefficients;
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
      vtkErrorMacro("rotation coefficients failed: " << observer.errors);
      return 0;
    }
    if (this->GetAbortExecute()) {
      return 1;
    }
    coefficients = coef->GetOutput();
  }

  // ---- 2. decode, check the memory, set up ----------------------------------------------------
  mf::FrameFieldInput in;
  try {
    int dims[3];
    coefficients->GetDimensions(dims);
    const double voxels = static_cast<double>(dims[0]) * dims[1] * dims[2];
    const double need = EstimateMemory(voxels, false);
    if (need > limit) {
      std::ostringstream msg;
      msg << "the grid " << dims[0] << " x " << dims[1] << " x " << dims[2] << " needs about "
          << std::lround(need) << " MiB for the optimisation, more than the limit of "
          << std::lround(limit) << " MiB (MaximumMemory); refused before allocating";
      throw mf::InputError(msg.str());
    }
    in = decodeCoefficients(coefficients);
    if (boundaryMesh && boundaryMesh->GetNumberOfCells() > 0) {
      in.surface = boundarySurface(boundaryMesh);
    }
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }

  mf::FrameOptimizerOptions opt;
  opt.maxIterations = this->MaximumIterations;
  opt.tauMult = this->TauMultiplier;
  opt.tauExp = this->TauExponent;
  opt.refineTau = this->RefineTau;
  opt.relativeTolerance = this->RelativeTolerance;
  opt.cgMaxIterations = this->CGMaximumIterations;
  opt.cgTolerance = this->CGTolerance;
  opt.coarseToFine = this->CoarseToFine;
  opt.coarsestSize = this->CoarsestSize;
  opt.maxCoarseHolonomy = this->MaximumCoarseHolonomy;
  opt.initialField =
    this->InitialField == INITIAL_RANDOM ? mf::InitialField::Random : mf::InitialField::Identity;
  opt.seed = static_cast<unsigned long long>(this->Seed);
  opt.parallelFor = vtkMFSMPParallelFor(this->UseAllCores, this->ThreadNumber);
  opt.progress = [this, progressCoefficients](double p) {
    this->UpdateProgress(progressCoefficients + (1.0 - progressCoefficients) * p);
    return !this->GetAbortExecute();
  };

  // ---- 3. optimise ------------------------------------------------------------------------------
  mf::FrameFieldResult result;
  try {
    result = mf::optimizeFrameField(in, opt);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  } catch (const std::bad_alloc&) {
    vtkErrorMacro("out of memory while optimising the frame field");
    return 0;
  }

  // ---- 4. output -----------------------------------------------------------------------------
  output->CopyStructure(coefficients);
  const vtkIdType n = coefficients->GetNumberOfPoints();
  auto make = [n](vtkDataArray* a, const char* name, int comps) {
    a->SetName(name);
    a->SetNumberOfComponents(comps);
    a->SetNumberOfTuples(n);
  };
  vtkNew<vtkDoubleArray> frame, rotation, sh, energy;
  vtkNew<vtkUnsignedCharArray> mask, constraint;
  make(frame, "Frame", 9);
  make(rotation, "Rotation", 9);
  make(sh, "SH", 9);
  make(energy, "Energy", 1);
  make(mask, "Mask", 1);
  make(constraint, "Constraint", 1);
  for (vtkIdType v = 0; v < n; ++v) {
    const bool inside = in.mask[v] != 0;
    const Eigen::Matrix3d R = result.rotation[v].toRotationMatrix();
    double r9[9], f9[9];
    mf::matrixToRowMajor9(R, r9);
    if (inside) {
      mf::matrixToRowMajor9(Eigen::Matrix3d(in.metricSqrt[v].ldlt().solve(R)), f9);
    } else {
      std::fill(f9, f9 + 9, 0.0);
    }
    frame->SetTypedTuple(v, f9);
    rotation->SetTypedTuple(v, r9);
    sh->SetTypedTuple(v, result.sh[v].data());
    energy->SetValue(v, result.localEnergy[v]);
    mask->SetValue(v, in.mask[v]);
    constraint->SetValue(v, static_cast<unsigned char>(result.kind[v]));
  }
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(frame);
  pd->AddArray(rotation);
  pd->AddArray(sh);
  pd->AddArray(energy);
  pd->AddArray(mask);
  pd->AddArray(constraint);
  for (const char* name :
       {kRotationNames[0], kRotationNames[1], kRotationNames[2], "PairValid", "MetricSqrt"}) {
    if (vtkDataArray* a = coefficients->GetPointData()->GetArray(name))
      pd->AddArray(a);
  }
  pd->SetActiveScalars("Energy");

  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(coefficients->GetFieldData());
  auto scalar = [fd](vtkDataArray* a, const char* name, double value) {
    a->SetName(name);
    a->SetNumberOfTuples(1);
    a->SetTuple1(0, value);
    fd->AddArray(a);
  };
  scalar(vtkNew<vtkIntArray>(), "Iterations", result.totalIterations);
  scalar(vtkNew<vtkDoubleArray>(), "FinalEnergy", result.finalEnergy);
  scalar(vtkNew<vtkIntArray>(), "Aborted", result.aborted ? 1 : 0);
  vtkNew<vtkDoubleArray> history;
  history->SetName("EnergyHistory");
  history->SetNumberOfTuples(static_cast<vtkIdType>(result.energyHistory.size()));
  for (std::size_t k = 0; k < result.energyHistory.size(); ++k)
    history->SetValue(static_cast<vtkIdType>(k), result.energyHistory[k]);
  fd->AddArray(history);
  vtkNew<vtkIntArray> levelDims, levelIts;
  vtkNew<vtkDoubleArray> levelSeconds;
  levelDims->SetName("LevelDimensions");
  levelDims->SetNumberOfComponents(3);
  levelIts->SetName("LevelIterations");
  levelSeconds->SetName("LevelSeconds");
  for (const auto& l : result.levels) {
    levelDims->InsertNextTypedTuple(l.dims.data());
    levelIts->InsertNextValue(l.iterations);
    levelSeconds->InsertNextValue(l.seconds);
  }
  fd->AddArray(levelDims);
  fd->AddArray(levelIts);
  fd->AddArray(levelSeconds);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFFrameField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Depth: " << this->Depth << "\n"
     << indent << "CoefficientScheme: " << this->CoefficientScheme << "\n"
     << indent << "MaximumIterations: " << this->MaximumIterations << "\n"
     << indent << "TauMultiplier: " << this->TauMultiplier << "\n"
     << indent << "TauExponent: " << this->TauExponent << "\n"
     << indent << "RefineTau: " << this->RefineTau << "\n"
     << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n"
     << indent << "CGMaximumIterations: " << this->CGMaximumIterations << "\n"
     << indent << "CGTolerance: " << this->CGTolerance << "\n"
     << indent << "CoarseToFine: " << this->CoarseToFine << "\n"
     << indent << "CoarsestSize: " << this->CoarsestSize << "\n"
     << indent << "MaximumCoarseHolonomy: " << this->MaximumCoarseHolonomy << "\n"
     << indent << "InitialField: " << this->InitialField << "\n"
     << indent << "Seed: " << this->Seed << "\n"
     << indent << "MaximumMemory: " << this->MaximumMemory << "\n"
     << indent << "UseAllCores: " << this->UseAllCores << "\n"
     << indent << "ThreadNumber: " << this->ThreadNumber << "\n";
}
