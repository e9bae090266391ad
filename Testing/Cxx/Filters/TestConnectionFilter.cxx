// vtkMFConnection: hand values on the thesis's layered metric, agreement with the kernel,
// orientation independence, the Medit pipeline, bad input, and the metric/connection CLI.
#include "vtkMFConnection.h"
#include "vtkMFMeditReader.h"
#include "vtkMFMetricField.h"
#include "vtkMFTetMeshConversion.h"

#include "mfConnection.h"
#include "mfFilterTesting.h"
#include "mfLatticeGrid.h"
#include "mfMetric.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {
using Matrix = std::array<double, 9>;
const std::string kDataDir = METRICFIELDS_DATA_DIR;

Matrix tupleOf(vtkDataArray* a, vtkIdType i)
{
  Matrix m{};
  a->GetTuple(i, m.data());
  return m;
}

double maxAbsDiff(const Matrix& a, const Matrix& b)
{
  double d = 0.0;
  for (int i = 0; i < 9; ++i)
    d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// Metric (preset layers2d, k = 10) then connection with the given scheme.
vtkSmartPointer<vtkUnstructuredGrid> layeredConnection(vtkUnstructuredGrid* grid, int scheme)
{
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputData(grid);
  vtkNew<vtkMFConnection> connection;
  connection->SetInputConnection(metric->GetOutputPort());
  connection->SetScheme(scheme);
  const auto r = mftest::update(connection);
  EXPECT_TRUE(r.succeeded) << r.all();
  return connection->GetOutput();
}

// z range of a cell.
void zRange(vtkUnstructuredGrid* grid, vtkIdType cell, double& lo, double& hi)
{
  vtkNew<vtkIdList> ids;
  grid->GetCellPoints(cell, ids);
  lo = 1e300;
  hi = -1e300;
  for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
    const double z = grid->GetPoint(ids->GetId(k))[2];
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
}
} // namespace

TEST(ConnectionFilter, LayeredMetricHandValues)
{
  // n = 6: the lattice planes z = 2/6 and 4/6 are the layer boundaries, so tets between them see
  // the linear A = diag(h, 1, h), h = 27 z - 8, exactly: curl column 0 = h' e_y = 27 e_y, and
  // W = 0 except W[0][1] = -27 / h(z_centroid).
  const int n = 6;
  auto grid = mftest::latticeGrid(n, true);
  auto out = layeredConnection(grid, vtkMFConnection::THESIS);
  vtkDataArray* curl = out->GetCellData()->GetArray("CurlMetricSqrt");
  vtkDataArray* w = out->GetCellData()->GetArray("ConnectionW");
  vtkDataArray* wv = out->GetPointData()->GetArray("ConnectionWRecovered");
  ASSERT_TRUE(curl && w && wv);
  EXPECT_EQ(curl->GetNumberOfComponents(), 9);
  EXPECT_EQ(w->GetNumberOfTuples(), out->GetNumberOfCells());
  EXPECT_EQ(wv->GetNumberOfTuples(), out->GetNumberOfPoints());
  auto scheme =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("ConnectionScheme"));
  ASSERT_NE(scheme, nullptr);
  EXPECT_EQ(scheme->GetValue(0), "thesis");

  int middle = 0, outer = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c) {
    double lo, hi;
    zRange(out, c, lo, hi);
    if (lo > 1.0 / 3.0 - 1e-12 && hi < 2.0 / 3.0 + 1e-12) {
      ++middle;
      Matrix expectedCurl{};
      expectedCurl[3] = 27.0; // row 1 (y), column 0
      EXPECT_LT(maxAbsDiff(tupleOf(curl, c), expectedCurl), 1e-12) << "cell " << c;
      // Centroid z of a Kuhn tet spanning [lo, hi] in z: the 4 vertex z average.
      vtkNew<vtkIdList> ids;
      out->GetCellPoints(c, ids);
      double zc = 0.0;
      for (int k = 0; k < 4; ++k)
        zc += 0.25 * out->GetPoint(ids->GetId(k))[2];
      Matrix expectedW{};
      expectedW[1] = -27.0 / (27.0 * zc - 8.0);
      EXPECT_LT(maxAbsDiff(tupleOf(w, c), expectedW), 1e-12) << "cell " << c;
    } else if (lo > 2.0 / 3.0 - 1e-12 || hi < 1.0 / 3.0 + 1e-12) {
      ++outer; // constant layers: no curl, no connection
      EXPECT_LT(maxAbsDiff(tupleOf(curl, c), Matrix{}), 1e-12) << "cell " << c;
      EXPECT_LT(maxAbsDiff(tupleOf(w, c), Matrix{}), 1e-12) << "cell " << c;
    }
  }
  EXPECT_EQ(middle, 2 * 6 * n * n);
  EXPECT_EQ(outer, 4 * 6 * n * n);
  // Vertex-recovered W on the plane z = 1/2: every tet around it is in the linear layer, so the
  // averaged curl is exact and W[0][1] = -27 / 5.5.
  const vtkIdType v = (3 * (n + 1) + 2) * (n + 1) + 4; // (4, 2, 3) / 6
  ASSERT_NEAR(out->GetPoint(v)[2], 0.5, 1e-15);
  Matrix expected{};
  expected[1] = -27.0 / 5.5;
  EXPECT_LT(maxAbsDiff(tupleOf(wv, v), expected), 1e-12);
}

