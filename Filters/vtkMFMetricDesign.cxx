#include "vtkMFMetricDesign.h"

#include "vtkMFTetMeshConversion.h"

#include "mfError.h"
#include "mfMetric.h"
#include "mfMetricDesign.h"
#include "mfTetMesh.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMFMetricDesign);

static_assert(vtkMFMetricDesign::HARMONIC == static_cast<int>(mf::MetricDesignMode::Harmonic) &&
                vtkMFMetricDesign::LOW_CURVATURE ==
                  static_cast<int>(mf::MetricDesignMode::LowCurvature),
              "vtkMFMetricDesign::ModeType must follow mf::MetricDesignMode");

namespace {
const char* constraintTypeName(int type)
{
  switch (type) {
    case vtkMFMetricDesign::SIZE:
      return "size";
    case vtkMFMetricDesign::METRIC_SQRT:
      return "metric square root";
    case vtkMFMetricDesign::METRIC:
      return "metric";
  }
  return "unknown";
}

void checkSize(double size, const char* name)
{
  if (!std::isfinite(size) || size < 0.0) {
    std::ostringstream message;
    message << name << " must be finite and >= 0 (0 turns it off), got " << size;
    throw mf::InputError(message.str());
  }
}

// A at constraint point `id` from the chosen array (and the optional stretch arrays).
Eigen::Matrix3d constraintMetricSqrt(int type,
                                     vtkDataArray* array,
                                     vtkDataArray* direction,
                                     vtkDataArray* ratio,
                                     vtkIdType id)
{
  double c[9];
  array->GetTuple(id, c);
  if (type != vtkMFMetricDesign::SIZE) { // A or g: the conversion every user metric array takes
    return mf::metricSqrtFromTuple(c,
                                   array->GetNumberOfComponents(),
                                   type == vtkMFMetricDesign::METRIC,
                                   id,
                                   std::string("constraint array '") +
                                     (array->GetName() ? array->GetName() : "") + "'");
  }
  Eigen::Vector3d d = Eigen::Vector3d::UnitX();
  double r = 1.0;
  if (direction && ratio) {
    direction->GetTuple(id, d.data());
    r = ratio->GetTuple1(id);
  }
  try {
    return mf::stretchedMetricSqrt(c[0], d, r);
  } catch (const mf::InputError& e) { // its messages do not name the point
    std::ostringstream message;
    message << "constraint point " << id << ": " << e.what();
    throw mf::InputError(message.str());
  }
}
} // namespace

vtkMFMetricDesign::vtkMFMetricDesign()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
  this->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Size");
}

