#include "vtkMFTetMeshConversion.h"

#include "mfError.h"
#include "mfMetric.h"
#include "mfPiecewiseConstant.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace mfvtk {
mf::TetMesh toTetMesh(vtkDataSet* input)
{
  if (!input) {
    throw mf::InputError("no input mesh");
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  const vtkIdType numCells = input->GetNumberOfCells();
  if (numPoints == 0 || numCells == 0) {
    std::ostringstream msg;
    msg << "the input mesh is empty (" << numPoints << " points, " << numCells << " cells)";
    throw mf::InputError(msg.str());
  }
  // The kernel indexes points and tets with int.
  if (numPoints > std::numeric_limits<int>::max() || numCells > std::numeric_limits<int>::max()) {
    std::ostringstream msg;
    msg << "the input mesh is too large (" << numPoints << " points, " << numCells
        << " cells; at most " << std::numeric_limits<int>::max() << " each)";
    throw mf::InputError(msg.str());
  }
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(numPoints));
  for (vtkIdType i = 0; i < numPoints; ++i) {
    input->GetPoint(i, points[static_cast<std::size_t>(i)].data());
  }
  std::vector<std::array<int, 4>> tets(static_cast<std::size_t>(numCells));
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < numCells; ++c) {
    const int type = input->GetCellType(c);
    if (type != VTK_TETRA) {
      std::ostringstream msg;
      const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
      msg << "cell " << c << " is a " << (name ? name : "cell of unknown type") << " (type " << type
          << "); only tetrahedra (VTK_TETRA) are supported";
      throw mf::InputError(msg.str());
    }
    input->GetCellPoints(c, ids);
    // The cell type does not guarantee the connectivity: a malformed file can declare a
    // VTK_TETRA with fewer ids, and reading past them would build a tet from garbage.
    if (ids->GetNumberOfIds() != 4) {
      std::ostringstream msg;
      msg << "cell " << c << " is a tetrahedron with " << ids->GetNumberOfIds()
          << " point ids (4 expected)";
      throw mf::InputError(msg.str());
    }
    for (int k = 0; k < 4; ++k) {
      // Checked before the narrowing to int: a wrapped 64-bit id could land in range.
      const vtkIdType id = ids->GetId(k);
      if (id < 0 || id >= numPoints) {
        std::ostringstream msg;
        msg << "cell " << c << " refers to point " << id << ", outside [0, " << numPoints << ")";
        throw mf::InputError(msg.str());
      }
      tets[static_cast<std::size_t>(c)][k] = static_cast<int>(id);
    }
  }
  return mf::TetMesh::create(std::move(points), std::move(tets));
}

std::vector<Eigen::Matrix3d> toMatrices(vtkDataArray* array,
                                        vtkIdType expectedTuples,
                                        const char* description)
{
  if (!array) {
    throw mf::InputError(std::string("missing array: ") + description);
  }
  const char* name = array->GetName() ? array->GetName() : "(unnamed)";
  if (array->GetNumberOfComponents() != 9) {
    std::ostringstream msg;
    msg << "array '" << name << "' (" << description << ") has " << array->GetNumberOfComponents()
        << " components; 9 (a row-major 3x3 matrix) expected";
    throw mf::InputError(msg.str());
  }
  if (array->GetNumberOfTuples() != expectedTuples) {
    std::ostringstream msg;
    msg << "array '" << name << "' (" << description << ") has " << array->GetNumberOfTuples()
        << " tuples; " << expectedTuples << " expected";
    throw mf::InputError(msg.str());
  }
  std::vector<Eigen::Matrix3d> result(static_cast<std::size_t>(expectedTuples));
  double tuple[9];
  for (vtkIdType i = 0; i < expectedTuples; ++i) {
    array->GetTuple(i, tuple);
    for (int k = 0; k < 9; ++k) {
      if (!std::isfinite(tuple[k])) {
        std::ostringstream msg;
        msg << "array '" << name << "' (" << description << ") has a non-finite value at tuple "
            << i << ", component " << k;
        throw mf::InputError(msg.str());
      }
      result[static_cast<std::size_t>(i)](k / 3, k % 3) = tuple[k];
    }
  }
  return result;
}