TEST(ConnectionFilter, SchemesAndKernelAgree)
{
  auto grid = mftest::latticeGrid(4, true);
  auto thesis = layeredConnection(grid, vtkMFConnection::THESIS);
  auto recovered = layeredConnection(grid, vtkMFConnection::RECOVERED);
  auto constant = layeredConnection(grid, vtkMFConnection::CONSTANT_METRIC);
  EXPECT_EQ(
    vtkStringArray::SafeDownCast(recovered->GetFieldData()->GetAbstractArray("ConnectionScheme"))
      ->GetValue(0),
    "recovered");

  // Independent kernel computation from the same vertex metric.
  const mf::TetMesh mesh = mfvtk::toTetMesh(grid);
  std::vector<Eigen::Matrix3d> a;
  const Eigen::AlignedBox3d box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  for (const auto& p : mesh.points)
    a.push_back(mf::presetMetricSqrt(mf::MetricPreset::Layers2D, 10.0, p, box));
  const mf::Connection kt(mesh, a, mf::ConnectionScheme::Thesis);
  const mf::Connection kr(mesh, a, mf::ConnectionScheme::Recovered);

  vtkDataArray* wT = thesis->GetCellData()->GetArray("ConnectionW");
  vtkDataArray* wR = recovered->GetCellData()->GetArray("ConnectionW");
  vtkDataArray* wC = constant->GetCellData()->GetArray("ConnectionW");
  vtkDataArray* curl = thesis->GetCellData()->GetArray("CurlMetricSqrt");
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    Matrix kw, kc, krw;
    mf::matrixToRowMajor9(kt.centroidW()[t], kw.data());
    mf::matrixToRowMajor9(kt.tetCurls()[t], kc.data());
    mf::matrixToRowMajor9(kr.centroidW()[t], krw.data());
    EXPECT_EQ(tupleOf(wT, t), kw) << "tet " << t;
    EXPECT_EQ(tupleOf(curl, t), kc) << "tet " << t;
    EXPECT_EQ(tupleOf(wR, t), krw) << "tet " << t;
    // Per-tet constant metric = thesis at the centroid.
    EXPECT_LT(maxAbsDiff(tupleOf(wC, t), tupleOf(wT, t)), 1e-13) << "tet " << t;
    // Recovered centroid W = mean of the four vertex values.
    vtkNew<vtkIdList> ids;
    grid->GetCellPoints(t, ids);
    Matrix mean{};
    for (int k = 0; k < 4; ++k) {
      const Matrix vk =
        tupleOf(recovered->GetPointData()->GetArray("ConnectionWRecovered"), ids->GetId(k));
      for (int i = 0; i < 9; ++i)
        mean[i] += 0.25 * vk[i];
    }
    EXPECT_LT(maxAbsDiff(tupleOf(wR, t), mean), 1e-13) << "tet " << t;
  }
  // The recovered vertex array does not depend on the scheme.
  for (vtkIdType v = 0; v < grid->GetNumberOfPoints(); ++v) {
    EXPECT_EQ(tupleOf(thesis->GetPointData()->GetArray("ConnectionWRecovered"), v),
              tupleOf(constant->GetPointData()->GetArray("ConnectionWRecovered"), v));
  }
}

