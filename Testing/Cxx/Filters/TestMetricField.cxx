// vtkMFMetricField: every source against hand values, and bad input named by point or cell.
#include "vtkMFMetricField.h"

#include "mfFilterTesting.h"
#include "mfLatticeGrid.h"

#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace {
using Matrix = std::array<double, 9>;

Matrix metricAt(vtkUnstructuredGrid* grid, vtkIdType point)
{
  vtkDataArray* a = grid->GetPointData()->GetArray("MetricSqrt");
  Matrix m{};
  if (a) {
    a->GetTuple(point, m.data());
  }
  return m;
}

Matrix diag(double a, double b, double c)
{
  return {a, 0, 0, 0, b, 0, 0, 0, c};
}

double distance(const Matrix& a, const Matrix& b)
{
  double d = 0.0;
  for (int i = 0; i < 9; ++i)
    d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// Lattice point id of (i, j, k) in latticeGrid(n).
vtkIdType latticeId(int n, int i, int j, int k)
{
  return (static_cast<vtkIdType>(k) * (n + 1) + j) * (n + 1) + i;
}

vtkSmartPointer<vtkUnstructuredGrid> runFilter(vtkMFMetricField* filter, vtkUnstructuredGrid* in)
{
  filter->SetInputData(in);
  const auto r = mftest::update(filter);
  EXPECT_TRUE(r.succeeded) << r.all();
  return filter->GetOutput();
}

void addPointArray(vtkUnstructuredGrid* grid,
                   const char* name,
                   int components,
                   const std::function<void(vtkIdType, double*)>& value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(grid->GetNumberOfPoints());
  std::vector<double> t(components);
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
    value(i, t.data());
    a->SetTuple(i, t.data());
  }
  grid->GetPointData()->AddArray(a);
}
} // namespace

TEST(MetricField, Layers2DPresetOnTheUnitCube)
{
  auto grid = mftest::latticeGrid(6, true);
  vtkNew<vtkMFMetricField> filter; // default: preset layers2d, k = 10
  EXPECT_EQ(filter->GetSource(), vtkMFMetricField::PRESET);
  EXPECT_EQ(filter->GetPreset(), vtkMFMetricField::PRESET_LAYERS_2D);
  EXPECT_EQ(filter->GetK(), 10.0);
  auto out = runFilter(filter, grid);
  vtkDataArray* a = out->GetPointData()->GetArray("MetricSqrt");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->GetNumberOfComponents(), 9);
  EXPECT_EQ(a->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(a->GetNumberOfTuples(), grid->GetNumberOfPoints());
  EXPECT_EQ(out->GetNumberOfCells(), grid->GetNumberOfCells());
  // z = k/6: 0 and 1/6 bottom (I); 2/6 boundary (I); 3/6 -> h = 27/2 - 8 = 5.5;
  // 4/6 -> 10; 5/6, 1 -> 10.
  const double h[7] = {1, 1, 1, 5.5, 10, 10, 10};
  for (int k = 0; k <= 6; ++k) {
    EXPECT_LT(distance(metricAt(out, latticeId(6, 2, 5, k)), diag(h[k], 1, h[k])), 1e-13)
      << "z = " << k << "/6";
  }
}

TEST(MetricField, MetricSqrtIsTheActiveTensorsAndInputArraysStay)
{
  // ParaView's metric-array lists default to the active tensors (downstream of Metric Connection
  // the alphabetically first 9-component array is ConnectionWRecovered); the input's own active
  // tensor array stays in the output.
  auto grid = mftest::latticeGrid(2);
  addPointArray(grid, "T", 9, [](vtkIdType, double* t) { std::fill(t, t + 9, 2.0); });
  grid->GetPointData()->SetActiveTensors("T");
  vtkNew<vtkMFMetricField> filter;
  auto out = runFilter(filter, grid);
  ASSERT_NE(out->GetPointData()->GetTensors(), nullptr);
  EXPECT_STREQ(out->GetPointData()->GetTensors()->GetName(), "MetricSqrt");
  EXPECT_EQ(out->GetPointData()->GetTensors(), out->GetPointData()->GetArray("MetricSqrt"));
  ASSERT_NE(out->GetPointData()->GetArray("T"), nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("T")->GetComponent(3, 4), 2.0);
  EXPECT_STREQ(grid->GetPointData()->GetTensors()->GetName(), "T"); // the input is untouched
}

