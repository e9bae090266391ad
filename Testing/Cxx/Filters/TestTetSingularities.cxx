// Filter tests of vtkMFSingularities on per-tet frame fields (tet meshes with a Frame array): a
// field with one straight singular line gives one valence curve between two boundary ends, with the
// cells and arrays as for voxel frames; listed face matchings (FaceMatchings) are used instead of
// the recomputed ones; bad input fails with a message. Through the CLI: the constant metric on a
// box, on a rotated box, on a 1 x 0.5 x 0.25 box (cubic voxels) and on a thin genus-3 plate,
// straight and turned, gives no singular curve, neither on the voxels nor exported to the tets,
// and the exported ball has the voxel graph's 8 junctions and 20 valence-3 curves; a rounded cube
// has a curve along each rounded edge, and a solid torus four closed loops under its surface.
#include "vtkMFMeditReader.h"
#include "vtkMFSingularities.h"

#include "mfFilterTesting.h"
#include "mfLatticeGrid.h"

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {
const std::string kDataDir = METRICFIELDS_DATA_DIR;

double field(vtkDataObject* d, const char* name)
{
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : std::nan("");
}

// The n^3 Kuhn lattice of the unit cube with the frames of a singular line along z through c
// (the frame turns by sign * azimuth / 4 about z), F = A^-1 R with A = diag(2, 1, 0.5).
vtkSmartPointer<vtkUnstructuredGrid> lineFieldTets(int n, double sign)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = mftest::latticeGrid(n);
  const Eigen::Vector3d c(0.53, 0.46, 0);
  const Eigen::Matrix3d Ainv = Eigen::Vector3d(0.5, 1, 2).asDiagonal();
  vtkNew<vtkDoubleArray> frame;
  frame->SetName("Frame");
  frame->SetNumberOfComponents(9);
  frame->SetNumberOfTuples(grid->GetNumberOfCells());
  for (vtkIdType t = 0; t < grid->GetNumberOfCells(); ++t) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    vtkIdList* ids = grid->GetCell(t)->GetPointIds();
    for (int v = 0; v < 4; ++v) {
      double p[3];
      grid->GetPoint(ids->GetId(v), p);
      x += 0.25 * Eigen::Vector3d(p[0], p[1], p[2]);
    }
    const double azimuth = std::atan2(x.y() - c.y(), x.x() - c.x());
    const Eigen::Matrix3d F =
      Ainv * Eigen::AngleAxisd(sign * azimuth / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k)
        frame->SetComponent(t, 3 * r + k, F(r, k));
  }
  grid->GetCellData()->AddArray(frame);
  return grid;
}

} // namespace

