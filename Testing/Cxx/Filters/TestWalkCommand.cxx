// `metricfields walk`: the CLI output equals the kernel walk (ids, and t bit for bit through
// %.17g) on a Kuhn lattice written as .vtu, including degenerate and outside segments; bad input
// gives the documented exit codes and messages.
#include "mfFilterTesting.h"
#include "vtkMFTetMeshConversion.h"

#include "../Core/mfWalkReference.h"

#include "mfSegmentWalk.h"

#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {
std::vector<std::vector<double>> readLines(const std::string& path)
{
  std::vector<std::vector<double>> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::vector<double> v;
    double x;
    while (f >> x) {
      v.push_back(x);
    }
    lines.push_back(v);
  }
  return lines;
}

/// Writes the mesh as a binary .vtu; returns vtkXMLWriter::Write's result (1 on success).
int writeVtu(const mf::TetMesh& mesh, const std::string& path)
{
  vtkNew<vtkUnstructuredGrid> grid;
  mfvtk::fromTetMesh(mesh, grid);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  writer->SetFileName(path.c_str());
  return writer->Write();
}
} // namespace

TEST(WalkCommand, MatchesTheKernelWalk)
{
  const std::string dir = mftest::workDir("mf-walk-cli");
  const mf::TetMesh mesh = mfref::latticeMesh(3, 6);
  ASSERT_EQ(writeVtu(mesh, dir + "/lattice.vtu"), 1);
  std::vector<mfref::Segment> segments;
  for (const auto& c : mfref::latticeClasses(3, 40, 77)) {
    segments.insert(segments.end(), c.segments.begin(), c.segments.end());
  }
  {
    std::ofstream segs(dir + "/segs.txt");
    segs.precision(17);
    segs << "# x0 y0 z0 x1 y1 z1\n\n";
    for (const auto& s : segments) {
      segs << s.first.x() << " " << s.first.y() << " " << s.first.z() << " " << s.second.x() << " "
           << s.second.y() << " " << s.second.z() << "\n";
    }
  }
  const auto plain = mftest::runCli("walk " + dir + "/lattice.vtu --segments " + dir +
                                    "/segs.txt -o " + dir + "/cells.txt");
  ASSERT_EQ(plain.code, 0) << plain.output;
  EXPECT_NE(plain.output.find("walk: " + std::to_string(segments.size()) + " segments"),
            std::string::npos)
    << plain.output;
  const auto withPieces = mftest::runCli("walk " + dir + "/lattice.vtu --segments " + dir +
                                         "/segs.txt -o " + dir + "/pieces.txt --pieces --quiet");
  ASSERT_EQ(withPieces.code, 0) << withPieces.output;
  EXPECT_TRUE(withPieces.output.empty()) << withPieces.output;

  const auto cells = readLines(dir + "/cells.txt");
  const auto pieces = readLines(dir + "/pieces.txt");
  ASSERT_EQ(cells.size(), segments.size());
  ASSERT_EQ(pieces.size(), segments.size());
  mf::SegmentWalker walker(mesh);
  std::vector<mf::WalkPiece> expected;
  int outsideSeen = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    walker.walk(segments[i].first, segments[i].second, expected);
    const std::size_t k = expected.size();
    ASSERT_EQ(cells[i].size(), 1 + k) << "line " << i;
    ASSERT_EQ(pieces[i].size(), 1 + 3 * k) << "line " << i;
    EXPECT_EQ(cells[i][0], static_cast<double>(k));
    EXPECT_EQ(pieces[i][0], static_cast<double>(k));
    for (std::size_t j = 0; j < k; ++j) {
      EXPECT_EQ(cells[i][1 + j], expected[j].tet) << "line " << i;
      EXPECT_EQ(pieces[i][1 + 3 * j], expected[j].tet) << "line " << i;
      EXPECT_EQ(pieces[i][2 + 3 * j], expected[j].tIn) << "line " << i;
      EXPECT_EQ(pieces[i][3 + 3 * j], expected[j].tOut) << "line " << i;
      outsideSeen += expected[j].tet == -1;
    }
  }
  EXPECT_GT(outsideSeen, 5); // the class "leaving the domain" reached the file as -1
  std::filesystem::remove_all(dir);
}

TEST(WalkCommand, BadInput)
{
  const std::string dir = mftest::workDir("mf-walk-cli-bad");
  const mf::TetMesh mesh = mfref::latticeMesh(1, 6);
  ASSERT_EQ(writeVtu(mesh, dir + "/cube.vtu"), 1);
  {
    std::ofstream bad(dir + "/bad.txt");
    bad << "0 0 0 1 1 1\n0.5 0.5 0.5 1 x 1\n";
    std::ofstream truncated(dir + "/short.txt");
    truncated << "0 0 0 1 1\n";
  }
  const std::string meshFile = dir + "/cube.vtu";
  auto r =
    mftest::expectCli("walk " + meshFile + " --segments " + dir + "/short.txt -o " + dir + "/o",
                      1,
                      "short.txt:1: expected 6 numbers");
  mftest::expectCli("walk " + meshFile + " --segments " + dir + "/bad.txt -o " + dir + "/o",
                    1,
                    "bad.txt:2: expected 6 numbers");
  mftest::expectCli(
    "walk " + meshFile + " --segments " + dir + "/missing.txt -o " + dir + "/o", 1, "cannot open");
  mftest::expectCli(
    "walk " + meshFile + " -o " + dir + "/o", 2, "missing required option --segments");
  r = mftest::runCli("walk --segments " + dir + "/bad.txt -o " + dir + "/o");
  EXPECT_EQ(r.code, 2) << r.output;
  std::filesystem::remove_all(dir);
}
