#include "vtkMFSingularities.h"

#include "vtkMFArrays.h"
#include "vtkMFSingularGraphOutput.h"
#include "vtkMFTetMeshConversion.h"

#include "mfError.h"
#include "mfMetric.h"
#include "mfRotation.h"
#include "mfSingularGraph.h"
#include "mfSingularities.h"
#include "mfTetSingularities.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMFSingularities);

namespace {
const char* const kKind = "frames";
const char* const kCoefficientsKind = "coefficients";

// The point arrays of a frames image; Rotation is required, the rest optional.
struct FrameArrays
{
  vtkDataArray* rotation = nullptr;
  vtkDataArray* mask = nullptr;
  vtkDataArray* metric = nullptr;
  vtkDataArray* transport[3] = {nullptr, nullptr, nullptr};

  bool curved() const { return transport[0] && transport[1] && transport[2]; }
};

// The coefficients image on port 1 must be the frames' own voxel grid.
void checkSameGrid(const mf::VoxelGrid& frames, vtkImageData* coefficients)
{
  const mf::VoxelGrid other = mfvtk::voxelGridOf(coefficients, kCoefficientsKind);
  bool same = frames.dims == other.dims;
  for (int a = 0; a < 3 && same; ++a) {
    const double h = frames.spacing[a];
    same = std::abs(other.spacing[a] - h) <= 1e-9 * std::abs(h) &&
           std::abs(other.origin[a] - frames.origin[a]) <= 1e-6 * std::abs(h);
  }
  if (!same) {
    std::ostringstream msg;
    msg << "the coefficients image (input 1) is not the frames' voxel grid: " << other.dims[0]
        << " x " << other.dims[1] << " x " << other.dims[2] << " voxels from origin ("
        << other.origin.transpose() << ") spacing (" << other.spacing.transpose()
        << "), the frames " << frames.dims[0] << " x " << frames.dims[1] << " x " << frames.dims[2]
        << " from (" << frames.origin.transpose() << ") spacing (" << frames.spacing.transpose()
        << ")";
    throw mf::InputError(msg.str());
  }
}

// Rotation and Mask from the frames image; the transports and MetricSqrt from the coefficients
// image when one is given (where they are then required), else from the frames image.
FrameArrays frameArrays(vtkImageData* image, vtkImageData* coefficients)
{
  FrameArrays arrays;
  arrays.rotation = mfvtk::imagePointArray(image, "Rotation", 9, kKind, "vtkMFFrameField");
  arrays.mask = mfvtk::imagePointArray(image, "Mask", 1, kKind, nullptr);
  vtkImageData* source = coefficients ? coefficients : image;
  const char* kind = coefficients ? kCoefficientsKind : kKind;
  const char* producer = coefficients ? "vtkMFRotationCoefficients" : nullptr;
  arrays.metric = mfvtk::imagePointArray(source, "MetricSqrt", 9, kind, nullptr);
  const char* const names[3] = {"RotationXPlus", "RotationYPlus", "RotationZPlus"};
  for (int a = 0; a < 3; ++a)
    arrays.transport[a] = mfvtk::imagePointArray(source, names[a], 4, kind, producer);
  return arrays;
}

// The kernel's input: the rotations and the mask decoded (33 bytes per voxel), the transports and
// A read in place from their double arrays (copied only for other array types), so that this
// stage does not hold a second copy of the coefficients (168 bytes per voxel).
struct FramesInput
{
  mf::VoxelGrid grid;
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<unsigned char> mask;
  mf::TransportArrays transports; ///< all null for a flat grid
  const double* metric = nullptr; ///< row-major A, 9 per voxel; null without MetricSqrt
  std::array<std::vector<double>, 3> transportCopy; ///< values of non-double transport arrays
  std::vector<double> metricCopy;                   ///< values of a non-double MetricSqrt
};

Eigen::Quaterniond checkedRotation(vtkDataArray* rotation, vtkIdType v)
{
  double r9[9];
  rotation->GetTuple(v, r9);
  const Eigen::Matrix3d R = mf::matrixFromRowMajor9(r9);
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      R.determinant() < 0) {
    std::ostringstream msg;
    msg << "Rotation at voxel " << v << " is not a rotation matrix: [" << R.row(0) << "; "
        << R.row(1) << "; " << R.row(2) << "]";
    throw mf::InputError(msg.str());
  }
  return mf::quaternionFromMatrix(R);
}