TEST(ConnectionFilter, OrientationOfInputTetsDoesNotMatter)
{
  auto positive = layeredConnection(mftest::latticeGrid(3, false), vtkMFConnection::THESIS);
  auto mixed = layeredConnection(mftest::latticeGrid(3, true), vtkMFConnection::THESIS);
  for (const char* name : {"CurlMetricSqrt", "ConnectionW"}) {
    for (vtkIdType c = 0; c < positive->GetNumberOfCells(); ++c) {
      EXPECT_LT(maxAbsDiff(tupleOf(positive->GetCellData()->GetArray(name), c),
                           tupleOf(mixed->GetCellData()->GetArray(name), c)),
                1e-12)
        << name << " cell " << c;
    }
  }
  for (vtkIdType v = 0; v < positive->GetNumberOfPoints(); ++v) {
    EXPECT_LT(maxAbsDiff(tupleOf(positive->GetPointData()->GetArray("ConnectionWRecovered"), v),
                         tupleOf(mixed->GetPointData()->GetArray("ConnectionWRecovered"), v)),
              1e-12);
  }
  // The input geometry (including the cell vertex order) passes through unchanged.
  auto in = mftest::latticeGrid(3, true);
  vtkNew<vtkIdList> a, b;
  in->GetCellPoints(1, a);
  mixed->GetCellPoints(1, b);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(a->GetId(k), b->GetId(k));
}

TEST(ConnectionFilter, MeditMeshPipeline)
{
  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName((kDataDir + "/cubeS.mesh").c_str());
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputConnection(reader->GetOutputPort());
  metric->SetPreset(vtkMFMetricField::PRESET_RADIAL);
  vtkNew<vtkMFConnection> connection;
  connection->SetInputConnection(metric->GetOutputPort());
  connection->SetSchemeToRecovered();
  const auto r = mftest::update(connection);
  ASSERT_TRUE(r.succeeded) << r.all();
  vtkUnstructuredGrid* out = connection->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 0);
  vtkDataArray* w = out->GetCellData()->GetArray("ConnectionW");
  ASSERT_NE(w, nullptr);
  // Radial metric: zero connection in the inner and outer constant regions, non-zero in between.
  double largest = 0.0;
  for (vtkIdType c = 0; c < w->GetNumberOfTuples(); ++c)
    for (int k = 0; k < 9; ++k) {
      ASSERT_TRUE(std::isfinite(w->GetComponent(c, k)));
      largest = std::max(largest, std::abs(w->GetComponent(c, k)));
    }
  EXPECT_GT(largest, 0.1);
  EXPECT_NE(out->GetCellData()->GetArray("MeditReference"), nullptr);
}

// ---- bad input ------------------------------------------------------------------------------

