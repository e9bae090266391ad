#include "vtkMFMetricField.h"

#include "vtkMFTetMeshConversion.h"

#include "mfError.h"
#include "mfMeshQuality.h"
#include "mfMetric.h"
#include "mfTetMesh.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkMFMetricField);

static_assert(vtkMFMetricField::PRESET_CONSTANT == static_cast<int>(mf::MetricPreset::Constant) &&
                vtkMFMetricField::PRESET_LAYERS_2D ==
                  static_cast<int>(mf::MetricPreset::Layers2D) &&
                vtkMFMetricField::PRESET_LAYERS_ISOTROPIC ==
                  static_cast<int>(mf::MetricPreset::LayersIsotropic) &&
                vtkMFMetricField::PRESET_RADIAL == static_cast<int>(mf::MetricPreset::Radial),
              "vtkMFMetricField::PresetType must follow mf::MetricPreset");

namespace {
const char* sourceName(int source)
{
  switch (source) {
    case vtkMFMetricField::PRESET:
      return "preset";
    case vtkMFMetricField::CONSTANT:
      return "constant matrix";
    case vtkMFMetricField::ARRAY:
      return "point array";
    case vtkMFMetricField::SIZE_FIELD:
      return "size field";
  }
  return "unknown";
}

// SetInputArrayToProcess(0, ...) must have been called before GetInputArrayToProcess is asked.
void requireArrayChosen(vtkInformation* info, const char* use)
{
  if (!info->Has(vtkDataObject::FIELD_NAME()) &&
      !info->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE())) {
    throw mf::InputError(std::string("no input array chosen for the ") + use +
                         " (choose a point array with SetInputArrayToProcess)");
  }
}

// `array` and `association` are what GetInputArrayToProcess(0, ...) returned. It must exist and
// be a point array (a cell array would silently change the meaning of "per point") with one tuple
// per point (an array built in memory need not have; reading past its end is undefined).
vtkDataArray* checkedPointArray(vtkInformation* info,
                                vtkDataSet* input,
                                vtkDataArray* array,
                                int association,
                                vtkIdType numberOfPoints,
                                const char* use)
{
  if (!array) {
    std::ostringstream msg;
    const char* name =
      info->Has(vtkDataObject::FIELD_NAME()) ? info->Get(vtkDataObject::FIELD_NAME()) : nullptr;
    // GetInputArrayToProcess only finds numeric arrays: say so when the name is a string array.
    vtkAbstractArray* other =
      name && input ? input->GetPointData()->GetAbstractArray(name) : nullptr;
    if (other) {
      msg << "point array '" << name << "' for the " << use << " is not numeric (a "
          << other->GetClassName() << ")";
      throw mf::InputError(msg.str());
    }
    msg << "missing input array";
    if (name) {
      msg << " '" << name << "'";
    }
    msg << " for the " << use;
    throw mf::InputError(msg.str());
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS) {
    throw mf::InputError(std::string("array '") + (array->GetName() ? array->GetName() : "") +
                         "' for the " + use + " is not a point array");
  }
  if (array->GetNumberOfTuples() != numberOfPoints) {
    std::ostringstream msg;
    msg << "array '" << (array->GetName() ? array->GetName() : "") << "' for the " << use << " has "
        << array->GetNumberOfTuples() << " tuples for " << numberOfPoints << " points";
    throw mf::InputError(msg.str());
  }
  return array;
}

std::string arrayLabel(vtkDataArray* array)
{
  return std::string("array '") + (array->GetName() ? array->GetName() : "(unnamed)") + "'";
}

// Progress of a loop over the points, in 20 steps.
struct PointProgress
{
  vtkAlgorithm* filter;
  vtkIdType n;
  vtkIdType step;
  PointProgress(vtkAlgorithm* f, vtkIdType count) : filter(f), n(count), step(count / 20 + 1) {}
  void operator()(vtkIdType i) const
  {
    if (i % step == 0) {
      filter->UpdateProgress(static_cast<double>(i) / n);
    }
  }
};

// ---- the sources: A at every point, written into `result` (n tuples of 9) --------------------

void presetMetric(vtkUnstructuredGrid* input,
                  const mf::TetMesh& mesh,
                  mf::MetricPreset preset,
                  double k,
                  const PointProgress& progress,
                  vtkDoubleArray* result)
{
  double b[6];
  input->GetBounds(b);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(b[0], b[2], b[4]),
                                Eigen::Vector3d(b[1], b[3], b[5]));
  double out[9];
  for (vtkIdType i = 0; i < result->GetNumberOfTuples(); ++i) {
    mf::matrixToRowMajor9(mf::presetMetricSqrt(preset, k, mesh.points[i], box), out);
    result->SetTypedTuple(i, out);
    progress(i);
  }
}