TEST(MetricField, PresetsUseTheBoundingBox)
{
  const double lo[3] = {-1.0, 0.0, 10.0}, hi[3] = {3.0, 2.0, 16.0};
  auto grid = mftest::latticeGrid(4, false, lo, hi);
  vtkNew<vtkMFMetricField> filter;
  filter->SetPreset(vtkMFMetricField::PRESET_RADIAL);
  filter->SetK(4.0);
  auto out = runFilter(filter, grid);
  // Lattice (3, 2, 2) normalises to (0.75, 0.5, 0.5): r = 0.25, h = 1 + 18 (0.25 - 1/6) = 2.5.
  EXPECT_LT(distance(metricAt(out, latticeId(4, 3, 2, 2)), diag(2.5, 2.5, 2.5)), 1e-13);
  EXPECT_LT(distance(metricAt(out, latticeId(4, 2, 2, 2)), diag(1, 1, 1)), 1e-15);
  EXPECT_LT(distance(metricAt(out, latticeId(4, 0, 2, 2)), diag(4, 4, 4)), 1e-15);

  filter->SetPreset(vtkMFMetricField::PRESET_LAYERS_ISOTROPIC);
  out = runFilter(filter, grid);
  // z = 13 is t = 0.5: h_4 = 9 * 0.5 - 2 = 2.5.
  EXPECT_LT(distance(metricAt(out, latticeId(4, 1, 3, 2)), diag(2.5, 2.5, 2.5)), 1e-13);

  filter->SetPreset(vtkMFMetricField::PRESET_CONSTANT);
  out = runFilter(filter, grid);
  EXPECT_EQ(metricAt(out, 7), diag(1, 1, 1));
}

TEST(MetricField, ConstantMatrixAsSqrtOrAsMetric)
{
  auto grid = mftest::latticeGrid(2);
  vtkNew<vtkMFMetricField> filter;
  filter->SetSourceToConstant();
  const double a[9] = {2, 0.5, 0, 0.5, 3, 0, 0, 0, 1};
  filter->SetConstantMatrix(a);
  auto out = runFilter(filter, grid);
  EXPECT_EQ(metricAt(out, 0), Matrix({2, 0.5, 0, 0.5, 3, 0, 0, 0, 1}));
  EXPECT_EQ(metricAt(out, grid->GetNumberOfPoints() - 1), metricAt(out, 0));

  const double g[9] = {4, 0, 0, 0, 9, 0, 0, 0, 16};
  filter->SetConstantMatrix(g);
  filter->IsMetricOn();
  out = runFilter(filter, grid);
  EXPECT_LT(distance(metricAt(out, 3), diag(2, 3, 4)), 1e-14);

  const double bad[9] = {1, 0, 0, 0, -1, 0, 0, 0, 1};
  filter->SetConstantMatrix(bad);
  filter->SetInputData(grid);
  mftest::expectFailure(filter, "ConstantMatrix (metric g) is not positive definite");
}

TEST(MetricField, ArraySixComponentsAsMetric)
{
  auto grid = mftest::latticeGrid(2);
  // g = diag(1 + x, 4, 9) + off-diagonal XY = 0 (6 comps: XX YY ZZ XY YZ XZ), sqrt diag.
  addPointArray(grid, "g", 6, [&](vtkIdType i, double* t) {
    const double x = grid->GetPoint(i)[0];
    const double v[6] = {(1 + x) * (1 + x), 4, 9, 0, 0, 0};
    std::copy(v, v + 6, t);
  });
  vtkNew<vtkMFMetricField> filter;
  filter->SetSourceToArray();
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "g");
  filter->IsMetricOn();
  auto out = runFilter(filter, grid);
  EXPECT_LT(distance(metricAt(out, latticeId(2, 2, 1, 0)), diag(2, 2, 3)), 1e-14);
  EXPECT_LT(distance(metricAt(out, latticeId(2, 1, 0, 2)), diag(1.5, 2, 3)), 1e-14);
  // The input array is kept alongside.
  EXPECT_NE(out->GetPointData()->GetArray("g"), nullptr);
}

TEST(MetricField, ArraySixComponentsOrderAsSqrt)
{
  auto grid = mftest::latticeGrid(1);
  addPointArray(grid, "A", 6, [](vtkIdType, double* t) {
    const double v[6] = {3, 4, 5, 0.1, 0.2, 0.3}; // XX YY ZZ XY YZ XZ
    std::copy(v, v + 6, t);
  });
  vtkNew<vtkMFMetricField> filter;
  filter->SetSourceToArray();
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "A");
  auto out = runFilter(filter, grid);
  EXPECT_EQ(metricAt(out, 5), Matrix({3, 0.1, 0.3, 0.1, 4, 0.2, 0.3, 0.2, 5}));
}

