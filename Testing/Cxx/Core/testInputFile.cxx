// Header checks of input files: declared sizes against the file and the memory limit, binary
// garbage, directories; and that valid headers pass.
#include "mfExpectInputError.h"
#include "mfInputFile.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace {
// Per-process names: several build trees may run these tests at the same time.
std::string temp(const std::string& name)
{
  return ::testing::TempDir() + "/mf-" + std::to_string(static_cast<long>(getpid())) + "-" + name;
}

std::string file(const std::string& name, const std::string& content)
{
  const std::string path = temp(name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

const double kGiB = 1024.0 * 1024.0 * 1024.0;

const char* kLegacyTet = "# vtk DataFile Version 3.0\ntet\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                         "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\n"
                         "CELL_TYPES 1\n10\n";
} // namespace

TEST(InputFile, PrintableEscapesBinaryAndCuts)
{
  EXPECT_EQ(mf::printable("ab\x01\xff\n"), "ab\\x01\\xff\n");
  EXPECT_EQ(mf::printable("abcdef", 3), "abc...");
}

TEST(InputFile, DirectoryAndMissingFile)
{
  const std::string dir = temp("adir.vtu");
  ::mkdir(dir.c_str(), 0700);
  mftest::expectInputError([&] { mf::checkInputFile(dir); }, {"is a directory, not a file"});
  mftest::expectInputError([&] { mf::checkInputFile(temp("none.vtu")); }, {"cannot open"});
  ::rmdir(dir.c_str());
}

TEST(InputFile, LegacyDeclaredSizes)
{
  const std::string ok = file("ok.vtk", kLegacyTet);
  EXPECT_NO_THROW(mf::checkInputFile(ok, kGiB));
  // 10^12 points: 12 TB of floats, more than any limit here.
  const std::string huge = file("huge.vtk",
                                "# vtk DataFile Version 3.0\nhuge\nASCII\n"
                                "DATASET UNSTRUCTURED_GRID\nPOINTS 1000000000000 "
                                "float\n0 0 0\n");
  mftest::expectInputError([&] { mf::checkInputFile(huge, kGiB); },
                           {"declares POINTS 1000000000000", "more than the readers' limit"});
  // 1000 points in ASCII need at least 3000 characters.
  const std::string shortFile = file("short.vtk",
                                     "# vtk DataFile Version 3.0\nx\nASCII\n"
                                     "DATASET UNSTRUCTURED_GRID\nPOINTS 1000 "
                                     "float\n0 0 0\n");
  mftest::expectInputError([&] { mf::checkInputFile(shortFile, kGiB); },
                           {"POINTS 1000 float", "truncated or corrupt"});
  mftest::expectInputError([&] { mf::checkInputFile(file("bad.vtk", "\x01\x02garbage"), kGiB); },
                           {"is not a legacy VTK file", "\\x01\\x02garbage"});
  // Binary: 2 points of 12 bytes declared, 12 bytes present.
  std::string binary = "# vtk DataFile Version 3.0\nb\nBINARY\nDATASET UNSTRUCTURED_GRID\n"
                       "POINTS 2 float\n";
  binary += std::string(12, '\0');
  mftest::expectInputError([&] { mf::checkInputFile(file("trunc.vtk", binary), kGiB); },
                           {"POINTS 2 float", "truncated"});
  std::remove(ok.c_str());
  std::remove(huge.c_str());
  std::remove(shortFile.c_str());
}

TEST(InputFile, XMLDeclaredSizes)
{
  const std::string header = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">\n"
                             "<UnstructuredGrid>\n";
  const std::string huge = file("huge.vtu",
                                header + "<Piece NumberOfPoints=\"1000000000000\" "
                                         "NumberOfCells=\"1\"></Piece></UnstructuredGrid>"
                                         "</VTKFile>\n");
  mftest::expectInputError([&] { mf::checkInputFile(huge, kGiB); },
                           {"NumberOfPoints=\"1000000000000\"", "more than the readers' limit"});
  // 100 points of 3 Float64 in ASCII: 300 values, a character each at least.
  const std::string shortFile =
    file("short.vtu",
         header + "<Piece NumberOfPoints=\"100\" NumberOfCells=\"0\"><Points><DataArray "
                  "type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0"
                  "</DataArray></Points></Piece></UnstructuredGrid></VTKFile>\n");
  mftest::expectInputError([&] { mf::checkInputFile(shortFile, kGiB); },
                           {"Points array", "100 tuples of 3 components", "truncated or corrupt"});
  const std::string image = file("huge.vti",
                                 "<VTKFile type=\"ImageData\"><ImageData "
                                 "WholeExtent=\"0 99999 0 99999 0 99999\">"
                                 "</ImageData></VTKFile>");
  mftest::expectInputError([&] { mf::checkInputFile(image, kGiB); },
                           {"the extent 0 99999 0 99999 0 99999", "1e+15 points"});
  const std::string ok =
    file("ok.vti",
         "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1 0 1 0 1\"><Piece "
         "Extent=\"0 1 0 1 0 1\"><PointData><DataArray type=\"UInt8\" Name=\"Mask\" "
         "format=\"ascii\">1 1 1 1 1 1 1 1</DataArray></PointData></Piece></ImageData>"
         "</VTKFile>");
  EXPECT_NO_THROW(mf::checkInputFile(ok, kGiB));
  mftest::expectInputError([&] { mf::checkInputFile(file("bad.vtu", "\xff\xfe\x00x"), kGiB); },
                           {"is not a VTK XML file"});
  std::remove(huge.c_str());
  std::remove(shortFile.c_str());
  std::remove(image.c_str());
  std::remove(ok.c_str());
}

TEST(InputFile, PLYAndSTL)
{
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 1\n"
                          "property list uchar int vertex_indices\nend_header\n";
  EXPECT_NO_THROW(mf::checkInputFile(file("ok.ply", ply + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), kGiB));
  mftest::expectInputError(
    [&] { mf::checkInputFile(file("trunc.ply", ply + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n"), kGiB); },
    {"item 0 of element face 1 has too few values"});
  // Binary STL: 80-byte header, count 1000, but no triangles.
  std::string stl(80, '\0');
  stl += std::string("\xe8\x03\x00\x00", 4);
  mftest::expectInputError([&] { mf::checkInputFile(file("trunc.stl", stl), kGiB); },
                           {"declares 1000 triangles (binary STL)", "truncated or corrupt"});
  mftest::expectInputError(
    [&] { mf::checkInputFile(file("bin.obj", std::string(40, '\x01')), kGiB); },
    {"holds binary data, but .obj is a text format"});
}