void decodeFrames(vtkImageData* image, const FrameArrays& arrays, FramesInput& in)
{
  const vtkIdType n = image->GetNumberOfPoints();
  in.rotations.resize(static_cast<std::size_t>(n));
  in.mask.assign(static_cast<std::size_t>(n), 1);
  for (vtkIdType v = 0; v < n; ++v) {
    if (arrays.mask)
      in.mask[v] = arrays.mask->GetComponent(v, 0) != 0 ? 1 : 0;
    if (in.mask[v])
      in.rotations[v] = checkedRotation(arrays.rotation, v);
  }
  if (arrays.curved()) {
    for (int a = 0; a < 3; ++a)
      in.transports.axis[a] = mfvtk::doubleValues(arrays.transport[a], in.transportCopy[a]);
  }
  if (arrays.metric)
    in.metric = mfvtk::doubleValues(arrays.metric, in.metricCopy);
}

mf::SingularityOptions extractionOptions(const FramesInput& in, double alignmentThreshold)
{
  mf::SingularityOptions options;
  options.alignmentThreshold = alignmentThreshold;
  if (const double* metric = in.metric) {
    // Frame axes R_i are coordinates in the g-orthonormal basis A^-1 e_i: a world direction d
    // is A d there.
    options.localDirection = [metric](int v, const Eigen::Vector3d& d) {
      return Eigen::Vector3d(mf::matrixFromRowMajor9(metric + 9 * static_cast<std::size_t>(v)) * d);
    };
  }
  return options;
}

// The voxel field's singular edges as a network, with the transports of `coefficients` if given
// (else of the image); `flat` is set when neither has them.
mf::SingularNetwork voxelNetwork(vtkImageData* image,
                                 vtkImageData* coefficients,
                                 double alignmentThreshold,
                                 mfvtk::SingularEdgeSummary& summary,
                                 bool& flat)
{
  const mf::VoxelGrid grid = mfvtk::voxelGridOf(image, kKind);
  if (coefficients)
    checkSameGrid(grid, coefficients);
  const FrameArrays arrays = frameArrays(image, coefficients);
  flat = !arrays.curved();
  FramesInput in;
  in.grid = grid;
  decodeFrames(image, arrays, in);
  const mf::SingularityOptions options = extractionOptions(in, alignmentThreshold);
  const mf::SingularityGraph edges =
    mf::extractSingularitiesInPlace(in.grid, in.rotations, in.mask, in.transports, options);
  summary = {edges.loopsTested, edges.edgeCounts, edges.maxHolonomyAngle, edges.maxResidualAngle};
  return mf::voxelSingularNetwork(edges, in.grid, in.rotations, in.mask, options);
}

// The .perm rows of the field array FaceMatchings (5 integer components: a b p1 p2 p3).
std::vector<mf::FaceMatching> faceMatchingRows(vtkDataArray* array)
{
  if (array->GetNumberOfComponents() != 5) {
    throw mf::InputError("the field array FaceMatchings has " +
                         std::to_string(array->GetNumberOfComponents()) +
                         " components, expected 5 (tet a, tet b, p1, p2, p3)");
  }
  std::vector<mf::FaceMatching> rows;
  for (vtkIdType r = 0; r < array->GetNumberOfTuples(); ++r) {
    int v[5];
    for (int c = 0; c < 5; ++c) {
      const double x = array->GetComponent(r, c);
      if (!(std::abs(x) < 2e9) || x != std::round(x)) {
        throw mf::InputError("FaceMatchings row " + std::to_string(r) + ": component " +
                             std::to_string(c) + " is not an integer");
      }
      v[c] = static_cast<int>(x);
    }
    rows.push_back({v[0], v[1], {{v[2], v[3], v[4]}}});
  }
  return rows;
}

