#include "mfcliProvenance.h"
#include "mfcli.h"

#include "mfHash.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <iostream>

namespace mfcli {
namespace {
const char* const kGeometry = "SourceMeshGeometry";
const char* const kMetric = "SourceMeshMetric";

void setString(vtkFieldData* fd, const char* name, const std::string& value)
{
  fd->RemoveArray(name);
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fd->AddArray(array);
}

std::string getString(vtkFieldData* fd, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(fd ? fd->GetAbstractArray(name) : nullptr);
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string();
}

std::string shortHash(const std::string& hex)
{
  return hex.substr(0, 12);
}
} // namespace

MeshStamp stampOf(vtkUnstructuredGrid* mesh)
{
  MeshStamp s;
  mf::Blake2b geometry(16);
  const std::int64_t points = mesh->GetNumberOfPoints();
  geometry.update(&points, sizeof points);
  for (vtkIdType i = 0; i < points; ++i) {
    double x[3];
    mesh->GetPoint(i, x);
    geometry.update(x, sizeof x);
  }
  const vtkIdType cells = mesh->GetNumberOfCells();
  for (vtkIdType c = 0; c < cells; ++c) {
    if (mesh->GetCellType(c) != VTK_TETRA) {
      continue;
    }
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    mesh->GetCellPoints(c, n, ids);
    std::array<std::int64_t, 4> sorted{};
    for (int k = 0; k < 4 && k < n; ++k) {
      sorted[k] = ids[k];
    }
    std::sort(sorted.begin(), sorted.end());
    geometry.update(sorted.data(), sizeof sorted);
  }
  s.geometry = geometry.hexDigest();
  vtkDataArray* metric = mesh->GetPointData()->GetArray("MetricSqrt");
  if (!metric) {
    s.metric = "none";
    return s;
  }
  mf::Blake2b values(16);
  const int components = metric->GetNumberOfComponents();
  for (vtkIdType i = 0; i < metric->GetNumberOfTuples(); ++i) {
    for (int k = 0; k < components; ++k) {
      const double v = metric->GetComponent(i, k);
      values.update(&v, sizeof v);
    }
  }
  s.metric = values.hexDigest();
  return s;
}

std::string identityMetricHash(long long points)
{
  // As stampOf hashes a 9-component MetricSqrt: every component as a double, tuple by tuple.
  mf::Blake2b values(16);
  const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (long long i = 0; i < points; ++i) {
    values.update(identity, sizeof identity);
  }
  return values.hexDigest();
}

void stamp(vtkDataObject* data, const MeshStamp& s)
{
  if (s.empty()) {
    return;
  }
  setString(data->GetFieldData(), kGeometry, s.geometry);
  setString(data->GetFieldData(), kMetric, s.metric);
}

MeshStamp stampIn(vtkDataObject* data)
{
  return {getString(data->GetFieldData(), kGeometry), getString(data->GetFieldData(), kMetric)};
}

void requireSameMesh(vtkDataObject* data,
                     const std::string& dataPath,
                     vtkUnstructuredGrid* mesh,
                     const std::string& meshPath)
{
  const MeshStamp from = stampIn(data);
  if (from.empty()) {
    std::cerr << "warning: cannot check that '" << dataPath << "' was computed from '" << meshPath
              << "': it carries no " << kGeometry << " stamp (written by another program or an "
              << "older metricfields)\n";
    return;
  }
  const MeshStamp given = stampOf(mesh);
  if (from.geometry != given.geometry) {
    throw Failure("'" + dataPath + "' was computed from another mesh than '" + meshPath +
                  "' (points and tets differ: mesh hash " + shortHash(from.geometry) + " vs " +
                  shortHash(given.geometry) + "); give the mesh it was computed from");
  }
  if (given.metric != "none" && from.metric != given.metric) {
    throw Failure("'" + dataPath + "' was computed from the tets of '" + meshPath +
                  "' but with another MetricSqrt (metric hash " + shortHash(from.metric) + " vs " +
                  shortHash(given.metric) + "); give the mesh it was computed from");
  }
}
} // namespace mfcli