TEST(TetSingularities, LineFieldIsOneValenceCurveBetweenTwoBoundaryEnds)
{
  for (const double sign : {+1.0, -1.0}) {
    vtkNew<vtkMFSingularities> filter;
    filter->SetInputData(lineFieldTets(8, sign));
    const mftest::UpdateResult r = mftest::update(filter);
    ASSERT_TRUE(r.succeeded) << r.all();
    vtkPolyData* out = filter->GetOutput();
    EXPECT_EQ(field(out, "NumberOfCurves"), 1);
    EXPECT_EQ(field(out, sign > 0 ? "Valence3Curves" : "Valence5Curves"), 1);
    EXPECT_EQ(field(out, "OtherCurves"), 0);
    EXPECT_EQ(field(out, "BoundaryEnds"), 2);
    EXPECT_EQ(field(out, "Junctions"), 0);
    EXPECT_EQ(field(out, "InteriorEnds"), 0);
    EXPECT_EQ(field(out, "MaxHolonomyAngle"), 0);
    // One loop per interior edge: with V = 9^3, T = 6 * 8^3 and F_b = 12 * 8^2 boundary
    // triangles, E = V + (4 T + F_b) / 2 - T - 1 = 4184 edges (a ball), 3 F_b / 2 = 1152 of them
    // on the boundary.
    EXPECT_EQ(field(out, "LoopsTested"), 4184 - 1152);
    // Two vertex cells (the ends, at z = 0 and z = 1), then the curve.
    ASSERT_EQ(out->GetNumberOfVerts(), 2);
    ASSERT_EQ(out->GetNumberOfLines(), 1);
    vtkDataArray* nodeType = out->GetCellData()->GetArray("NodeType");
    vtkDataArray* valence = out->GetCellData()->GetArray("Valence");
    EXPECT_EQ(nodeType->GetTuple1(0), 1);
    EXPECT_EQ(nodeType->GetTuple1(1), 1);
    EXPECT_EQ(valence->GetTuple1(2), sign > 0 ? 3 : 5);
    double z0[3], z1[3];
    out->GetPoint(0, z0);
    out->GetPoint(1, z1);
    EXPECT_NEAR(std::abs(z1[2] - z0[2]), 1.0, 1e-12);
    const double length = out->GetCellData()->GetArray("Length")->GetTuple1(2);
    EXPECT_NEAR(length, 1.0, 0.05);
    EXPECT_GE(out->GetCellData()->GetArray("RawLength")->GetTuple1(2), 1.0 - 1e-12);

    // The raw edges: every singular mesh edge as a line, its own type 1/2 or misaligned (4).
    filter->OutputRawEdgesOn();
    filter->Update();
    EXPECT_GT(filter->GetOutput()->GetNumberOfLines(), 8);
    EXPECT_EQ(field(filter->GetOutput(), "NumberOfCurves"), 1);
  }
}

