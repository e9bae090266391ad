#include "vtkMFRotationCoefficients.h"

#include "vtkMFTetMeshConversion.h"

#include "mfConnection.h"
#include "mfError.h"
#include "mfMetric.h"
#include "mfTetMesh.h"
#include "mfTransport.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMFRotationCoefficients);

namespace {
constexpr int kMaximumDepth = 10; // 2048^3 voxels: far beyond any machine; refuse, don't clamp
const char* const kRotationNames[3] = {"RotationXPlus", "RotationYPlus", "RotationZPlus"};

std::vector<Eigen::Matrix3d> readMetric(vtkInformation* info,
                                        vtkDataArray* array,
                                        int association,
                                        vtkDataSet* input)
{
  const std::string name = info && info->Has(vtkDataObject::FIELD_NAME())
                             ? info->Get(vtkDataObject::FIELD_NAME())
                             : "MetricSqrt";
  if (!array) {
    throw mf::InputError(
      "missing point array '" + name +
      "' (the metric square root A, 9 components; run vtkMFMetricField / `metricfields metric` "
      "first)");
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS) {
    throw mf::InputError("array '" + name + "' is not a point array");
  }
  // toMatrices checks components, tuples and finiteness (naming the tuple); mf::Connection then
  // checks symmetry and definiteness (naming the point and the matrix).
  return mfvtk::toMatrices(array, input->GetNumberOfPoints(), name.c_str());
}

/// Stops the worker threads early once an error or an abort was seen.
struct SharedState
{
  std::mutex mutex;
  std::string error;
  bool failed = false;

  void fail(const std::string& message)
  {
    std::lock_guard<std::mutex> lock(this->mutex);
    if (!this->failed) {
      this->failed = true;
      this->error = message;
    }
  }
};
} // namespace

vtkMFRotationCoefficients::vtkMFRotationCoefficients()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MetricSqrt");
}

void vtkMFRotationCoefficients::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Depth: " << this->Depth << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "UseCustomBounds: " << this->UseCustomBounds << "\n";
  os << indent << "Bounds: " << this->Bounds[0] << " " << this->Bounds[1] << " " << this->Bounds[2]
     << " " << this->Bounds[3] << " " << this->Bounds[4] << " " << this->Bounds[5] << "\n";
  os << indent << "Epsilon: " << this->Epsilon << "\n";
  os << indent << "MaximumSubdivisionDepth: " << this->MaximumSubdivisionDepth << "\n";
  os << indent
     << "Scheme: " << mf::connectionSchemeName(static_cast<mf::ConnectionScheme>(this->Scheme))
     << "\n";
  os << indent << "MaximumNumberOfVoxels: " << this->MaximumNumberOfVoxels << "\n";
}

int vtkMFRotationCoefficients::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

bool vtkMFRotationCoefficients::ComputeGridDimensions(int dims[3])
{
  const bool explicitDims =
    this->Dimensions[0] > 0 && this->Dimensions[1] > 0 && this->Dimensions[2] > 0;
  if (explicitDims) {
    std::copy(this->Dimensions, this->Dimensions + 3, dims);
  } else {
    if (this->Dimensions[0] != 0 || this->Dimensions[1] != 0 || this->Dimensions[2] != 0) {
      vtkErrorMacro("Dimensions must be all > 0 (explicit voxel counts) or all 0 (use Depth); got "
                    << this->Dimensions[0] << " " << this->Dimensions[1] << " "
                    << this->Dimensions[2] << ".");
      return false;
    }
    if (this->Depth < 0 || this->Depth > kMaximumDepth) {
      vtkErrorMacro("Depth " << this->Depth << " is outside [0, " << kMaximumDepth
                             << "] (depth d means 2^(d+1) voxels per axis).");
      return false;
    }
    dims[0] = dims[1] = dims[2] = 2 << this->Depth;
  }
  const double voxels = static_cast<double>(dims[0]) * dims[1] * dims[2];
  if (voxels > static_cast<double>(this->MaximumNumberOfVoxels)) {
    vtkErrorMacro("The grid " << dims[0] << " x " << dims[1] << " x " << dims[2] << " has "
                              << voxels << " voxels, more than MaximumNumberOfVoxels = "
                              << this->MaximumNumberOfVoxels << " (about 170 bytes each); "
                              << "refusing before allocating.");
    return false;
  }
  return true;
}

