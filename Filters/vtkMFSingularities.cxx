#include "vtkMFSingularities.h"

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

vtkStandardNewMacro(vtkMFSingularities);

namespace {
vtkDataArray* pointArray(vtkImageData* image, const char* name, int components, bool required)
{
  vtkDataArray* a = image->GetPointData()->GetArray(name);
  if (!a) {
    if (required) {
      throw mf::InputError(std::string("the frames image has no point array '") + name +
                           "' (expected the output of vtkMFFrameField)");
    }
    return nullptr;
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

  mf::VoxelGrid grid;
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<unsigned char> mask;
  std::vector<Eigen::Quaterniond> transports;
  std::vector<Eigen::Matrix3d> metric;
  mf::SingularityGraph graph;
  try {
    if (image->GetNumberOfPoints() == 0) {
      throw mf::InputError("the frames image is empty");
    }
    int dims[3], extent[6];
    double origin[3], spacing[3];
    image->GetDimensions(dims);
    image->GetExtent(extent);
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    for (int a = 0; a < 3; ++a) {
      grid.dims[a] = dims[a];
      grid.origin[a] = origin[a] + extent[2 * a] * spacing[a];
      grid.spacing[a] = spacing[a];
    }
    const vtkIdType n = image->GetNumberOfPoints();
    vtkDataArray* rotation = pointArray(image, "Rotation", 9, true);
    vtkDataArray* maskArray = pointArray(image, "Mask", 1, false);
    vtkDataArray* metricArray = pointArray(image, "MetricSqrt", 9, false);
    vtkDataArray* transport[3] = {pointArray(image, "RotationXPlus", 4, false),
                                  pointArray(image, "RotationYPlus", 4, false),
                                  pointArray(image, "RotationZPlus", 4, false)};
    const bool curved = transport[0] && transport[1] && transport[2];
    if (!curved) {
      vtkWarningMacro("the frames image has no transports (RotationXPlus/YPlus/ZPlus): the grid is "
                      "taken as flat (R_qp = I)");
    }
    rotations.resize(static_cast<std::size_t>(n));
    mask.assign(static_cast<std::size_t>(n), 1);
    if (curved)
      transports.resize(static_cast<std::size_t>(3 * n));
    if (metricArray)
      metric.resize(static_cast<std::size_t>(n));
    for (vtkIdType v = 0; v < n; ++v) {
      if (maskArray)
        mask[v] = maskArray->GetComponent(v, 0) != 0 ? 1 : 0;
      if (!mask[v])
        continue;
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
      rotations[v] = mf::quaternionFromMatrix(R);
      if (curved) {
        for (int a = 0; a < 3; ++a) {
          double q[4];
          transport[a]->GetTuple(v, q);
          transports[3 * v + a] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
        }
      }
      if (metricArray) {
        double m9[9];
        metricArray->GetTuple(v, m9);
        metric[v] = mf::matrixFromRowMajor9(m9);
      }
    }
    mf::SingularityOptions options;
    options.alignmentThreshold = this->AlignmentThreshold;
    if (metricArray) {
      // Frame axes R_i are coordinates in the g-orthonormal basis A^-1 e_i: a world direction d
      // is A d there.
      options.localDirection = [&metric](int v, const Eigen::Vector3d& d) {
        return Eigen::Vector3d(metric[static_cast<std::size_t>(v)] * d);
      };
    }
    graph = mf::extractSingularities(grid, rotations, mask, transports, options);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }

  // ---- polylines ---------------------------------------------------------------------------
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
  int v3 = 0, v5 = 0, other = 0;
  for (const mf::SingularCurve& c : graph.curves) {
    lines->InsertNextCell(static_cast<vtkIdType>(c.points.size()));
    for (int p : c.points)
      lines->InsertCellPoint(p);
    const int val = mf::singularityValence(c.type);
    valence->InsertNextValue(val);
    type->InsertNextValue(static_cast<int>(c.type));
    length->InsertNextValue(c.length);
    closed->InsertNextValue(c.closed ? 1 : 0);
    (val == 3 ? v3 : val == 5 ? v5 : other) += 1;
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(valence);
  output->GetCellData()->AddArray(type);
  output->GetCellData()->AddArray(length);
  output->GetCellData()->AddArray(closed);
  output->GetCellData()->SetActiveScalars("Valence");

  vtkFieldData* fd = output->GetFieldData();
  auto scalar = [fd](vtkDataArray* a, const char* name, double value) {
    a->SetName(name);
    a->SetNumberOfTuples(1);
    a->SetTuple1(0, value);
    fd->AddArray(a);
  };
  scalar(vtkNew<vtkIntArray>(), "NumberOfCurves", static_cast<double>(graph.curves.size()));
  scalar(vtkNew<vtkIntArray>(), "Valence3Curves", v3);
  scalar(vtkNew<vtkIntArray>(), "Valence5Curves", v5);
  scalar(vtkNew<vtkIntArray>(), "OtherCurves", other);
  scalar(vtkNew<vtkDoubleArray>(), "TotalLength", graph.totalLength);
  scalar(vtkNew<vtkDoubleArray>(), "LoopsTested", static_cast<double>(graph.loopsTested));
  scalar(vtkNew<vtkDoubleArray>(), "MaxHolonomyAngle", graph.maxHolonomyAngle);
  scalar(vtkNew<vtkDoubleArray>(), "MaxResidualAngle", graph.maxResidualAngle);
  vtkNew<vtkIntArray> edges;
  edges->SetName("SingularEdges");
  edges->SetNumberOfComponents(mf::SingularityTypeCount);
  edges->SetNumberOfTuples(1);
  for (int t = 0; t < mf::SingularityTypeCount; ++t)
    edges->SetTypedComponent(0, t, graph.edgeCounts[t]);
  fd->AddArray(edges);
  return 1;
}

void vtkMFSingularities::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AlignmentThreshold: " << this->AlignmentThreshold << "\n";
}