namespace {
mftest::UpdateResult connectionOf(vtkDataObject* in)
{
  vtkNew<vtkMFConnection> connection;
  connection->SetInputData(in);
  auto r = mftest::update(connection);
  EXPECT_FALSE(r.succeeded);
  return r;
}

void setMetric(vtkUnstructuredGrid* grid, int components, vtkIdType badPoint, const double* bad)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName("MetricSqrt");
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(grid->GetNumberOfPoints());
  const double id[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
    a->SetTuple(i, i == badPoint ? bad : id);
  grid->GetPointData()->AddArray(a);
}
} // namespace

TEST(ConnectionFilterBadInput, MissingMetric)
{
  auto grid = mftest::latticeGrid(1);
  const auto r = connectionOf(grid);
  EXPECT_TRUE(r.mentions("missing point array 'MetricSqrt'")) << r.all();
}

TEST(ConnectionFilterBadInput, WrongComponentCount)
{
  auto grid = mftest::latticeGrid(1);
  setMetric(grid, 6, -1, nullptr);
  const auto r = connectionOf(grid);
  EXPECT_TRUE(r.mentions("'MetricSqrt' has 6 components")) << r.all();
}

TEST(ConnectionFilterBadInput, WrongTupleCount)
{
  // An array built in memory may be shorter than the point list; it must be refused, not read
  // past its end.
  auto grid = mftest::latticeGrid(1);
  setMetric(grid, 9, -1, nullptr);
  grid->GetPointData()->GetArray("MetricSqrt")->SetNumberOfTuples(grid->GetNumberOfPoints() - 3);
  const auto r = connectionOf(grid);
  EXPECT_TRUE(r.mentions("array 'MetricSqrt' has 5 tuples for 8 points")) << r.all();
}

TEST(ConnectionFilterBadInput, NonSpdMetricNamesThePoint)
{
  auto grid = mftest::latticeGrid(1);
  const double bad[9] = {1, 0, 0, 0, 0, 0, 0, 0, 1};
  setMetric(grid, 9, 4, bad);
  const auto r = connectionOf(grid);
  EXPECT_TRUE(r.mentions("point 4: MetricSqrt is not positive definite")) << r.all();
  const double nan[9] = {1, 0, 0, 0, std::nan(""), 0, 0, 0, 1};
  auto grid2 = mftest::latticeGrid(1);
  setMetric(grid2, 9, 2, nan);
  const auto r2 = connectionOf(grid2);
  EXPECT_TRUE(r2.mentions("point 2: MetricSqrt has a non-finite entry")) << r2.all();
}

TEST(ConnectionFilterBadInput, NonSpdSelectedArrayIsNamed)
{
  // A 9-component array other than MetricSqrt selected as the metric (ParaView's array list picks
  // the alphabetically first, e.g. ConnectionWRecovered on Metric Connection's output): the message
  // names the array actually read, not MetricSqrt.
  auto grid = mftest::latticeGrid(1);
  setMetric(grid, 9, -1, nullptr);
  vtkNew<vtkDoubleArray> w;
  w->SetName("ConnectionWRecovered");
  w->SetNumberOfComponents(9);
  w->SetNumberOfTuples(grid->GetNumberOfPoints());
  w->Fill(0.0);
  grid->GetPointData()->AddArray(w);
  vtkNew<vtkMFConnection> connection;
  connection->SetInputData(grid);
  connection->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "ConnectionWRecovered");
  const auto r = mftest::update(connection);
  EXPECT_FALSE(r.succeeded);
  EXPECT_TRUE(r.mentions("point 0: array 'ConnectionWRecovered' (read as the metric square root "
                         "A) is not positive definite"))
    << r.all();
  EXPECT_FALSE(r.mentions("MetricSqrt is not")) << r.all();
}

