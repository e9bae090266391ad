// Tetrahedralize and Medit reader: volumes, orientation, round trips and bad input.
#include "vtkMFMeditReader.h"
#include "vtkMFTetMeshConversion.h"
#include "vtkMFTetrahedralize.h"

#include "mfError.h"
#include "mfExpectInputError.h"
#include "mfFilterTesting.h"
#include "mfMedit.h"
#include "mfTetMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {
const std::string kDataDir = METRICFIELDS_DATA_DIR;

double totalVolume(const mf::TetMesh& mesh)
{
  double v = 0.0;
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    v += mesh.volume(t);
  }
  return v;
}
} // namespace

TEST(Tetrahedralize, BoxVolumeEqualsBoxVolume)
{
  vtkNew<vtkMFTetrahedralize> mesher;
  mesher->SetBounds(-1.0, 2.0, 0.0, 0.5, 1.0, 3.0);
  mesher->SetMaxVolume(0.01);
  mesher->Update();
  vtkUnstructuredGrid* grid = mesher->GetOutput();
  ASSERT_GT(grid->GetNumberOfCells(), 300);
  EXPECT_EQ(grid->GetPoints()->GetDataType(), VTK_DOUBLE);
  const mf::TetMesh mesh = mfvtk::toTetMesh(grid);
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    EXPECT_EQ(mesh.inputOrientation[t], 1) << "tet " << t << " is negatively oriented";
    EXPECT_LE(mesh.volume(t), 0.01 * (1.0 + 1e-12));
  }
  EXPECT_NEAR(totalVolume(mesh), 3.0 * 0.5 * 2.0, 1e-12);
}

TEST(Tetrahedralize, SurfaceOfSphere)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  vtkNew<vtkMFTetrahedralize> mesher;
  mesher->SetInputConnection(sphere->GetOutputPort());
  mesher->SetMaxVolume(0.01);
  mesher->Update();
  const mf::TetMesh mesh = mfvtk::toTetMesh(mesher->GetOutput());
  // The polyhedron inscribed in the unit sphere: a bit less than 4/3 pi.
  const double v = totalVolume(mesh);
  EXPECT_GT(v, 0.95 * 4.0 / 3.0 * M_PI);
  EXPECT_LT(v, 4.0 / 3.0 * M_PI);
  // TetGen's "p" keeps the input boundary, so the tets fill the polyhedron itself: its volume by
  // the divergence theorem. Measured agreement is 5e-10 relative, not round-off (presumably
  // TetGen's coplanarity tolerance, 1e-8, at the boundary Steiner points); 1e-8 bounds it.
  vtkNew<vtkMassProperties> surfaceVolume;
  surfaceVolume->SetInputConnection(sphere->GetOutputPort());
  surfaceVolume->Update();
  EXPECT_NEAR(v, surfaceVolume->GetVolume(), 1e-8 * v);
}

TEST(Tetrahedralize, RejectsBadParameters)
{
  vtkNew<vtkMFTetrahedralize> mesher;
  mesher->SetBounds(0, 0, 0, 1, 0, 1);
  auto r = mftest::expectFailure(mesher, "axis 0 has [0, 0]");
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);

  vtkNew<vtkMFTetrahedralize> absurd;
  absurd->SetMaxVolume(1e-12);
  r = mftest::expectFailure(absurd, "refusing");

  vtkNew<vtkMFTetrahedralize> lowQuality;
  lowQuality->SetRadiusEdgeRatio(1.0);
  r = mftest::update(lowQuality);
  EXPECT_TRUE(r.mentions("RadiusEdgeRatio")) << r.all();

  vtkNew<vtkMFTetrahedralize> open;
  vtkNew<vtkPolyData> triangle;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1, 0, 0);
  pts->InsertNextPoint(0, 1, 0);
  triangle->SetPoints(pts);
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[3] = {0, 1, 2};
  polys->InsertNextCell(3, ids);
  triangle->SetPolys(polys);
  open->SetInputData(triangle);
  mftest::expectFailure(open, "closed surface");
}