void constantMetric(const double matrix[9], bool isMetric, vtkDoubleArray* result)
{
  // Validated once; a negative point id makes the message name the parameter instead.
  const Eigen::Matrix3d a =
    mf::userMetricSqrt(mf::matrixFromRowMajor9(matrix), isMetric, -1, "ConstantMatrix");
  double out[9];
  mf::matrixToRowMajor9(a, out);
  for (vtkIdType i = 0; i < result->GetNumberOfTuples(); ++i) {
    result->SetTypedTuple(i, out);
  }
}

void arrayMetric(vtkDataArray* array,
                 bool isMetric,
                 const PointProgress& progress,
                 vtkDoubleArray* result)
{
  const int nc = array->GetNumberOfComponents();
  if (nc != 6 && nc != 9) {
    std::ostringstream msg;
    msg << arrayLabel(array) << " has " << nc
        << " components; the metric array needs 6 (XX, YY, ZZ, XY, YZ, XZ) or 9 (row-major)";
    throw mf::InputError(msg.str());
  }
  const std::string label = arrayLabel(array);
  double tuple[9], out[9];
  for (vtkIdType i = 0; i < result->GetNumberOfTuples(); ++i) {
    array->GetTuple(i, tuple);
    mf::matrixToRowMajor9(mf::metricSqrtFromTuple(tuple, nc, isMetric, i, label), out);
    result->SetTypedTuple(i, out);
    progress(i);
  }
}

void sizeFieldMetric(vtkDataArray* array, vtkDoubleArray* result)
{
  if (array->GetNumberOfComponents() != 1) {
    std::ostringstream msg;
    msg << arrayLabel(array) << " has " << array->GetNumberOfComponents()
        << " components; a size field has 1";
    throw mf::InputError(msg.str());
  }
  const std::string label = arrayLabel(array);
  double out[9];
  for (vtkIdType i = 0; i < result->GetNumberOfTuples(); ++i) {
    const double h = array->GetComponent(i, 0);
    mf::matrixToRowMajor9(mf::metricSqrtFromTuple(&h, 1, false, i, label), out);
    result->SetTypedTuple(i, out);
  }
}
} // namespace

vtkMFMetricField::vtkMFMetricField() : K(mf::kDefaultPresetK) {}

vtkDataArray* vtkMFMetricField::ChosenPointArray(vtkDataSet* input, const char* use)
{
  vtkInformation* info = this->GetInputArrayInformation(0);
  requireArrayChosen(info, use);
  int association = -1;
  vtkDataArray* found = this->GetInputArrayToProcess(0, input, association);
  return checkedPointArray(info, input, found, association, input->GetNumberOfPoints(), use);
}

int vtkMFMetricField::RequestData(vtkInformation*,
                                  vtkInformationVector** inputVector,
                                  vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  try {
    // Validates the cells, the coordinates and the tets' volumes; the mesh itself is not needed.
    const mf::TetMesh mesh = mfvtk::toTetMesh(input);
    // Valid but worth knowing (mfMeshQuality.h); the first stage of every pipeline says it once.
    for (const std::string& w : mf::meshQualityWarnings(mf::meshQuality(mesh))) {
      vtkWarningMacro(<< "Metric: " << w << ".");
    }
    const vtkIdType n = input->GetNumberOfPoints();
    vtkNew<vtkDoubleArray> result;
    result->SetName("MetricSqrt");
    result->SetNumberOfComponents(9);
    result->SetNumberOfTuples(n);
    const PointProgress progress(this, n);
    switch (this->Source) {
      case PRESET:
        presetMetric(
          input, mesh, static_cast<mf::MetricPreset>(this->Preset), this->K, progress, result);
        break;
      case CONSTANT:
        constantMetric(this->ConstantMatrix, this->IsMetric, result);
        break;
      case ARRAY:
        arrayMetric(this->ChosenPointArray(input, "metric"), this->IsMetric, progress, result);
        break;
      case SIZE_FIELD:
        sizeFieldMetric(this->ChosenPointArray(input, "size field"), result);
        break;
      default:
        throw mf::InputError("unknown metric source");
    }
    output->ShallowCopy(input);
    output->GetPointData()->AddArray(result);
    // The active tensors, so that ParaView's metric-array lists default to it downstream (where
    // Metric Connection adds the alphabetically earlier ConnectionWRecovered). Not SetTensors: it
    // would drop an active tensor array the input already had.
    output->GetPointData()->SetActiveTensors("MetricSqrt");
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< "Metric (" << sourceName(this->Source) << "): " << e.what());
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFMetricField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Source: " << sourceName(this->Source) << "\n";
  os << indent << "Preset: " << mf::metricPresetName(static_cast<mf::MetricPreset>(this->Preset))
     << "\n";
  os << indent << "K: " << this->K << "\n";
  os << indent << "ConstantMatrix:";
  for (double v : this->ConstantMatrix) {
    os << " " << v;
  }
  os << "\n";
  os << indent << "IsMetric: " << (this->IsMetric ? "on" : "off") << "\n";
}