// The per-tet field's singular edges as a network: frames from the cell array Frame, matchings
// from the field array FaceMatchings or recomputed from the frames.
mf::SingularNetwork tetNetwork(vtkUnstructuredGrid* input,
                               double alignmentThreshold,
                               mfvtk::SingularEdgeSummary& summary)
{
  const mf::TetMesh mesh = mfvtk::toTetMesh(input);
  vtkDataArray* frame = input->GetCellData()->GetArray("Frame");
  if (!frame) {
    throw mf::InputError("the tets have no cell array 'Frame' (9 components, row-major F whose "
                         "columns are the frame vectors)");
  }
  const mf::TetFrames frames = mf::decomposeFrames(
    mesh, mfvtk::toMatrices(frame, mesh.numberOfTets(), "the cell array Frame"));
  vtkDataArray* listed = input->GetFieldData()->GetArray("FaceMatchings");
  const mf::TetFaceMatchings matchings =
    listed ? mf::tetMatchingsFromList(mesh, faceMatchingRows(listed))
           : mf::matchTetFrames(mesh, frames);
  const mf::TetSingularities edges =
    mf::extractTetSingularities(mesh, frames, matchings, alignmentThreshold);
  summary = {edges.loopsTested,
             edges.edgeCounts,
             0.0,
             edges.maxResidualAngle,
             edges.huggingEdges,
             edges.totalLength};
  return mf::tetSingularNetwork(mesh, frames, edges);
}
} // namespace

vtkMFSingularities::vtkMFSingularities()
{
  this->SetNumberOfInputPorts(2);
}

void vtkMFSingularities::SetCoefficientsData(vtkDataObject* coefficients)
{
  this->SetInputData(1, coefficients);
}

void vtkMFSingularities::SetCoefficientsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkMFSingularities::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1) {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkMFSingularities::RequestData(vtkInformation*,
                                    vtkInformationVector** inputVector,
                                    vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkImageData* coefficients = vtkImageData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  mf::SingularNetwork network;
  mfvtk::SingularEdgeSummary summary;
  mf::SingularGraph graph;
  try {
    if (vtkImageData* image = vtkImageData::SafeDownCast(input)) {
      bool flat = false;
      network = voxelNetwork(image, coefficients, this->AlignmentThreshold, summary, flat);
      if (flat) {
        vtkWarningMacro("the frames image has no transports (RotationXPlus/YPlus/ZPlus) and no "
                        "coefficients image is on input 1: the grid is taken as flat (R_qp = I)");
      }
    } else if (vtkUnstructuredGrid* tets = vtkUnstructuredGrid::SafeDownCast(input)) {
      if (coefficients) {
        throw mf::InputError("a coefficients image (input 1) goes with a frames image; the tets "
                             "carry their own matchings");
      }
      network = tetNetwork(tets, this->AlignmentThreshold, summary);
    } else {
      throw mf::InputError("the input is neither a frames image nor a tet mesh");
    }
    this->UpdateProgress(0.5);
    mf::SingularGraphOptions graphOptions;
    graphOptions.alignmentThreshold = this->AlignmentThreshold;
    graphOptions.smoothingIterations = this->SmoothingIterations;
    graphOptions.junctionCoreLength = this->JunctionCoreLength;
    graph = mf::buildSingularGraph(network, graphOptions);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  mfvtk::fillSingularGraph(output, network, graph, this->OutputRawEdges);
  mfvtk::fillSingularGraphFieldData(output->GetFieldData(), summary, graph);
  return 1;
}

void vtkMFSingularities::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AlignmentThreshold: " << this->AlignmentThreshold << "\n"
     << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n"
     << indent << "JunctionCoreLength: " << this->JunctionCoreLength << "\n"
     << indent << "OutputRawEdges: " << this->OutputRawEdges << "\n";
}