TEST(TetSingularities, ListedMatchingsAreUsed)
{
  // An empty FaceMatchings list says every face is the identity: then no loop is singular,
  // whatever the frames (recomputing them would find the line).
  vtkSmartPointer<vtkUnstructuredGrid> tets = lineFieldTets(6, 1);
  vtkNew<vtkIntArray> rows;
  rows->SetName("FaceMatchings");
  rows->SetNumberOfComponents(5);
  tets->GetFieldData()->AddArray(rows);
  vtkNew<vtkMFSingularities> filter;
  filter->SetInputData(tets);
  ASSERT_TRUE(mftest::update(filter).succeeded);
  EXPECT_EQ(field(filter->GetOutput(), "NumberOfCurves"), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(TetSingularities, BadInputFailsWithAMessage)
{
  vtkNew<vtkMFSingularities> filter;
  vtkSmartPointer<vtkUnstructuredGrid> noFrames = mftest::latticeGrid(2);
  filter->SetInputData(noFrames);
  mftest::expectFailure(filter, "no cell array 'Frame'");

  vtkSmartPointer<vtkUnstructuredGrid> tets = lineFieldTets(2, 1);
  vtkNew<vtkIntArray> rows;
  rows->SetName("FaceMatchings");
  rows->SetNumberOfComponents(4);
  tets->GetFieldData()->AddArray(rows);
  filter->SetInputData(tets);
  mftest::expectFailure(filter, "FaceMatchings has 4 components");

  vtkSmartPointer<vtkUnstructuredGrid> flat = lineFieldTets(2, 1);
  vtkDataArray* frame = flat->GetCellData()->GetArray("Frame");
  for (int c = 0; c < 9; ++c)
    frame->SetComponent(3, c, 0.0);
  filter->SetInputData(flat);
  mftest::expectFailure(filter, "tet 3: the frame");

  std::ostringstream os;
  filter->Print(os);
  for (const char* name :
       {"AlignmentThreshold", "SmoothingIterations", "JunctionCoreLength", "OutputRawEdges"})
    EXPECT_NE(os.str().find(name), std::string::npos) << name;
}

// A singular-graph file (singularities.vtp) as written by run or singularities.
vtkSmartPointer<vtkPolyData> readGraph(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

// The junction positions of a singular-graph file.
std::vector<Eigen::Vector3d> junctions(const std::string& path)
{
  const vtkSmartPointer<vtkPolyData> graph = readGraph(path);
  vtkDataArray* type = graph->GetCellData()->GetArray("NodeType");
  std::vector<Eigen::Vector3d> out;
  for (vtkIdType c = 0; type && c < graph->GetNumberOfVerts(); ++c)
    if (type->GetTuple1(c) == 0) {
      double p[3];
      graph->GetPoint(graph->GetCell(c)->GetPointId(0), p);
      out.emplace_back(p[0], p[1], p[2]);
    }
  return out;
}

// run MESH --preset constant, export --perm, then singularities on the exported tets: the two
// summaries (voxel graph, tet graph) must both contain `graph`.
void expectGraphOnVoxelsAndTets(const std::string& mesh,
                                int depth,
                                const std::string& out,
                                const std::string& graph,
                                const std::string& runOptions = "")
{
  mftest::expectCli("run " + mesh + " --preset constant --depth " + std::to_string(depth) +
                      runOptions + " --no-intermediates -o " + out,
                    0,
                    ", " + graph);
  mftest::expectCli(
    "export " + out + "/frames.vti " + out + "/mesh.vtu --perm -o " + out + ".fra", 0, "export:");
  mftest::expectCli("singularities " + out + ".mesh --fra " + out + ".fra --perm " + out +
                      ".perm -o " + out + "-tets.vtp",
                    0,
                    "singularities: " + graph);
}

// What run and singularities print for a field without singular curves.
const std::string kNoCurve = "0 singular curves (0 valence 3, 0 valence 5, 0 half turn, 0 other), "
                             "0 junctions, 0 boundary ends, 0 interior ends";

// The tets turned by 0.7 rad about axis, written to path.
void writeTurned(vtkUnstructuredGrid* tets, const Eigen::Vector3d& axis, const std::string& path)
{
  vtkNew<vtkUnstructuredGrid> turned;
  turned->DeepCopy(tets);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.7, axis.normalized()).toRotationMatrix();
  for (vtkIdType i = 0; i < turned->GetNumberOfPoints(); ++i) {
    double p[3];
    turned->GetPoint(i, p);
    const Eigen::Vector3d q = Q * Eigen::Vector3d(p[0], p[1], p[2]);
    turned->GetPoints()->SetPoint(i, q.data());
  }
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(turned);
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
}

TEST(TetSingularities, ConstantMetricOnABoxAndARotatedBoxHasNoCurve)
{
  const std::string dir = mftest::workDir("mf-tet-sing");
  // cubeS.mesh, and the same tets rotated by 0.7 rad about (1, -2, 3): the frames follow the
  // rotated faces, constant inside, on a grid that is not aligned with them.
  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName((kDataDir + "/cubeS.mesh").c_str());
  reader->Update();
  writeTurned(reader->GetOutput(), Eigen::Vector3d(1, -2, 3), dir + "/rotated.vtu");
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  expectGraphOnVoxelsAndTets(kDataDir + "/cubeS.mesh", 3, dir + "/box", kNoCurve);
  expectGraphOnVoxelsAndTets(dir + "/rotated.vtu", 3, dir + "/rotated", kNoCurve);
  // The same tets scaled to 1 x 0.5 x 0.25 at depth 5: cubic voxels, 64 x 32 x 16 of them.
  vtkNew<vtkUnstructuredGrid> flat;
  flat->DeepCopy(reader->GetOutput());
  for (vtkIdType i = 0; i < flat->GetNumberOfPoints(); ++i) {
    double p[3];
    flat->GetPoint(i, p);
    const double q[3] = {p[0], 0.5 * p[1], 0.25 * p[2]};
    flat->GetPoints()->SetPoint(i, q);
  }
  writer->SetInputData(flat);
  writer->SetFileName((dir + "/flat.vtu").c_str());
  ASSERT_EQ(writer->Write(), 1);
  expectGraphOnVoxelsAndTets(dir + "/flat.vtu", 5, dir + "/flat", kNoCurve);
  mftest::expectCli("frames " + dir + "/flat/mesh.vtu --depth 5 --steps 1 -o " + dir + "/f.vti",
                    0,
                    "frames: 64 x 32 x 16 voxels");
  std::filesystem::remove_all(dir);
}

TEST(TetSingularities, ThinGenusThreePlateHasNoCurve)
{
  // Testing/Data/holed-plate.off (scripts/make-test-parts.py holed-plate): a thin part with holes
  // whose every edge is convex at 90 or concave at 270 degrees. A polycube hex mesh of it exists,
  // so the right field has no singular curve, however few voxels cross its thickness (0.1: 3
  // voxels at depth 4) and however the grid is turned against it.
  const std::string dir = mftest::workDir("mf-tet-plate");
  mftest::expectCli(
    "mesh " + kDataDir + "/holed-plate.off --max-volume 2e-5 -o " + dir + "/plate.vtu", 0, "mesh:");
  expectGraphOnVoxelsAndTets(dir + "/plate.vtu", 4, dir + "/plate", kNoCurve);
  vtkNew<vtkXMLUnstructuredGridReader> plate;
  plate->SetFileName((dir + "/plate.vtu").c_str());
  plate->Update();
  writeTurned(plate->GetOutput(), Eigen::Vector3d(1, 2, 3), dir + "/turned.vtu");
  expectGraphOnVoxelsAndTets(dir + "/turned.vtu", 4, dir + "/turned", kNoCurve);
  std::filesystem::remove_all(dir);
}

TEST(TetSingularities, ChamferedBracketHasOnlyItsForcedCurve)
{
  // Testing/Data/bracket.off (scripts/make-test-parts.py bracket): an L profile whose outer corner
  // is a 45-degree chamfer. Its two 135-degree edges are features at the default feature angle, so
  // the profile's corners count 6 convex and 1 concave quarter turns, one convex more than a disk
  // allows: the field needs index -1/4 inside, one valence-5 curve through the extrusion from cap
  // to cap, and nothing else. Before the chamfer lines were kept whole (rounding split them into
  // pieces at the bound) and their corners fixed by the chamfer's frame, valence-3 spurs grew
  // from the piece ends and the chamfer's corners (depth 4: 4 curves on the voxels; 6 on the tets,
  // where frames fixed 45 degrees apart met, a tie between two matchings).
  const std::string dir = mftest::workDir("mf-tet-bracket");
  mftest::expectCli(
    "mesh " + kDataDir + "/bracket.off --max-volume 2e-4 -o " + dir + "/bracket.vtu", 0, "mesh:");
  expectGraphOnVoxelsAndTets(dir + "/bracket.vtu",
                             4,
                             dir + "/bracket",
                             "1 singular curves (0 valence 3, 1 valence 5, 0 half turn, 0 other), "
                             "0 junctions, 2 boundary ends, 0 interior ends");
  std::filesystem::remove_all(dir);
}

TEST(TetSingularities, RoundedCubeHasACurveAlongEveryRoundedEdge)
{
  // Testing/Data/rounded-cube.off (scripts/make-test-parts.py rounded-box OUT 0.25 4): the unit
  // cube with edges and corners rounded to r = 0.25, in facets of 8 to 14 degrees, so no feature.
  // Following the normal across a fillet turns the aligned frames a quarter turn about its axis;
  // the two faces then share their frame, and a loop round the fillet carries the quarter turn: a
  // valence-3 curve runs inside every fillet (a sharp cube, whose edges are features, has none:
  // ConstantMetricOnABoxAndARotatedBoxHasNoCurve). 12 edge curves, 8 junctions near the corners, 8
  // short curves to the corners' sphere octants, on the voxels and on the tets
  // (docs/sharp-features.md, "Where the bunny's ends come from").
  const std::string dir = mftest::workDir("mf-tet-rounded-cube");
  mftest::expectCli("mesh " + kDataDir + "/rounded-cube.off --max-volume 2e-4 -o " + dir +
                      "/rounded.vtu",
                    0,
                    "mesh:");
  expectGraphOnVoxelsAndTets(dir + "/rounded.vtu",
                             4,
                             dir + "/rounded",
                             "20 singular curves (20 valence 3, 0 valence 5, 0 half turn, 0 "
                             "other), 8 junctions, 8 boundary ends, 0 interior ends");
  // Each edge curve lies inside its fillet: the middle half of every curve longer than 0.3 at
  // 0.2 r to 0.35 r under the rounded surface (measured 0.287 r to 0.294 r here; 0.25 r at
  // depths 5 and 6 for r = 0.1 and 0.2, at depth 6 for r = 0.05).
  const double r = 0.25;
  const vtkSmartPointer<vtkPolyData> graph = readGraph(dir + "/rounded/singularities.vtp");
  vtkDataArray* length = graph->GetCellData()->GetArray("Length");
  ASSERT_NE(length, nullptr);
  int edgeCurves = 0;
  for (vtkIdType c = 0; c < graph->GetNumberOfCells(); ++c) {
    vtkCell* cell = graph->GetCell(c);
    if (cell->GetNumberOfPoints() < 2 || length->GetTuple1(c) < 0.3)
      continue;
    ++edgeCurves;
    const vtkIdType n = cell->GetNumberOfPoints();
    for (vtkIdType i = n / 4; i < 3 * n / 4; ++i) {
      double p[3];
      graph->GetPoint(cell->GetPointId(i), p);
      const Eigen::Vector3d x(p[0], p[1], p[2]);
      const Eigen::Vector3d inner = x.cwiseMax(r).cwiseMin(1 - r);
      const double depth = r - (x - inner).norm();
      EXPECT_GT(depth, 0.2 * r) << x.transpose();
      EXPECT_LT(depth, 0.35 * r) << x.transpose();
      // ... and in the fillet, not under a face: about the middle of its quarter turn (the two
      // offsets from the edge's axis within a factor 2 of each other, the third zero).
      std::array<double, 3> offset{
        {std::abs(x[0] - inner[0]), std::abs(x[1] - inner[1]), std::abs(x[2] - inner[2])}};
      std::sort(offset.begin(), offset.end());
      EXPECT_EQ(offset[0], 0) << x.transpose();
      EXPECT_LT(offset[2], 2 * offset[1]) << x.transpose();
    }
  }
  EXPECT_EQ(edgeCurves, 12);
  // With roundings narrower than 0.6 taken as sharp (2.4 r, so that the corners' boxes hold their
  // whole turn; 0.5 leaves 32 stubs there: docs/sharp-features.md) the frames are those of the
  // cube's edges and corners, and the part meshes as a cube: no curve on the voxels, and none on
  // the tets, whose export reads the width from frames.vti.
  expectGraphOnVoxelsAndTets(
    dir + "/rounded.vtu", 4, dir + "/sharpened", kNoCurve, " --rounding-width 0.6");
  std::filesystem::remove_all(dir);
}

TEST(TetSingularities, SolidTorusHasFourLoopsUnderItsSurface)
{
  // A solid torus (centre-line radius 0.5, tube radius R = 0.25, 96 x 48 facets): a loop round the
  // tube turns the aligned frames a full turn about it, carried by four valence-3 curves along the
  // tube, closed loops with no junction and no end, as the thin parts of docs/real-parts.md ("Thin
  // smooth parts") converge to. They lie under the surface, not on it: 0.63 R to 0.87 R from the
  // centre-line measured here (0.2 R under it on the thinner torus there), on the voxels and on
  // the tets alike.
  const std::string dir = mftest::workDir("mf-tet-torus");
  const double ring = 0.5, R = 0.25;
  const int nu = 96, nv = 48;
  {
    std::ofstream off(dir + "/torus.off");
    off.precision(17);
    off << "OFF\n" << nu * nv << " " << 2 * nu * nv << " 0\n";
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
        off << (ring + R * std::cos(v)) * std::cos(u) << " "
            << (ring + R * std::cos(v)) * std::sin(u) << " " << R * std::sin(v) << "\n";
      }
    auto id = [&](int i, int j) { return (i % nu) * nv + j % nv; };
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) // outward: (d/du) x (d/dv) points away from the centre-line
        off << "3 " << id(i, j) << " " << id(i + 1, j) << " " << id(i + 1, j + 1) << "\n3 "
            << id(i, j) << " " << id(i + 1, j + 1) << " " << id(i, j + 1) << "\n";
  }
  mftest::expectCli(
    "mesh " + dir + "/torus.off --max-volume 1e-3 -o " + dir + "/torus.vtu", 0, "mesh:");
  const std::string loops = "4 singular curves (4 valence 3, 0 valence 5, 0 half turn, 0 other), "
                            "0 junctions, 0 boundary ends, 0 interior ends";
  expectGraphOnVoxelsAndTets(dir + "/torus.vtu", 4, dir + "/torus", loops);
  for (const std::string& graphFile : {dir + "/torus/singularities.vtp", dir + "/torus-tets.vtp"}) {
    const vtkSmartPointer<vtkPolyData> graph = readGraph(graphFile);
    vtkDataArray* closed = graph->GetCellData()->GetArray("Closed");
    ASSERT_NE(closed, nullptr);
    int curves = 0;
    for (vtkIdType c = 0; c < graph->GetNumberOfCells(); ++c) {
      vtkCell* cell = graph->GetCell(c);
      if (cell->GetNumberOfPoints() < 2)
        continue;
      ++curves;
      EXPECT_EQ(closed->GetTuple1(c), 1) << graphFile << " curve " << c;
      for (vtkIdType i = 0; i < cell->GetNumberOfPoints(); ++i) {
        double p[3];
        graph->GetPoint(cell->GetPointId(i), p);
        const double fromCentreLine = std::hypot(std::hypot(p[0], p[1]) - ring, p[2]);
        EXPECT_GT(fromCentreLine, 0.55 * R) << graphFile;
        EXPECT_LT(fromCentreLine, 0.92 * R) << graphFile;
      }
    }
    EXPECT_EQ(curves, 4) << graphFile;
  }
  std::filesystem::remove_all(dir);
}