namespace {
// The closed, triangulated unit cube with one extra polygon inserted after the first triangle.
vtkSmartPointer<vtkPolyData> cubeWithExtraPolygon(const std::vector<vtkIdType>& extra)
{
  vtkNew<vtkPoints> pts;
  for (int c = 0; c < 8; ++c)
    pts->InsertNextPoint(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  static const vtkIdType tris[12][3] = {{0, 2, 3},
                                        {0, 3, 1},
                                        {4, 5, 7},
                                        {4, 7, 6},
                                        {0, 1, 5},
                                        {0, 5, 4},
                                        {2, 6, 7},
                                        {2, 7, 3},
                                        {0, 4, 6},
                                        {0, 6, 2},
                                        {1, 3, 7},
                                        {1, 7, 5}};
  vtkNew<vtkCellArray> polys;
  for (int t = 0; t < 12; ++t) {
    polys->InsertNextCell(3, tris[t]);
    if (t == 0 && !extra.empty())
      polys->InsertNextCell(static_cast<vtkIdType>(extra.size()), extra.data());
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(pts);
  surface->SetPolys(polys);
  return surface;
}
} // namespace

TEST(Tetrahedralize, BadSurfacePolygonsAreReportedNotCrashed)
{
  // The unmodified cube meshes fine (so the failures below are due to the extra polygon).
  {
    vtkNew<vtkMFTetrahedralize> mesher;
    mesher->SetInputData(cubeWithExtraPolygon({}));
    mesher->SetMaxVolume(0.1);
    const auto r = mftest::update(mesher);
    ASSERT_TRUE(r.succeeded) << r.all();
    EXPECT_NEAR(totalVolume(mfvtk::toTetMesh(mesher->GetOutput())), 1.0, 1e-12);
  }
  // A 2-point polygon in the middle: rejected after some facets were filled and before the rest
  // were, which used to make ~tetgenio free uninitialised facets (double free, abort).
  {
    vtkNew<vtkMFTetrahedralize> mesher;
    mesher->SetInputData(cubeWithExtraPolygon({0, 1}));
    mftest::expectFailure(mesher, "surface polygon 1 has 2 points");
  }
  // A point id past the point list (VTK's readers do not check connectivity).
  {
    vtkNew<vtkMFTetrahedralize> mesher;
    mesher->SetInputData(cubeWithExtraPolygon({0, 1, 99}));
    mftest::expectFailure(mesher, "surface polygon 1 refers to point 99, outside [0, 8)");
  }
}

class MeditFiles : public ::testing::TestWithParam<const char*>
{};

TEST_P(MeditFiles, ReaderMatchesFileAndRoundTrips)
{
  const std::string path = kDataDir + "/" + GetParam();
  const mf::MeditMesh medit = mf::readMedit(path);
  ASSERT_FALSE(medit.tetrahedra.empty());

  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(medit.vertices.size()));
  ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(medit.tetrahedra.size()));
  ASSERT_NE(grid->GetCellData()->GetArray("MeditReference"), nullptr);
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); c += 97) {
    EXPECT_EQ(grid->GetCellType(c), VTK_TETRA);
    const vtkIdType* pts;
    vtkIdType n;
    grid->GetCellPoints(c, n, pts);
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(pts[k], medit.tetrahedra[c][k]);
    }
  }

  // Write and read back: identical coordinates (%.17g), connectivity and references.
  // One file per parameter: ctest runs the instances in parallel processes.
  const std::string copy = ::testing::TempDir() + "/roundtrip-" + GetParam();
  mf::writeMedit(copy, medit);
  const mf::MeditMesh again = mf::readMedit(copy);
  EXPECT_EQ(again.vertices, medit.vertices);
  EXPECT_EQ(again.tetrahedra, medit.tetrahedra);
  EXPECT_EQ(again.tetrahedronRefs, medit.tetrahedronRefs);
  EXPECT_EQ(again.triangles, medit.triangles);
  std::remove(copy.c_str());

  // The kernel accepts every tet (both orientations) and keeps the volume.
  const mf::TetMesh mesh = mfvtk::toTetMesh(grid);
  EXPECT_GT(totalVolume(mesh), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Data,
                         MeditFiles,
                         ::testing::Values("cubeS.mesh",
                                           "cubeM.mesh",
                                           "sphere_r0.17.mesh",
                                           "sphere_r0.12.mesh",
                                           "octopus-low.mesh",
                                           "bunny.mesh"));

TEST(MeditReader, CubeVolumeIsOne)
{
  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName((kDataDir + "/cubeS.mesh").c_str());
  reader->Update();
  EXPECT_NEAR(totalVolume(mfvtk::toTetMesh(reader->GetOutput())), 1.0, 1e-12);
}

TEST(MeditReader, SecondVerticesSectionIsRefused)
{
  // Found by the Medit fuzz target's invariant (every element index inside the vertex list): a
  // second Vertices section replaced the points the tets before it index into.
  const std::string path =
    ::testing::TempDir() + "/two-vertices-" + std::to_string(static_cast<long>(getpid())) + ".mesh";
  {
    std::ofstream out(path);
    out << "Vertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n1\n1 2 3 4 0\n"
           "Vertices\n1\n0 0 0 0\nEnd\n";
  }
  mftest::expectInputError([&] { mf::readMedit(path); }, {":10: a second Vertices section"});
  std::remove(path.c_str());
}