TEST(ConnectionFilterBadInput, BadMeshes)
{
  {
    vtkNew<vtkUnstructuredGrid> empty;
    EXPECT_TRUE(connectionOf(empty).mentions("empty"));
  }
  {
    auto grid = mftest::latticeGrid(1);
    const vtkIdType tri[3] = {0, 1, 2};
    grid->InsertNextCell(VTK_TRIANGLE, 3, tri);
    setMetric(grid, 9, -1, nullptr);
    const auto r = connectionOf(grid);
    EXPECT_TRUE(r.mentions("cell 6 is a vtkTriangle (type 5)")) << r.all();
  }
  {
    auto grid = mftest::latticeGrid(1);
    // Collapse a vertex onto the plane of the opposite face of tet 0: exactly zero volume.
    vtkNew<vtkIdList> ids;
    grid->GetCellPoints(0, ids);
    double p[3];
    grid->GetPoint(ids->GetId(1), p);
    grid->GetPoints()->SetPoint(ids->GetId(0), p[0], p[1], p[2]);
    setMetric(grid, 9, -1, nullptr);
    const auto r = connectionOf(grid);
    EXPECT_TRUE(r.mentions("volume is exactly zero")) << r.all();
  }
  {
    auto grid = mftest::latticeGrid(1);
    grid->GetPoints()->SetPoint(3, std::nan(""), 0.0, 0.0);
    setMetric(grid, 9, -1, nullptr);
    EXPECT_TRUE(connectionOf(grid).mentions("point 3 has a non-finite coordinate"));
  }
}

// ---- the CLI ---------------------------------------------------------------------------------

TEST(MetricConnectionCli, PresetThenConnection)
{
  const std::string dir = mftest::workDir("mf-cli-connection");
  // VTK XML round trip of a mesh larger than one XML parser buffer (the CLI writes binary, not
  // appended, data for that reason: VTK issue 19258 with Debian 12's expat).
  const std::string metricOut = dir + "/metric.vtu", connOut = dir + "/conn.vtu";
  auto r =
    mftest::runCli("metric " + kDataDir + "/cubeS.mesh --preset layers2d --k 4 -o " + metricOut);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("metric: preset layers2d (k = 4) on"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("eigenvalues of A in [1, 4]"), std::string::npos) << r.output;
  r = mftest::runCli("connection " + metricOut + " --scheme recovered -o " + connOut);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("connection: scheme recovered on"), std::string::npos) << r.output;

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(connOut.c_str());
  reader->Update();
  vtkUnstructuredGrid* out = reader->GetOutput();
  ASSERT_NE(out->GetPointData()->GetArray("MetricSqrt"), nullptr);
  ASSERT_NE(out->GetCellData()->GetArray("CurlMetricSqrt"), nullptr);
  ASSERT_NE(out->GetCellData()->GetArray("ConnectionW"), nullptr);
  ASSERT_NE(out->GetPointData()->GetArray("ConnectionWRecovered"), nullptr);
  // Spot check: the point array round-trips the preset exactly (doubles in the XML file).
  double b[6];
  out->GetBounds(b);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(b[0], b[2], b[4]),
                                Eigen::Vector3d(b[1], b[3], b[5]));
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); i += 17) {
    const Eigen::Vector3d x(out->GetPoint(i));
    Matrix expected;
    mf::matrixToRowMajor9(mf::presetMetricSqrt(mf::MetricPreset::Layers2D, 4.0, x, box),
                          expected.data());
    EXPECT_EQ(tupleOf(out->GetPointData()->GetArray("MetricSqrt"), i), expected) << "point " << i;
  }
  std::filesystem::remove_all(dir);
}