int vtkMFMetricDesign::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0) {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkMFMetricDesign::RequestData(vtkInformation*,
                                   vtkInformationVector** inputVector,
                                   vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkDataSet* points = vtkDataSet::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  try {
    checkSize(this->BoundarySize, "BoundarySize");
    checkSize(this->InteriorSize, "InteriorSize");
    const mf::TetMesh mesh = mfvtk::toTetMesh(input);
    std::vector<mf::MetricConstraint> constraints;
    if (this->BoundarySize > 0.0) {
      const Eigen::Matrix3d a = Eigen::Matrix3d::Identity() / this->BoundarySize;
      for (const int v : mf::boundaryVertices(mesh)) {
        constraints.push_back({v, a});
      }
    }
    if (points && points->GetNumberOfPoints() > 0) {
      int association = -1;
      vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
      if (!array || association != vtkDataObject::FIELD_ASSOCIATION_POINTS) {
        throw mf::InputError("the constraint points have no numeric point array to read the " +
                             std::string(constraintTypeName(this->ConstraintType)) +
                             " from (choose one with SetInputArrayToProcess(0, 1, ...))");
      }
      const int expected = this->ConstraintType == SIZE ? 1 : 9;
      const int components = array->GetNumberOfComponents();
      if (components != expected && !(this->ConstraintType == METRIC && components == 6)) {
        std::ostringstream message;
        message << "constraint array '" << (array->GetName() ? array->GetName() : "") << "' has "
                << components << " components; a " << constraintTypeName(this->ConstraintType)
                << " needs "
                << (this->ConstraintType == METRIC ? "6 or 9" : std::to_string(expected));
        throw mf::InputError(message.str());
      }
      vtkDataArray* direction = points->GetPointData()->GetArray("StretchDirection");
      vtkDataArray* ratio = points->GetPointData()->GetArray("StretchRatio");
      if ((direction || ratio) &&
          (!direction || !ratio || direction->GetNumberOfComponents() != 3 ||
           ratio->GetNumberOfComponents() != 1)) {
        throw mf::InputError("StretchDirection (3 components) and StretchRatio (1) must be given "
                             "together on the constraint points");
      }
      for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
        double x[3];
        points->GetPoint(i, x);
        const Eigen::Vector3d p(x[0], x[1], x[2]);
        if (!p.allFinite()) {
          std::ostringstream message;
          message << "constraint point " << i << " has a non-finite coordinate";
          throw mf::InputError(message.str());
        }
        constraints.push_back(
          {mf::nearestVertex(mesh, p),
           constraintMetricSqrt(this->ConstraintType, array, direction, ratio, i)});
      }
    }
    this->UpdateProgress(0.1);

    mf::MetricDesignOptions options;
    options.mode = static_cast<mf::MetricDesignMode>(this->Mode);
    options.interiorSize = this->InteriorSize;
    options.transitionLength = this->TransitionLength;
    options.grading = this->Grading;
    const mf::MetricDesignResult result = mf::designMetric(mesh, constraints, options);
    this->UpdateProgress(0.9);

    const vtkIdType n = input->GetNumberOfPoints();
    vtkNew<vtkDoubleArray> metric;
    metric->SetName("MetricSqrt");
    metric->SetNumberOfComponents(9);
    metric->SetNumberOfTuples(n);
    vtkNew<vtkUnsignedCharArray> constrained;
    constrained->SetName("Constrained");
    constrained->SetNumberOfTuples(n);
    constrained->FillValue(0);
    for (vtkIdType v = 0; v < n; ++v) {
      double c[9];
      mf::matrixToRowMajor9(result.metricSqrt[v], c);
      metric->SetTypedTuple(v, c);
    }
    for (const mf::MetricConstraint& c : constraints) {
      constrained->SetValue(c.vertex, 1);
    }
    output->ShallowCopy(input);
    output->GetPointData()->AddArray(metric);
    // The active tensors, so that ParaView's metric-array lists default to it downstream (where
    // Metric Connection adds the alphabetically earlier ConnectionWRecovered). Not SetTensors: it
    // would drop an active tensor array the input already had.
    output->GetPointData()->SetActiveTensors("MetricSqrt");
    output->GetPointData()->AddArray(constrained);
    const auto addValue = [output](const char* name, double value) {
      vtkNew<vtkDoubleArray> a;
      a->SetName(name);
      a->InsertNextValue(value);
      output->GetFieldData()->AddArray(a);
    };
    addValue("ConstrainedVertices", result.constrainedVertices);
    addValue("GradedVertices", result.gradedVertices);
    addValue("TransitionLength", result.transitionLength);
    vtkNew<vtkStringArray> mode;
    mode->SetName("MetricDesign");
    mode->InsertNextValue(mf::metricDesignModeName(options.mode));
    output->GetFieldData()->AddArray(mode);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< "Metric design: " << e.what());
    output->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFMetricDesign::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "Mode: " << mf::metricDesignModeName(static_cast<mf::MetricDesignMode>(this->Mode)) << "\n";
  os << indent << "ConstraintType: " << constraintTypeName(this->ConstraintType) << "\n";
  os << indent << "BoundarySize: " << this->BoundarySize << "\n";
  os << indent << "InteriorSize: " << this->InteriorSize << "\n";
  os << indent << "TransitionLength: " << this->TransitionLength << "\n";
  os << indent << "Grading: " << this->Grading << "\n";
}