TEST(MeditReader, BadFilesGiveErrorsNamingTheLine)
{
  // Per-process name: several build trees may run this test at the same time.
  const std::string path = ::testing::TempDir() + "/bad-reader-test-" +
                           std::to_string(static_cast<long>(getpid())) + ".mesh";
  {
    std::ofstream out(path);
    out << "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n1 0 0 0\n"
           "Tetrahedra\n1\n1 2 3 4 0\nEnd\n";
  }
  mftest::expectInputError([&] { mf::readMedit(path); }, {":9:", "outside [1, 2]"});
  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName(path.c_str());
  mftest::expectFailure(reader, "outside [1, 2]");
  reader->SetFileName((path + ".missing").c_str());
  mftest::expectFailure(reader, "cannot open");

  // A corrupt count (2e9 vertices, one given) is refused against the file size, not a 48 GB
  // allocation.
  {
    std::ofstream out(path);
    out << "MeshVersionFormatted 2\nDimension 3\nVertices\n2000000000\n0 0 0 1\n";
  }
  mftest::expectInputError(
    [&] { mf::readMedit(path); },
    {":4: section Vertices declares 2000000000 elements", "truncated or corrupt"});
  {
    std::ofstream out(path);
    out << "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 nan 0 1\nEnd\n";
  }
  mftest::expectInputError([&] { mf::readMedit(path); },
                           {":5: non-finite value 'nan' for a vertex coordinate"});
  std::remove(path.c_str());
}

TEST(TetMeshConversion, MixedOrientationsAreNormalised)
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1, 0, 0);
  pts->InsertNextPoint(0, 1, 0);
  pts->InsertNextPoint(0, 0, 1);
  pts->InsertNextPoint(0, 0, -1);
  grid->SetPoints(pts);
  const vtkIdType positive[4] = {0, 1, 2, 3};
  const vtkIdType negative[4] = {0, 1, 2, 4}; // below the plane z = 0: negative
  grid->InsertNextCell(VTK_TETRA, 4, positive);
  grid->InsertNextCell(VTK_TETRA, 4, negative);
  const mf::TetMesh mesh = mfvtk::toTetMesh(grid);
  EXPECT_EQ(mesh.inputOrientation[0], 1);
  EXPECT_EQ(mesh.inputOrientation[1], -1);
  EXPECT_NEAR(mesh.volume(0), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(mesh.volume(1), 1.0 / 6.0, 1e-15);
}

TEST(TetMeshConversion, BadInputNamesTheCellOrPoint)
{
  auto expectError = [](vtkDataSet* data, const std::string& fragment) {
    mftest::expectInputError([&] { mfvtk::toTetMesh(data); }, {fragment});
  };
  vtkNew<vtkUnstructuredGrid> empty;
  expectError(empty, "empty");

  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1, 0, 0);
  pts->InsertNextPoint(0, 1, 0);
  pts->InsertNextPoint(0, 0, 1);
  pts->InsertNextPoint(1, 1, 0); // coplanar with 0, 1, 2
  grid->SetPoints(pts);
  const vtkIdType tet[4] = {0, 1, 2, 3};
  const vtkIdType flat[4] = {0, 1, 2, 4};
  const vtkIdType tri[3] = {0, 1, 2};
  grid->InsertNextCell(VTK_TETRA, 4, tet);
  grid->InsertNextCell(VTK_TETRA, 4, flat);
  expectError(grid, "cell 1");
  expectError(grid, "volume is exactly zero");

  vtkNew<vtkUnstructuredGrid> mixed;
  mixed->SetPoints(pts);
  mixed->InsertNextCell(VTK_TETRA, 4, tet);
  mixed->InsertNextCell(VTK_TRIANGLE, 3, tri);
  expectError(mixed, "cell 1 is a vtkTriangle");

  vtkNew<vtkUnstructuredGrid> nan;
  vtkNew<vtkPoints> nanPts;
  nanPts->DeepCopy(pts);
  nanPts->SetPoint(3, 0, 0, std::nan(""));
  nan->SetPoints(nanPts);
  nan->InsertNextCell(VTK_TETRA, 4, tet);
  expectError(nan, "point 3 has a non-finite coordinate");

  // The cell type alone is trusted by nothing: a "tetrahedron" with 3 ids (as a malformed legacy
  // file gives) and one naming a point that does not exist.
  vtkNew<vtkUnstructuredGrid> short3;
  short3->SetPoints(pts);
  short3->InsertNextCell(VTK_TETRA, 4, tet);
  short3->InsertNextCell(VTK_TETRA, 3, tri);
  expectError(short3, "cell 1 is a tetrahedron with 3 point ids (4 expected)");
  vtkNew<vtkUnstructuredGrid> outside;
  outside->SetPoints(pts);
  const vtkIdType far[4] = {0, 1, 2, 9};
  outside->InsertNextCell(VTK_TETRA, 4, far);
  expectError(outside, "cell 0 refers to point 9, outside [0, 5)");
}

TEST(MeshCli, CorruptOffCountIsATruncatedFile)
{
  // 10^12 vertices claimed, one given: VTK aborted the process allocating them up front.
  const std::string dir = mftest::workDir("mf-cli-meshing");
  const std::string path = dir + "/huge.off";
  {
    std::ofstream out(path);
    out << "OFF\n1000000000000 1 0\n0 0 0\n";
  }
  mftest::expectCli(
    "mesh " + path + " -o " + dir + "/x.vtu", 1, "truncated vertex list at vertex 1");
  std::filesystem::remove_all(dir);
}
