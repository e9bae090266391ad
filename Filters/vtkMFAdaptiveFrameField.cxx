#include "vtkMFAdaptiveFrameField.h"

#include "vtkMFArrays.h"
#include "vtkMFFrameOptimizerOptions.h"
#include "vtkMFSingularGraphOutput.h"
#include "vtkMFTetMeshConversion.h"

#include "mfAdaptiveFrameField.h"
#include "mfCellMetric.h"
#include "mfError.h"
#include "mfFrameOptimizer.h"
#include "mfInputFile.h"
#include "mfMetric.h"
#include "mfTransport.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Dense>

#include <memory>
#include <unordered_map>

vtkStandardNewMacro(vtkMFAdaptiveFrameField);

namespace {
// The kernel's input: the tet mesh, its connection from the metric array, the boundary surface.
struct KernelInput
{
  mf::CellMetric cellMetric; // checked first, as in vtkMFRotationCoefficients
  mf::TetMesh mesh;
  std::unique_ptr<mf::Connection> connection;
  mf::BoundarySurface surface;

  KernelInput(vtkInformation* arrayInfo,
              vtkDataArray* array,
              int association,
              vtkUnstructuredGrid* input,
              vtkMFAdaptiveFrameField* filter)
    : cellMetric(mfvtk::cellMetricOf(filter->GetCellMetric())),
      mesh(mfvtk::toTetMesh(input)),
      connection(mfvtk::meshConnection(arrayInfo,
                                       array,
                                       association,
                                       input,
                                       this->mesh,
                                       static_cast<mf::ConnectionScheme>(filter->GetScheme()),
                                       this->cellMetric)),
      surface(mf::meshBoundarySurface(this->mesh))
  {
  }
};

// The frame arrays of vtkMFFrameField, filled per leaf (cells) or per voxel (points).
struct FrameArrays
{
  vtkNew<vtkDoubleArray> frame, rotation, sh, energy;
  vtkNew<vtkUnsignedCharArray> mask, constraint;
  vtkNew<vtkIntArray> depth;