TEST(TetSingularities, ExportedBallHasTheVoxelGraph)
{
  // The unit ball, constant metric, depth 4: the cube-shaped graph (8 junctions where three cube
  // edges and a ray meet, 8 rays to the boundary, 20 valence-3 curves) on the voxels and on the
  // tets of the export alike.
  const std::string dir = mftest::workDir("mf-tet-ball");
  expectGraphOnVoxelsAndTets(kDataDir + "/sphere_r0.17.mesh",
                             4,
                             dir + "/ball",
                             "20 singular curves (20 valence 3, 0 valence 5, 0 half turn, 0 "
                             "other), 8 junctions, 8 boundary ends, 0 interior ends");
  // The same junctions: each tet junction within one mesh edge (0.17) of its own voxel junction
  // (measured: 0.124 at most).
  const std::vector<Eigen::Vector3d> voxels = junctions(dir + "/ball/singularities.vtp");
  const std::vector<Eigen::Vector3d> tets = junctions(dir + "/ball-tets.vtp");
  ASSERT_EQ(voxels.size(), 8u);
  ASSERT_EQ(tets.size(), 8u);
  std::set<std::size_t> matched;
  for (const Eigen::Vector3d& t : tets) {
    std::size_t nearest = 0;
    for (std::size_t v = 1; v < voxels.size(); ++v)
      if ((voxels[v] - t).norm() < (voxels[nearest] - t).norm())
        nearest = v;
    EXPECT_LT((voxels[nearest] - t).norm(), 0.17) << t.transpose();
    matched.insert(nearest);
  }
  EXPECT_EQ(matched.size(), 8u);
  std::filesystem::remove_all(dir);
}
