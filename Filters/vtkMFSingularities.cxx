#include "vtkMFSingularities.h"

#include "vtkMFArrays.h"

#include "mfError.h"
#include "mfMetric.h"
#include "mfSingularities.h"
#include "mfSphericalHarmonics.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMFSingularities);

namespace {
const char* const kKind = "frames";

// The point arrays of a frames image; Rotation is required, the rest optional.
struct FrameArrays
{
  vtkDataArray* rotation = nullptr;
  vtkDataArray* mask = nullptr;
  vtkDataArray* metric = nullptr;
  vtkDataArray* transport[3] = {nullptr, nullptr, nullptr};

  bool curved() const { return transport[0] && transport[1] && transport[2]; }
};

FrameArrays frameArrays(vtkImageData* image)
{
  FrameArrays arrays;
  arrays.rotation = mfvtk::imagePointArray(image, "Rotation", 9, kKind, "vtkMFFrameField");
  arrays.mask = mfvtk::imagePointArray(image, "Mask", 1, kKind, nullptr);
  arrays.metric = mfvtk::imagePointArray(image, "MetricSqrt", 9, kKind, nullptr);
  const char* const names[3] = {"RotationXPlus", "RotationYPlus", "RotationZPlus"};
  for (int a = 0; a < 3; ++a)
    arrays.transport[a] = mfvtk::imagePointArray(image, names[a], 4, kKind, nullptr);
  return arrays;
}

// The kernel's input, decoded from the arrays.
struct FramesInput
{
  mf::VoxelGrid grid;
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<unsigned char> mask;
  std::vector<Eigen::Quaterniond> transports; ///< 3 per voxel; empty for a flat grid
  std::vector<Eigen::Matrix3d> metric;        ///< empty without MetricSqrt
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

FramesInput decodeFrames(vtkImageData* image, mf::VoxelGrid grid, const FrameArrays& arrays)
{
  FramesInput in;
  in.grid = grid;
  const vtkIdType n = image->GetNumberOfPoints();
  const bool curved = arrays.curved();
  in.rotations.resize(static_cast<std::size_t>(n));
  in.mask.assign(static_cast<std::size_t>(n), 1);
  if (curved)
    in.transports.resize(static_cast<std::size_t>(3 * n));
  if (arrays.metric)
    in.metric.resize(static_cast<std::size_t>(n));
  for (vtkIdType v = 0; v < n; ++v) {
    if (arrays.mask)
      in.mask[v] = arrays.mask->GetComponent(v, 0) != 0 ? 1 : 0;
    if (!in.mask[v])
      continue;
    in.rotations[v] = checkedRotation(arrays.rotation, v);
    if (curved) {
      for (int a = 0; a < 3; ++a) {
        double q[4];
        arrays.transport[a]->GetTuple(v, q);
        in.transports[3 * v + a] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      }
    }
    if (arrays.metric) {
      double m9[9];
      arrays.metric->GetTuple(v, m9);
      in.metric[v] = mf::matrixFromRowMajor9(m9);
    }
  }
  return in;
}

mf::SingularityGraph extract(const FramesInput& in, double alignmentThreshold)
{
  mf::SingularityOptions options;
  options.alignmentThreshold = alignmentThreshold;
  if (!in.metric.empty()) {
    // Frame axes R_i are coordinates in the g-orthonormal basis A^-1 e_i: a world direction d
    // is A d there.
    const std::vector<Eigen::Matrix3d>& metric = in.metric;
    options.localDirection = [&metric](int v, const Eigen::Vector3d& d) {
      return Eigen::Vector3d(metric[static_cast<std::size_t>(v)] * d);
    };
  }
  return mf::extractSingularities(in.grid, in.rotations, in.mask, in.transports, options);
}

// Curve counts by valence, for the field data.
struct CurveCounts
{
  int valence3 = 0, valence5 = 0, other = 0;
};

// One polyline per curve with the cell arrays Valence, Type, Length, Closed.
CurveCounts fillCurves(vtkPolyData* output, const mf::SingularityGraph& graph)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(graph.points.size()));
  for (std::size_t k = 0; k < graph.points.size(); ++k)
    points->SetPoint(static_cast<vtkIdType>(k), graph.points[k].data());
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> valence, type;
  vtkNew<vtkDoubleArray> length;
  vtkNew<vtkUnsignedCharArray> closed;
  valence->SetName("Valence");
  type->SetName("Type");
  length->SetName("Length");
  closed->SetName("Closed");
  CurveCounts counts;
  for (const mf::SingularCurve& c : graph.curves) {
    lines->InsertNextCell(static_cast<vtkIdType>(c.points.size()));
    for (int p : c.points)
      lines->InsertCellPoint(p);
    const int val = mf::singularityValence(c.type);
    valence->InsertNextValue(val);
    type->InsertNextValue(static_cast<int>(c.type));
    length->InsertNextValue(c.length);
    closed->InsertNextValue(c.closed ? 1 : 0);
    (val == 3 ? counts.valence3 : val == 5 ? counts.valence5 : counts.other) += 1;
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(valence);
  output->GetCellData()->AddArray(type);
  output->GetCellData()->AddArray(length);
  output->GetCellData()->AddArray(closed);
  output->GetCellData()->SetActiveScalars("Valence");
  return counts;
}

void fillFieldData(vtkFieldData* fd, const mf::SingularityGraph& graph, const CurveCounts& counts)
{
  const double curves = static_cast<double>(graph.curves.size());
  mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), "NumberOfCurves", curves);
  mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), "Valence3Curves", counts.valence3);
  mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), "Valence5Curves", counts.valence5);
  mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), "OtherCurves", counts.other);
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "TotalLength", graph.totalLength);
  mfvtk::addFieldValue(
    fd, vtkNew<vtkDoubleArray>(), "LoopsTested", static_cast<double>(graph.loopsTested));
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "MaxHolonomyAngle", graph.maxHolonomyAngle);
  mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), "MaxResidualAngle", graph.maxResidualAngle);
  vtkNew<vtkIntArray> edges;
  edges->SetName("SingularEdges");
  edges->SetNumberOfComponents(mf::SingularityTypeCount);
  edges->SetNumberOfTuples(1);
  for (int t = 0; t < mf::SingularityTypeCount; ++t)
    edges->SetTypedComponent(0, t, graph.edgeCounts[t]);
  fd->AddArray(edges);
}
} // namespace

int vtkMFSingularities::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkMFSingularities::RequestData(vtkInformation*,
                                    vtkInformationVector** inputVector,
                                    vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  mf::SingularityGraph graph;
  try {
    const mf::VoxelGrid grid = mfvtk::voxelGridOf(image, kKind);
    const FrameArrays arrays = frameArrays(image);
    if (!arrays.curved()) {
      vtkWarningMacro("the frames image has no transports (RotationXPlus/YPlus/ZPlus): the grid is "
                      "taken as flat (R_qp = I)");
    }
    graph = extract(decodeFrames(image, grid, arrays), this->AlignmentThreshold);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const CurveCounts counts = fillCurves(output, graph);
  fillFieldData(output->GetFieldData(), graph, counts);
  return 1;
}

void vtkMFSingularities::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AlignmentThreshold: " << this->AlignmentThreshold << "\n";
}