  explicit FrameArrays(vtkIdType n)
  {
    auto make = [n](vtkDataArray* a, const char* name, int comps) {
      a->SetName(name);
      a->SetNumberOfComponents(comps);
      a->SetNumberOfTuples(n);
    };
    make(frame, "Frame", 9);
    make(rotation, "Rotation", 9);
    make(sh, "SH", 9);
    make(energy, "Energy", 1);
    make(mask, "Mask", 1);
    make(constraint, "Constraint", 1);
    make(depth, "Depth", 1);
  }
  /// Tuple i from leaf `leaf` (-1 or masked: identity, zero frame).
  void set(vtkIdType i, const mf::AdaptiveFrameField& r, int leaf)
  {
    const mf::OctreeSolve& s = r.solve;
    const bool in = leaf >= 0 && s.coefficients.mask[leaf];
    double r9[9], f9[9];
    const Eigen::Matrix3d R =
      in ? s.field.rotation[leaf].toRotationMatrix() : Eigen::Matrix3d::Identity();
    mf::matrixToRowMajor9(R, r9);
    if (in)
      mf::matrixToRowMajor9(Eigen::Matrix3d(s.coefficients.metricSqrt[leaf].ldlt().solve(R)), f9);
    else
      std::fill(f9, f9 + 9, 0.0);
    rotation->SetTypedTuple(i, r9);
    frame->SetTypedTuple(i, f9);
    const mf::SH9 x = in ? s.field.sh[leaf] : mf::SH9::Zero();
    sh->SetTypedTuple(i, x.data());
    energy->SetValue(i, in ? s.field.localEnergy[leaf] : 0.0);
    mask->SetValue(i, in ? 1 : 0);
    constraint->SetValue(i, in ? static_cast<unsigned char>(s.field.kind[leaf]) : 0);
    depth->SetValue(i, leaf >= 0 ? r.tree->node(s.leaves.nodes[leaf]).level - 1 : -1);
  }
  void addTo(vtkDataSetAttributes* d, bool withMask)
  {
    for (vtkDataArray* a :
         std::initializer_list<vtkDataArray*>{frame, rotation, sh, energy, constraint, depth})
      d->AddArray(a);
    if (withMask)
      d->AddArray(mask);
    d->SetActiveScalars("Energy");
  }
};

// Output 0: the inside leaves as voxels sharing their corner points.
void fillLeaves(vtkUnstructuredGrid* out, const mf::AdaptiveFrameField& r)
{
  const mf::Octree& t = *r.tree;
  const mf::OctreeSolve& s = r.solve;
  const int m = t.maxLevel();
  const mf::VoxelGrid finest = t.levelGrid(m);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::unordered_map<long long, vtkIdType> pointOf;
  vtkNew<vtkCellArray> cells;
  std::vector<int> inside;
  for (int l = 0; l < static_cast<int>(s.leaves.nodes.size()); ++l)
    if (s.coefficients.mask[l])
      inside.push_back(l);
  FrameArrays arrays(static_cast<vtkIdType>(inside.size()));
  for (std::size_t c = 0; c < inside.size(); ++c) {
    const mf::OctreeNode& d = t.node(s.leaves.nodes[inside[c]]);
    const int size = 1 << (m - d.level);
    vtkIdType ids[8];
    for (int o = 0; o < 8; ++o) {
      const int x = (d.ijk[0] + (o & 1)) * size, y = (d.ijk[1] + ((o >> 1) & 1)) * size,
                z = (d.ijk[2] + ((o >> 2) & 1)) * size;
      const long long key =
        (static_cast<long long>(z) << 42) | (static_cast<long long>(y) << 21) | x;
      auto it = pointOf.find(key);
      if (it == pointOf.end()) {
        const Eigen::Vector3d p = finest.corner(x, y, z);
        it = pointOf.emplace(key, points->InsertNextPoint(p[0], p[1], p[2])).first;
      }
      ids[o] = it->second;
    }
    cells->InsertNextCell(8, ids);
    arrays.set(static_cast<vtkIdType>(c), r, inside[c]);
  }
  out->SetPoints(points);
  out->SetCells(VTK_VOXEL, cells);
  arrays.addTo(out->GetCellData(), false);
}

// Output 1: the uniform grid of `level`, each voxel from the leaf containing its centre.
void fillResampled(vtkImageData* out, const mf::AdaptiveFrameField& r, int level)
{
  const mf::VoxelGrid g = r.tree->levelGrid(level);
  out->SetDimensions(g.dims[0], g.dims[1], g.dims[2]);
  out->SetOrigin(g.origin[0], g.origin[1], g.origin[2]);
  out->SetSpacing(g.spacing[0], g.spacing[1], g.spacing[2]);
  const std::vector<int> leafOf = mf::resampleOctreeLeaves(*r.tree, r.solve.leaves, level);
  FrameArrays arrays(static_cast<vtkIdType>(leafOf.size()));
  for (std::size_t v = 0; v < leafOf.size(); ++v)
    arrays.set(static_cast<vtkIdType>(v), r, leafOf[v]);
  arrays.addTo(out->GetPointData(), true);
}

void addReport(vtkFieldData* fd, const mf::AdaptiveFrameField& r)
{
  long long inside = 0;
  int iterations = 0;
  for (unsigned char m : r.solve.coefficients.mask)
    inside += m;
  vtkNew<vtkDoubleArray> leaves, its, seconds, coefficientSeconds;
  leaves->SetName("LevelLeaves");
  its->SetName("LevelIterations");
  seconds->SetName("LevelSeconds");
  coefficientSeconds->SetName("LevelCoefficientSeconds");
  for (const mf::OctreeLevelReport& l : r.solve.levels) {
    leaves->InsertNextValue(static_cast<double>(l.leaves));
    its->InsertNextValue(l.iterations);
    seconds->InsertNextValue(l.seconds);
    coefficientSeconds->InsertNextValue(l.coefficientSeconds);
    iterations += l.iterations;
  }
  for (vtkDataArray* a : {leaves.Get(), its.Get(), seconds.Get(), coefficientSeconds.Get()})
    fd->AddArray(a);
  mfvtk::addFieldValue(
    fd, vtkNew<vtkDoubleArray>(), "Leaves", static_cast<double>(r.solve.leaves.size()));
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "InsideLeaves", static_cast<double>(inside));
  mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), "Iterations", iterations);
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "FinalEnergy", r.solve.field.finalEnergy);
  double refine = 0, solve = 0, singular = 0;
  for (const mf::AdaptivePass& p : r.passes) {
    refine += p.refineSeconds;
    solve += p.solveSeconds;
    singular += p.singularSeconds;
  }
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "RefineSeconds", refine);
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "SolveSeconds", solve);
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "SingularSeconds", singular);
}
} // namespace