TEST(MetricField, ArrayNineComponentsSymmetrisedWithinRoundOff)
{
  auto grid = mftest::latticeGrid(1);
  addPointArray(grid, "A9", 9, [](vtkIdType, double* t) {
    const double v[9] = {2, 0.5 + 1e-13, 0, 0.5, 2, 0, 0, 0, 2};
    std::copy(v, v + 9, t);
  });
  vtkNew<vtkMFMetricField> filter;
  filter->SetSourceToArray();
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "A9");
  auto out = runFilter(filter, grid);
  const Matrix m = metricAt(out, 2);
  EXPECT_EQ(m[1], m[3]);
  EXPECT_NEAR(m[1], 0.5, 1e-13);
}

TEST(MetricField, SizeField)
{
  auto grid = mftest::latticeGrid(2);
  addPointArray(grid, "h", 1, [&](vtkIdType i, double* t) { t[0] = 0.5 + grid->GetPoint(i)[2]; });
  vtkNew<vtkMFMetricField> filter;
  filter->SetSourceToSizeField();
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "h");
  auto out = runFilter(filter, grid);
  EXPECT_LT(distance(metricAt(out, latticeId(2, 0, 0, 0)), diag(2, 2, 2)), 1e-15);
  EXPECT_LT(distance(metricAt(out, latticeId(2, 1, 1, 2)), diag(1 / 1.5, 1 / 1.5, 1 / 1.5)), 1e-15);
}

// ---- bad input ------------------------------------------------------------------------------

namespace {
mftest::UpdateResult runExpectingFailure(vtkMFMetricField* filter, vtkDataObject* in)
{
  filter->SetInputData(in);
  const auto r = mftest::update(filter);
  EXPECT_FALSE(r.succeeded);
  return r;
}

vtkSmartPointer<vtkMFMetricField> arrayFilter(const char* name, int source)
{
  auto filter = vtkSmartPointer<vtkMFMetricField>::New();
  filter->SetSource(source);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
  return filter;
}
} // namespace

TEST(MetricFieldBadInput, NonSymmetricArrayNamesThePoint)
{
  auto grid = mftest::latticeGrid(2);
  addPointArray(grid, "A9", 9, [](vtkIdType i, double* t) {
    const double v[9] = {1, i == 7 ? 0.25 : 0.0, 0, 0, 1, 0, 0, 0, 1};
    std::copy(v, v + 9, t);
  });
  auto filter = arrayFilter("A9", vtkMFMetricField::ARRAY);
  const auto r = runExpectingFailure(filter, grid);
  EXPECT_TRUE(r.mentions("point 7: array 'A9'")) << r.all();
  EXPECT_TRUE(r.mentions("not symmetric")) << r.all();
  EXPECT_TRUE(r.mentions("[[1, 0.25, 0], [0, 1, 0], [0, 0, 1]]")) << r.all();
}

TEST(MetricFieldBadInput, NonPositiveDefiniteMetricNamesThePoint)
{
  auto grid = mftest::latticeGrid(2);
  addPointArray(grid, "g", 6, [](vtkIdType i, double* t) {
    const double v[6] = {1, 1, i == 11 ? -2.0 : 1.0, 0, 0, 0};
    std::copy(v, v + 6, t);
  });
  auto filter = arrayFilter("g", vtkMFMetricField::ARRAY);
  filter->IsMetricOn();
  const auto r = runExpectingFailure(filter, grid);
  EXPECT_TRUE(r.mentions("point 11: array 'g' (metric g) is not positive definite")) << r.all();
  EXPECT_TRUE(r.mentions("[0, 0, -2]")) << r.all();
}

TEST(MetricFieldBadInput, NaNInArrayNamesThePoint)
{
  auto grid = mftest::latticeGrid(2);
  addPointArray(grid, "g", 6, [](vtkIdType i, double* t) {
    const double v[6] = {1, 1, 1, i == 3 ? std::nan("") : 0.0, 0, 0};
    std::copy(v, v + 6, t);
  });
  auto filter = arrayFilter("g", vtkMFMetricField::ARRAY);
  const auto r = runExpectingFailure(filter, grid);
  EXPECT_TRUE(r.mentions("point 3: array 'g' has a non-finite value (1, 1, 1, nan, 0, 0)"))
    << r.all();
}

TEST(MetricFieldBadInput, BadSizeFieldNamesThePoint)
{
  auto grid = mftest::latticeGrid(2);
  addPointArray(grid, "h", 1, [](vtkIdType i, double* t) { t[0] = i == 4 ? -0.5 : 1.0; });
  auto filter = arrayFilter("h", vtkMFMetricField::SIZE_FIELD);
  const auto r = runExpectingFailure(filter, grid);
  EXPECT_TRUE(r.mentions("point 4: size field h = -0.5")) << r.all();
}