std::vector<Eigen::Matrix3d> metricSqrtFromArray(vtkInformation* arrayInfo,
                                                 vtkDataArray* array,
                                                 int association,
                                                 vtkDataSet* input)
{
  std::string name = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME())
                       ? arrayInfo->Get(vtkDataObject::FIELD_NAME())
                       : "MetricSqrt";
  if (!array && name.empty()) {
    name = "MetricSqrt";
    array = input->GetPointData()->GetArray(name.c_str());
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (!array) {
    throw mf::InputError(
      "missing point array '" + name +
      "' (the metric square root A, 9 components; run vtkMFMetricField / `metricfields metric` "
      "first)");
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS) {
    throw mf::InputError("array '" + name + "' is not a point array");
  }
  if (array->GetNumberOfComponents() != 9) {
    std::ostringstream msg;
    msg << "array '" << name << "' has " << array->GetNumberOfComponents()
        << " components; 9 (row-major A = g^(1/2)) expected";
    throw mf::InputError(msg.str());
  }
  // A point array built in memory (Python, ParaView) need not match the point count; reading past
  // its end would be undefined.
  if (array->GetNumberOfTuples() != numberOfPoints) {
    std::ostringstream msg;
    msg << "array '" << name << "' has " << array->GetNumberOfTuples() << " tuples for "
        << numberOfPoints << " points";
    throw mf::InputError(msg.str());
  }
  // mf::Connection checks every value again but calls it MetricSqrt; another selected array (a
  // wrong pick in ParaView's array list, say) is checked here so that the message names it.
  const std::string label = "array '" + name + "' (read as the metric square root A)";
  std::vector<Eigen::Matrix3d> a(static_cast<std::size_t>(numberOfPoints));
  double tuple[9];
  for (vtkIdType i = 0; i < numberOfPoints; ++i) {
    array->GetTuple(i, tuple);
    a[static_cast<std::size_t>(i)] = mf::matrixFromRowMajor9(tuple);
    if (name != "MetricSqrt") {
      mf::checkSymmetricPositiveDefinite(a[static_cast<std::size_t>(i)], i, label);
    }
  }
  return a;
}

mf::CellMetric cellMetricOf(int value)
{
  const int mean = static_cast<int>(mf::CellMetric::VertexMean);
  const int edges = static_cast<int>(mf::CellMetric::EdgeLengths);
  if (value != mean && value != edges) {
    std::ostringstream msg;
    msg << "CellMetric " << value << " is not one of " << mean << " (mean) and " << edges
        << " (edge lengths).";
    throw mf::InputError(msg.str());
  }
  return static_cast<mf::CellMetric>(value);
}

std::unique_ptr<mf::Connection> meshConnection(vtkInformation* arrayInfo,
                                               vtkDataArray* pointArray,
                                               int association,
                                               vtkDataSet* input,
                                               const mf::TetMesh& mesh,
                                               mf::ConnectionScheme scheme,
                                               mf::CellMetric cellMetric,
                                               int* fallbacks)
{
  // Only the PiecewiseConstant scheme reads it: the others interpolate the point values.
  vtkDataArray* cells = scheme == mf::ConnectionScheme::PiecewiseConstant
                          ? input->GetCellData()->GetArray("MetricSqrt")
                          : nullptr;
  std::vector<Eigen::Matrix3d> tetA, vertexA;
  if (cells) {
    tetA = toMatrices(cells, input->GetNumberOfCells(), "the cell metric square root");
  }
  if (!pointArray && cells) {
    vertexA = mf::vertexMeanMetricSqrt(mesh, tetA);
  } else {
    vertexA = metricSqrtFromArray(arrayInfo, pointArray, association, input);
  }
  if (fallbacks) {
    *fallbacks = 0;
  }
  if (scheme == mf::ConnectionScheme::PiecewiseConstant &&
      cellMetric != mf::CellMetric::VertexMean) {
    if (cells) {
      throw mf::InputError(std::string("the per-tet metric is given (a cell array MetricSqrt), so "
                                       "the cell metric rule '") +
                           mf::cellMetricName(cellMetric) + "' cannot apply; drop one of the two");
    }
    // From the unchecked point values: mf::Connection checks them first and names a bad point.
    tetA = mf::cellMetricSqrt(mesh, vertexA, cellMetric, fallbacks);
  }
  // Cell ids are preserved by toTetMesh, so the per-tet values line up with the input's cells.
  return std::unique_ptr<mf::Connection>(
    new mf::Connection(mesh, std::move(vertexA), scheme, std::move(tetA)));
}

void fromTetMesh(const mf::TetMesh& mesh, vtkUnstructuredGrid* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.numberOfPoints());
  for (int i = 0; i < mesh.numberOfPoints(); ++i) {
    points->SetPoint(i, mesh.points[static_cast<std::size_t>(i)].data());
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(mesh.numberOfTets(), 4 * mesh.numberOfTets());
  for (const auto& t : mesh.tets) {
    const vtkIdType ids[4] = {t[0], t[1], t[2], t[3]};
    cells->InsertNextCell(4, ids);
  }
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, cells);
}
} // namespace mfvtk