TEST(MetricConnectionCli, Errors)
{
  const std::string dir = mftest::workDir("mf-cli-connection");
  auto r =
    mftest::expectCli("metric " + kDataDir + "/cubeS.mesh --preset spherical -o " + dir + "/x.vtu",
                      2,
                      "unknown metric preset 'spherical'");
  mftest::expectCli("metric " + kDataDir + "/cubeS.mesh -o " + dir + "/x.vtu", 2, "exactly one of");
  mftest::expectCli("metric " + kDataDir + "/cubeS.mesh --from-array Nope -o " + dir + "/x.vtu",
                    1,
                    "missing input array 'Nope'");
  mftest::expectCli(
    "metric " + kDataDir + "/cubeS.mesh --preset radial --k 0 -o " + dir + "/x.vtu", 2, "k = 0");
  mftest::expectCli("metric " + kDataDir + "/cubeS.mesh --matrix 1 0 0 0 1 0 0 0 -1 -o " + dir +
                      "/x.vtu",
                    2,
                    "not positive definite");
  // connection on a mesh without MetricSqrt.
  mftest::expectCli("connection " + kDataDir + "/cubeS.mesh -o " + dir + "/y.vtu",
                    1,
                    "missing point array 'MetricSqrt'");
  mftest::expectCli("connection " + kDataDir + "/cubeS.mesh --scheme fang -o " + dir + "/y.vtu",
                    2,
                    "unknown connection scheme 'fang'");
  mftest::expectCli("connection --help", 0, "--scheme");
  mftest::expectCli("metric --help", 0, "--from-array");
  mftest::expectCli("--threads -1 metric " + kDataDir + "/cubeS.mesh --preset radial -o " + dir +
                      "/x.vtu",
                    2,
                    "--threads must be between 0 (all cores) and 1024");
  r = mftest::runCli("metric " + kDataDir + "/cubeS.mesh --preset radial --k 1e400 -o " + dir +
                     "/x.vtu");
  EXPECT_EQ(r.code, 2) << r.output;
  mftest::expectCli("metric " + kDataDir + "/cubeS.mesh --matrix 1 0 0 0 1 0 0 0 1e400 -o " + dir +
                      "/x.vtu",
                    2,
                    "expects numbers, got '1e400'");
  std::filesystem::remove_all(dir);
}

TEST(MetricConnectionCli, MeditOutputWouldDropTheMetric)
{
  // A .mesh file holds only the geometry: writing the metric there must fail, not lose it.
  const std::string dir = mftest::workDir("mf-cli-connection");
  mftest::expectCli("metric " + kDataDir + "/cubeS.mesh --preset radial -o " + dir + "/out.mesh",
                    1,
                    "cannot hold the arrays MetricSqrt; write .vtu or .vtk");
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.mesh"));
  std::filesystem::remove_all(dir);
}

TEST(MetricConnectionCli, UnwritableOutputFails)
{
  // VTK's writers return success for a file they cannot open; the CLI used to exit 0 then.
  const std::string missing = mftest::workDir("mf-cli-connection") + "/no-such-dir";
  for (const char* ext : {".vtu", ".vtk"}) {
    const std::string out = missing + "/x" + ext;
    const auto r =
      mftest::runCli("metric " + kDataDir + "/cubeS.mesh --preset radial --quiet -o " + out);
    EXPECT_EQ(r.code, 1) << ext << ": " << r.output;
    EXPECT_NE(r.output.find("cannot write '" + out + "'"), std::string::npos) << r.output;
  }
  std::filesystem::remove_all(std::filesystem::path(missing).parent_path());
}

TEST(MetricConnectionCli, TetrahedronWithTooFewIdsInALegacyFile)
{
  // CELLS gives the cell 3 ids but CELL_TYPES calls it a VTK_TETRA (10): the 4th id used to be
  // read from past the cell's connectivity.
  const std::string dir = mftest::workDir("mf-cli-connection");
  const std::string path = dir + "/short.vtk";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("# vtk DataFile Version 3.0\nshort tet\nASCII\nDATASET UNSTRUCTURED_GRID\n"
               "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 4\n3 0 1 2\n"
               "CELL_TYPES 1\n10\n",
               f);
    std::fclose(f);
  }
  mftest::expectCli("metric " + path + " --preset radial -o " + dir + "/x.vtu",
                    1,
                    "cell 0 is a tetrahedron with 3 point ids (4 expected)");
  std::filesystem::remove_all(dir);
}