TEST(MetricFieldBadInput, MissingOrWrongArrays)
{
  auto grid = mftest::latticeGrid(1);
  {
    auto filter = arrayFilter("Nope", vtkMFMetricField::ARRAY);
    const auto r = runExpectingFailure(filter, grid);
    EXPECT_TRUE(r.mentions("missing input array 'Nope'")) << r.all();
  }
  {
    vtkNew<vtkMFMetricField> filter; // no array chosen at all
    filter->SetSourceToSizeField();
    const auto r = runExpectingFailure(filter, grid);
    EXPECT_TRUE(r.mentions("no input array chosen for the size field")) << r.all();
  }
  {
    addPointArray(grid, "v3", 3, [](vtkIdType, double* t) { t[0] = t[1] = t[2] = 1.0; });
    auto filter = arrayFilter("v3", vtkMFMetricField::ARRAY);
    const auto r = runExpectingFailure(filter, grid);
    EXPECT_TRUE(r.mentions("array 'v3' has 3 components")) << r.all();
    auto size = arrayFilter("v3", vtkMFMetricField::SIZE_FIELD);
    const auto r2 = runExpectingFailure(size, grid);
    EXPECT_TRUE(r2.mentions("a size field has 1")) << r2.all();
  }
  {
    vtkNew<vtkDoubleArray> cellH;
    cellH->SetName("hc");
    cellH->SetNumberOfTuples(grid->GetNumberOfCells());
    cellH->Fill(1.0);
    grid->GetCellData()->AddArray(cellH);
    auto filter = vtkSmartPointer<vtkMFMetricField>::New();
    filter->SetSourceToSizeField();
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "hc");
    const auto r = runExpectingFailure(filter, grid);
    EXPECT_TRUE(r.mentions("'hc' for the size field is not a point array")) << r.all();
  }
}

TEST(MetricFieldBadInput, ArrayShorterThanThePointList)
{
  // Arrays built in memory need not have one tuple per point; both array sources refuse them.
  auto grid = mftest::latticeGrid(1);
  addPointArray(grid, "A6", 6, [](vtkIdType, double* t) {
    const double v[6] = {1, 1, 1, 0, 0, 0};
    std::copy(v, v + 6, t);
  });
  addPointArray(grid, "h", 1, [](vtkIdType, double* t) { t[0] = 1.0; });
  grid->GetPointData()->GetArray("A6")->SetNumberOfTuples(2);
  grid->GetPointData()->GetArray("h")->SetNumberOfTuples(7);
  auto filter = arrayFilter("A6", vtkMFMetricField::ARRAY);
  auto r = runExpectingFailure(filter, grid);
  EXPECT_TRUE(r.mentions("array 'A6' for the metric has 2 tuples for 8 points")) << r.all();
  auto size = arrayFilter("h", vtkMFMetricField::SIZE_FIELD);
  r = runExpectingFailure(size, grid);
  EXPECT_TRUE(r.mentions("array 'h' for the size field has 7 tuples for 8 points")) << r.all();
}

TEST(MetricFieldBadInput, BadPresetParameter)
{
  auto grid = mftest::latticeGrid(1);
  vtkNew<vtkMFMetricField> filter;
  filter->SetK(-1.0);
  const auto r = runExpectingFailure(filter, grid);
  EXPECT_TRUE(r.mentions("k = -1 must be a finite positive number")) << r.all();
}

TEST(MetricFieldBadInput, BadMeshes)
{
  vtkNew<vtkMFMetricField> filter;
  {
    vtkNew<vtkUnstructuredGrid> empty;
    const auto r = runExpectingFailure(filter, empty);
    EXPECT_TRUE(r.mentions("empty")) << r.all();
  }
  {
    // A tet followed by a hexahedron.
    auto grid = mftest::latticeGrid(1);
    vtkNew<vtkIdList> hex;
    for (vtkIdType id : {0, 1, 3, 2, 4, 5, 7, 6})
      hex->InsertNextId(id);
    grid->InsertNextCell(VTK_HEXAHEDRON, hex);
    const auto r = runExpectingFailure(filter, grid);
    EXPECT_TRUE(r.mentions("cell 6 is a vtkHexahedron")) << r.all();
  }
  {
    // Four coplanar points: zero volume exactly (orient3d), although not tiny in size.
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0);
    points->InsertNextPoint(0.3, 0.3, 0);
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    const vtkIdType ids[4] = {0, 1, 2, 3};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    const auto r = runExpectingFailure(filter, grid);
    EXPECT_TRUE(r.mentions("cell 0")) << r.all();
    EXPECT_TRUE(r.mentions("volume is exactly zero")) << r.all();
  }
  {
    auto grid = mftest::latticeGrid(1);
    grid->GetPoints()->SetPoint(5, 1.0, std::nan(""), 0.0);
    const auto r = runExpectingFailure(filter, grid);
    EXPECT_TRUE(r.mentions("point 5 has a non-finite coordinate")) << r.all();
  }
}