vtkMFAdaptiveFrameField::vtkMFAdaptiveFrameField()
{
  this->SetNumberOfOutputPorts(3);
  // The kernel's defaults (IdentityTransportTolerance is this filter's own, see the header).
  this->Scheme = static_cast<int>(mf::kDefaultConnectionScheme);
  this->Epsilon = mf::kDefaultTransportEpsilon;
  this->MaximumIterations = mf::FrameOptimizerOptions().maxIterations;
  this->MaximumNormalBlend = mf::BoundaryVoxelOptions().maxBlend;
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MetricSqrt");
}

vtkImageData* vtkMFAdaptiveFrameField::GetResampledOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* vtkMFAdaptiveFrameField::GetSingularGraphOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
}

int vtkMFAdaptiveFrameField::FillOutputPortInformation(int port, vtkInformation* info)
{
  const char* type = port == 0 ? "vtkUnstructuredGrid" : port == 1 ? "vtkImageData" : "vtkPolyData";
  info->Set(vtkDataObject::DATA_TYPE_NAME(), type);
  return 1;
}

int vtkMFAdaptiveFrameField::EffectiveResampleDepth() const
{
  return this->ResampleDepth >= 0 ? this->ResampleDepth : std::min(this->Depth, 6);
}

int vtkMFAdaptiveFrameField::RequestInformation(vtkInformation*,
                                                vtkInformationVector**,
                                                vtkInformationVector* outputVector)
{
  const int d = this->EffectiveResampleDepth();
  if (d < 0 || d > 10)
    return 1; // refused in RequestData
  const int n = (1 << (d + 1)) - 1;
  const int extent[6] = {0, n, 0, n, 0, n};
  outputVector->GetInformationObject(1)->Set(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

bool vtkMFAdaptiveFrameField::KernelOptions(mf::AdaptiveFrameFieldOptions& o)
{
  if (this->Depth < 0 || this->Depth > 12) {
    vtkErrorMacro("Depth must be in [0, 12]; got " << this->Depth << ".");
    return false;
  }
  const int resample = this->EffectiveResampleDepth();
  if (resample < 0 || resample > 10) {
    vtkErrorMacro("ResampleDepth must be -1 or in [0, 10]; got " << this->ResampleDepth << ".");
    return false;
  }
  for (int d : {this->InteriorDepth,
                this->BoundaryDepth,
                this->MetricDepth,
                this->HolonomyDepth,
                this->SingularDepth})
    if (d < -2 || d > 12) {
      vtkErrorMacro("the criteria's depths must be -1 (off) or in [0, 12]; got " << d << ".");
      return false;
    }
  o.finestLevel = this->Depth + 1;
  auto level = [this](int d) { return d == -2 ? this->Depth + 1 : d < 0 ? -1 : d + 1; };
  o.refinement.minimumLevel = std::max(0, level(this->InteriorDepth));
  o.refinement.boundaryLevel = level(this->BoundaryDepth);
  o.refinement.boundaryBand = this->BoundaryBand;
  o.refinement.metricLevel = level(this->MetricDepth);
  o.refinement.metricThreshold = this->MetricThreshold;
  o.refinement.holonomyLevel = level(this->HolonomyDepth);
  o.refinement.holonomyThreshold = this->HolonomyThreshold;
  o.refinement.singularLevel = level(this->SingularDepth);
  o.refinement.singularBand = this->SingularBand;
  o.maxNormalBlend = this->MaximumNormalBlend;
  o.coefficients.epsilon = this->Epsilon;
  o.frames = mfvtk::frameOptimizerOptions(this, 0.05, 0.95);
  o.coefficients.parallelFor = o.frames.parallelFor;
  o.resampleLevel = resample + 1; // a depth is the tree level minus one
  o.memoryLimit =
    this->MaximumMemory > 0 ? this->MaximumMemory * 1024.0 * 1024.0 : mf::defaultMemoryLimit();
  return true;
}

int vtkMFAdaptiveFrameField::EstimateSize(vtkUnstructuredGrid* input)
{
  mf::AdaptiveFrameFieldOptions o;
  if (!input) {
    vtkErrorMacro("EstimateSize needs a mesh.");
    return 0;
  }
  if (!this->KernelOptions(o))
    return 0;
  try {
    int association = -1;
    vtkDataArray* array = this->GetInputArrayToProcess(0, input, association);
    const KernelInput in(this->GetInputArrayInformation(0), array, association, input, this);
    const auto estimate = std::make_shared<const mf::AdaptiveSizeEstimate>(
      mf::estimateAdaptiveFrameField(in.mesh, *in.connection, in.surface, o));
    const mf::AdaptiveSizeEstimate& e = *estimate;
    this->EstimatedLeaves = e.passes.back().leaves;
    this->EstimatedFirstPassLeaves = e.passes.size() > 1 ? e.passes.front().leaves : 0.0;
    this->EstimateLacksSingularBand = e.singularBandMissing;
    this->EstimatedResampledVoxels = e.resampledVoxels;
    this->EstimatedMemory = e.bytes / (1024.0 * 1024.0);
    this->Estimate = estimate;
    this->EstimateInput = input;
    this->EstimateTime = std::max(this->GetMTime(), input->GetMTime());
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

int vtkMFAdaptiveFrameField::RequestData(vtkInformation*,
                                         vtkInformationVector** inputVector,
                                         vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* leaves = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkImageData* image = vtkImageData::GetData(outputVector, 1);
  vtkPolyData* graph = vtkPolyData::GetData(outputVector, 2);
  mf::AdaptiveFrameFieldOptions o;
  if (!this->KernelOptions(o))
    return 0;
  mf::AdaptiveFrameField r;
  try {
    int association = -1;
    vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
    const KernelInput in(this->GetInputArrayInformation(0), array, association, input, this);
    if (this->Estimate && input == this->EstimateInput &&
        std::max(this->GetMTime(), input->GetMTime()) == this->EstimateTime)
      o.knownEstimate = this->Estimate.get();
    this->UpdateProgress(0.05);
    r = mf::adaptiveFrameField(in.mesh, *in.connection, in.surface, o);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  fillLeaves(leaves, r);
  fillResampled(image, r, o.resampleLevel);
  mfvtk::fillSingularGraph(graph, r.network, r.graph, false);
  mfvtk::SingularEdgeSummary summary;
  summary.loopsTested = r.counts.loopsTested;
  summary.edgeCounts = r.counts.edgeCounts;
  summary.maxHolonomyAngle = r.counts.maxHolonomyAngle;
  mfvtk::fillSingularGraphFieldData(graph->GetFieldData(), summary, r.graph);
  for (vtkDataObject* o : {static_cast<vtkDataObject*>(leaves),
                           static_cast<vtkDataObject*>(image),
                           static_cast<vtkDataObject*>(graph)}) {
    addReport(o->GetFieldData(), r);
    mfvtk::addConnectionScheme(o->GetFieldData(), this->Scheme);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFAdaptiveFrameField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Depth: " << this->Depth << "\n"
     << indent << "InteriorDepth: " << this->InteriorDepth << "\n"
     << indent << "BoundaryDepth: " << this->BoundaryDepth << "\n"
     << indent << "MetricDepth: " << this->MetricDepth << "\n"
     << indent << "HolonomyDepth: " << this->HolonomyDepth << "\n"
     << indent << "HolonomyThreshold: " << this->HolonomyThreshold << "\n"
     << indent << "SingularDepth: " << this->SingularDepth << "\n"
     << indent << "BoundaryBand: " << this->BoundaryBand << "\n"
     << indent << "SingularBand: " << this->SingularBand << "\n"
     << indent << "MetricThreshold: " << this->MetricThreshold << "\n"
     << indent << "MaximumNormalBlend: " << this->MaximumNormalBlend << "\n"
     << indent << "ResampleDepth: " << this->ResampleDepth << "\n"
     << indent << "Scheme: " << this->Scheme << "\n"
     << indent << "CellMetric: " << this->CellMetric << "\n"
     << indent << "Epsilon: " << this->Epsilon << "\n"
     << indent << "MaximumIterations: " << this->MaximumIterations << "\n"
     << indent << "IdentityTransportTolerance: " << this->IdentityTransportTolerance << "\n"
     << indent << "UseAllCores: " << this->UseAllCores << "\n"
     << indent << "ThreadNumber: " << this->ThreadNumber << "\n"
     << indent << "MaximumMemory: " << this->MaximumMemory << "\n";
}
