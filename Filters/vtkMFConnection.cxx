#include "vtkMFConnection.h"

#include "vtkMFArrays.h"
#include "vtkMFTetMeshConversion.h"

#include "mfConnection.h"
#include "mfError.h"
#include "mfMetric.h"
#include "mfTetMesh.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <vector>

vtkStandardNewMacro(vtkMFConnection);

static_assert(vtkMFConnection::THESIS == static_cast<int>(mf::ConnectionScheme::Thesis) &&
                vtkMFConnection::RECOVERED == static_cast<int>(mf::ConnectionScheme::Recovered) &&
                vtkMFConnection::CENTROID == static_cast<int>(mf::ConnectionScheme::Centroid) &&
                vtkMFConnection::PIECEWISE_CONSTANT ==
                  static_cast<int>(mf::ConnectionScheme::PiecewiseConstant),
              "vtkMFConnection::SchemeType must follow mf::ConnectionScheme");

namespace {
vtkSmartPointer<vtkDoubleArray> matrixArray(const char* name, const std::vector<Eigen::Matrix3d>& m)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(9);
  array->SetNumberOfTuples(static_cast<vtkIdType>(m.size()));
  double out[9];
  for (std::size_t i = 0; i < m.size(); ++i) {
    mf::matrixToRowMajor9(m[i], out);
    array->SetTypedTuple(static_cast<vtkIdType>(i), out);
  }
  return array;
}
} // namespace

vtkMFConnection::vtkMFConnection() : Scheme(static_cast<int>(mf::kDefaultConnectionScheme))
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MetricSqrt");
}

int vtkMFConnection::RequestData(vtkInformation*,
                                 vtkInformationVector** inputVector,
                                 vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  const auto scheme = static_cast<mf::ConnectionScheme>(this->Scheme);
  try {
    const mf::TetMesh mesh = mfvtk::toTetMesh(input);
    int association = -1;
    vtkDataArray* array = this->GetInputArrayToProcess(0, input, association);
    this->UpdateProgress(0.2);
    // Cell ids are preserved by the conversion, so the per-tet arrays line up with the input.
    const std::unique_ptr<mf::Connection> c = mfvtk::meshConnection(
      this->GetInputArrayInformation(0), array, association, input, mesh, scheme);
    const mf::Connection& connection = *c;
    this->UpdateProgress(0.8);

    output->ShallowCopy(input);
    output->GetCellData()->AddArray(matrixArray("CurlMetricSqrt", connection.tetCurls()));
    output->GetCellData()->AddArray(matrixArray("ConnectionW", connection.centroidW()));
    output->GetPointData()->AddArray(
      matrixArray("ConnectionWRecovered", connection.recoveredVertexW()));
    mfvtk::addConnectionScheme(output->GetFieldData(), this->Scheme);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< "Connection: " << e.what());
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFConnection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "Scheme: " << mf::connectionSchemeName(static_cast<mf::ConnectionScheme>(this->Scheme))
     << "\n";
}
