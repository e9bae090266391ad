#include "vtkMFMetricCurvature.h"

#include "vtkMFTetMeshConversion.h"
#include "vtkMFThreads.h"

#include "mfConnection.h"
#include "mfError.h"
#include "mfMetricCurvature.h"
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
#include "vtkUnstructuredGrid.h"

#include <memory>

vtkStandardNewMacro(vtkMFMetricCurvature);

vtkMFMetricCurvature::vtkMFMetricCurvature()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MetricSqrt");
}

int vtkMFMetricCurvature::RequestData(vtkInformation*,
                                      vtkInformationVector** inputVector,
                                      vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  try {
    const mf::TetMesh mesh = mfvtk::toTetMesh(input);
    int association = -1;
    vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
    const std::unique_ptr<mf::Connection> connection =
      mfvtk::meshConnection(this->GetInputArrayInformation(0),
                            array,
                            association,
                            input,
                            mesh,
                            mf::ConnectionScheme::Recovered);
    this->UpdateProgress(0.1);
    const std::vector<Eigen::Matrix3d> curvature = mf::tetCurvature(
      mesh, *connection, vtkMFSMPParallelFor(this->UseAllCores, this->ThreadNumber));
    this->UpdateProgress(0.9);

    const vtkIdType n = input->GetNumberOfCells();
    vtkNew<vtkDoubleArray> tensor;
    tensor->SetName("CurvatureTensor");
    tensor->SetNumberOfComponents(9);
    tensor->SetNumberOfTuples(n);
    vtkNew<vtkDoubleArray> magnitude;
    magnitude->SetName("Curvature");
    magnitude->SetNumberOfTuples(n);
    double integrated = 0.0;
    for (vtkIdType t = 0; t < n; ++t) {
      const Eigen::Matrix3d& c = curvature[t];
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          tensor->SetComponent(t, 3 * i + j, c(i, j));
        }
      }
      magnitude->SetValue(t, mf::curvatureMagnitude(c));
      integrated += mf::curvatureMagnitude(c) * mesh.volume(static_cast<int>(t));
    }
    output->ShallowCopy(input);
    output->GetCellData()->AddArray(tensor);
    output->GetCellData()->AddArray(magnitude);
    vtkNew<vtkDoubleArray> total;
    total->SetName("IntegratedCurvature");
    total->InsertNextValue(integrated);
    output->GetFieldData()->AddArray(total);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< "Metric curvature: " << e.what());
    output->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFMetricCurvature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseAllCores: " << (this->UseAllCores ? "on" : "off") << "\n";
  os << indent << "ThreadNumber: " << this->ThreadNumber << "\n";
}