int vtkMFRotationCoefficients::RequestInformation(vtkInformation*,
                                                  vtkInformationVector**,
                                                  vtkInformationVector* outputVector)
{
  // The extent depends only on the parameters; origin and spacing depend on the mesh's bounding
  // box (known in RequestData) unless custom bounds are given.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int dims[3];
  if (!this->ComputeGridDimensions(dims)) {
    return 0;
  }
  const int extent[6] = {0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1};
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  double origin[3] = {0.0, 0.0, 0.0}, spacing[3] = {1.0, 1.0, 1.0};
  if (this->UseCustomBounds) {
    for (int a = 0; a < 3; ++a) {
      spacing[a] = (this->Bounds[2 * a + 1] - this->Bounds[2 * a]) / dims[a];
      origin[a] = this->Bounds[2 * a] + 0.5 * spacing[a];
    }
  }
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  return 1;
}

int vtkMFRotationCoefficients::RequestData(vtkInformation*,
                                           vtkInformationVector** inputVector,
                                           vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);

  // ---- parameters (before anything large is allocated) --------------------------------------
  int dims[3];
  if (!this->ComputeGridDimensions(dims)) {
    return 0;
  }
  if (!(this->Epsilon > 0.0) || !std::isfinite(this->Epsilon)) {
    vtkErrorMacro("Epsilon must be finite and > 0; got " << this->Epsilon << ".");
    return 0;
  }
  if (this->MaximumSubdivisionDepth < 1 || this->MaximumSubdivisionDepth > 40) {
    vtkErrorMacro("MaximumSubdivisionDepth must be in [1, 40]; got "
                  << this->MaximumSubdivisionDepth << ".");
    return 0;
  }
  if (this->UseCustomBounds) {
    for (int a = 0; a < 3; ++a) {
      const double lo = this->Bounds[2 * a], hi = this->Bounds[2 * a + 1];
      if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
        vtkErrorMacro("Bounds must satisfy min < max on every axis; axis " << a << " has [" << lo
                                                                           << ", " << hi << "].");
        return 0;
      }
    }
  }

  // ---- kernel objects --------------------------------------------------------------------------
  const auto scheme = static_cast<mf::ConnectionScheme>(this->Scheme);
  mf::TetMesh mesh;
  std::unique_ptr<mf::Connection> connection;
  try {
    mesh = mfvtk::toTetMesh(input);
    int association = -1;
    vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
    std::vector<Eigen::Matrix3d> metric =
      readMetric(this->GetInputArrayInformation(0), array, association, input);
    connection.reset(new mf::Connection(mesh, std::move(metric), scheme));
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  this->UpdateProgress(0.02);

  double box[6];
  if (this->UseCustomBounds) {
    std::copy(this->Bounds, this->Bounds + 6, box);
  } else {
    for (int a = 0; a < 3; ++a) {
      box[2 * a] = std::numeric_limits<double>::infinity();
      box[2 * a + 1] = -std::numeric_limits<double>::infinity();
    }
    for (const Eigen::Vector3d& x : mesh.points) {
      for (int a = 0; a < 3; ++a) {
        box[2 * a] = std::min(box[2 * a], x[a]);
        box[2 * a + 1] = std::max(box[2 * a + 1], x[a]);
      }
    }
  }
  double spacing[3], origin[3];
  for (int a = 0; a < 3; ++a) {
    spacing[a] = (box[2 * a + 1] - box[2 * a]) / dims[a];
    origin[a] = box[2 * a] + 0.5 * spacing[a];
  }

  // ---- output arrays --------------------------------------------------------------------------
  output->Initialize();
  output->SetExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  vtkNew<vtkDoubleArray> rotations[3];
  for (int a = 0; a < 3; ++a) {
    rotations[a]->SetName(kRotationNames[a]);
    rotations[a]->SetNumberOfComponents(4);
    rotations[a]->SetNumberOfTuples(n);
  }
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName("PairValid");
  valid->SetNumberOfComponents(3);
  valid->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> metricOut;
  metricOut->SetName("MetricSqrt");
  metricOut->SetNumberOfComponents(9);
  metricOut->SetNumberOfTuples(n);
  std::vector<int> centreTet(static_cast<std::size_t>(n), -1);
  // Raw pointers: the worker threads write disjoint tuples of pre-sized arrays.
  double* rotationData[3] = {
    rotations[0]->GetPointer(0), rotations[1]->GetPointer(0), rotations[2]->GetPointer(0)};
  unsigned char* validData = valid->GetPointer(0);
  unsigned char* maskData = mask->GetPointer(0);
  double* metricData = metricOut->GetPointer(0);

  // ParaView 5.11's VTK defaults to the sequential backend; STDThread is always compiled in.
  if (std::strcmp(vtkSMPTools::GetBackend(), "Sequential") == 0) {
    vtkSMPTools::SetBackend("STDThread");
  }

  const int nx = dims[0], ny = dims[1];
  auto centre = [&](vtkIdType v, int& i, int& j, int& k) {
    i = static_cast<int>(v % nx);
    j = static_cast<int>((v / nx) % ny);
    k = static_cast<int>(v / (static_cast<vtkIdType>(nx) * ny));
    return Eigen::Vector3d(
      origin[0] + i * spacing[0], origin[1] + j * spacing[1], origin[2] + k * spacing[2]);
  };
  SharedState shared;
  const mf::Connection& conn = *connection;
  const mf::TetMesh& tetMesh = mesh;

  // Work in batches so that progress and abort are handled on this thread between them.
  const vtkIdType batch = std::max<vtkIdType>(4096, n / 64);
  auto runBatches = [&](double progressFrom, double progressTo, auto&& work) -> bool {
    for (vtkIdType b0 = 0; b0 < n; b0 += batch) {
      const vtkIdType b1 = std::min(n, b0 + batch);
      vtkSMPTools::For(b0, b1, [&](vtkIdType begin, vtkIdType end) {
        if (shared.failed) {
          return;
        }
        try {
          work(begin, end);
        } catch (const std::exception& e) {
          shared.fail(e.what());
        }
      });
      if (shared.failed) {
        return false;
      }
      this->UpdateProgress(progressFrom + (progressTo - progressFrom) * double(b1) / double(n));
#if VTK_MAJOR_VERSION > 9 || (VTK_MAJOR_VERSION == 9 && VTK_MINOR_VERSION >= 2)
      if (this->CheckAbort()) {
        return false;
      }
#else
      if (this->GetAbortExecute()) {
        return false;
      }
#endif
    }
    return true;
  };

  // ---- 1. locate the voxel centres (exact; the tie-break rule makes it cell-order independent)
  bool ok = runBatches(0.02, 0.1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v) {
      int i, j, k;
      const Eigen::Vector3d x = centre(v, i, j, k);
      const int tet = tetMesh.findTet(x);
      centreTet[static_cast<std::size_t>(v)] = tet;
      maskData[v] = tet >= 0 ? 1 : 0;
      double* a9 = metricData + 9 * v;
      if (tet >= 0) {
        mf::matrixToRowMajor9(conn.metricSqrt(tet, x), a9);
      } else {
        std::fill(a9, a9 + 9, 0.0);
      }
    }
  });

  // ---- 2. transports to the +x, +y, +z neighbours
  mf::TransportSettings settings;
  settings.epsilon = this->Epsilon;
  settings.maxDepth = this->MaximumSubdivisionDepth;
  // vtkSMPThreadLocal copies an exemplar into every thread's slot, so the element must be
  // copyable: a (null) shared_ptr is, a unique_ptr is not.
  vtkSMPThreadLocal<std::shared_ptr<mf::MeshTransporter>> transporters;
  const vtkIdType stride[3] = {1, nx, static_cast<vtkIdType>(nx) * ny};
  if (ok) {
    ok = runBatches(0.1, 1.0, [&](vtkIdType begin, vtkIdType end) {
      std::shared_ptr<mf::MeshTransporter>& transporter = transporters.Local();
      if (!transporter) {
        transporter.reset(new mf::MeshTransporter(tetMesh, conn, settings));
      }
      for (vtkIdType v = begin; v < end; ++v) {
        int c[3];
        const Eigen::Vector3d q = centre(v, c[0], c[1], c[2]);
        const int qTet = centreTet[static_cast<std::size_t>(v)];
        for (int a = 0; a < 3; ++a) {
          const vtkIdType w = v + stride[a];
          double* quatOut = rotationData[a] + 4 * v;
          validData[3 * v + a] = 0;
          quatOut[0] = 1.0; // identity unless the pair is valid
          quatOut[1] = quatOut[2] = quatOut[3] = 0.0;
          if (qTet >= 0 && c[a] + 1 < dims[a] && centreTet[static_cast<std::size_t>(w)] >= 0) {
            Eigen::Vector3d p = q;
            p[a] = origin[a] + (c[a] + 1) * spacing[a];
            const mf::SegmentTransport t = transporter->transport(q, p, qTet);
            if (t.valid) {
              const Eigen::Vector4d quat = mf::quaternionFromRotation(t.rotation);
              std::copy(quat.data(), quat.data() + 4, quatOut);
              validData[3 * v + a] = 1;
            }
          }
        }
      }
    });
  }
  if (shared.failed) {
    vtkErrorMacro(<< "rotation coefficients failed: " << shared.error);
    output->Initialize();
    return 0;
  }
  if (!ok) { // aborted: no partial result
    output->Initialize();
    return 1;
  }

  mf::TransportStats stats;
  long long tetsVisited = 0;
  for (auto& t : transporters) {
    if (t) {
      stats += t->statistics();
      tetsVisited += static_cast<long long>(t->tetsVisited());
    }
  }
  vtkIdType invalidPairs = 0;
  for (vtkIdType v = 0; v < n; ++v) {
    int c[3];
    centre(v, c[0], c[1], c[2]);
    for (int a = 0; a < 3; ++a) {
      if (c[a] + 1 < dims[a] && !validData[3 * v + a]) {
        ++invalidPairs;
      }
    }
  }
  if (stats.depthCapHits > 0) {
    vtkWarningMacro(<< stats.depthCapHits << " transport sub-steps reached the subdivision cap "
                    << this->MaximumSubdivisionDepth << " without meeting Epsilon = "
                    << this->Epsilon << " (W is rough at this scale, or Epsilon is too small).");
  }

  vtkPointData* pd = output->GetPointData();
  for (int a = 0; a < 3; ++a) {
    pd->AddArray(rotations[a]);
  }
  pd->AddArray(valid);
  pd->AddArray(mask);
  pd->AddArray(metricOut);
  pd->SetActiveScalars("Mask");

  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkDoubleArray> boundsArray;
  boundsArray->SetName("VoxelBounds");
  boundsArray->SetNumberOfTuples(6);
  for (int c = 0; c < 6; ++c) {
    boundsArray->SetValue(c, box[c]);
  }
  fd->AddArray(boundsArray);
  vtkNew<vtkIntArray> depthArray;
  depthArray->SetName("Depth");
  const bool explicitDims =
    this->Dimensions[0] > 0 && this->Dimensions[1] > 0 && this->Dimensions[2] > 0;
  depthArray->InsertNextValue(explicitDims ? -1 : this->Depth);
  fd->AddArray(depthArray);
  vtkNew<vtkDoubleArray> epsArray;
  epsArray->SetName("Epsilon");
  epsArray->InsertNextValue(this->Epsilon);
  fd->AddArray(epsArray);
  vtkNew<vtkStringArray> schemeArray;
  schemeArray->SetName("ConnectionScheme");
  schemeArray->InsertNextValue(mf::connectionSchemeName(scheme));
  fd->AddArray(schemeArray);
  vtkNew<vtkIdTypeArray> invalidArray;
  invalidArray->SetName("InvalidPairs");
  invalidArray->InsertNextValue(invalidPairs);
  fd->AddArray(invalidArray);
  vtkNew<vtkIdTypeArray> capArray;
  capArray->SetName("SubdivisionCapHits");
  capArray->InsertNextValue(static_cast<vtkIdType>(stats.depthCapHits));
  fd->AddArray(capArray);
  vtkNew<vtkIdTypeArray> evalArray;
  evalArray->SetName("WEvaluations");
  evalArray->InsertNextValue(static_cast<vtkIdType>(stats.evaluations));
  fd->AddArray(evalArray);
  vtkNew<vtkIdTypeArray> visitedArray;
  visitedArray->SetName("TetsVisited");
  visitedArray->InsertNextValue(static_cast<vtkIdType>(tetsVisited));
  fd->AddArray(visitedArray);
  this->UpdateProgress(1.0);
  return 1;
}
