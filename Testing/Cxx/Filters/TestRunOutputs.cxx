// The files of `metricfields run`, read back with the plain VTK XML readers: every array is
// written once (frames.vti the frame field, coefficients.vti the transports and the metric),
// Frame and Rotation in single precision within the precision the consumers need, and the curves
// of `singularities frames.vti --coefficients coefficients.vti` are the run's own.
#include "mfFilterTesting.h"
#include "mfMetric.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <type_traits>

namespace {
template<typename Reader>
auto read(const std::string& path)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0u) << path;
  vtkSmartPointer<std::remove_pointer_t<decltype(reader->GetOutput())>> out = reader->GetOutput();
  return out;
}

const char* const kCoefficientArrays[] = {"RotationXPlus",
                                          "RotationYPlus",
                                          "RotationZPlus",
                                          "PairValid",
                                          "MetricSqrt"};

// The one value of field array `name` (NaN when missing, which fails every comparison).
double field(vtkDataObject* d, const char* name)
{
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : std::nan("");
}

Eigen::Matrix3d matrixAt(vtkDataArray* a, vtkIdType i)
{
  double t[9];
  a->GetTuple(i, t);
  return mf::matrixFromRowMajor9(t);
}

void expectSameCurves(vtkPolyData* a, vtkPolyData* b, const std::string& what)
{
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  for (const char* name : {"NumberOfCurves",
                           "Valence3Curves",
                           "Valence5Curves",
                           "Junctions",
                           "BoundaryEnds",
                           "LoopsTested"})
    EXPECT_EQ(field(a, name), field(b, name)) << what << ", " << name;
  const double length = field(b, "TotalLength");
  EXPECT_NEAR(field(a, "TotalLength"), length, 1e-12 * length) << what;
  EXPECT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints()) << what;
}
} // namespace

TEST(RunOutputs, EveryArrayIsWrittenOnce)
{
  const std::string dir = mftest::workDir("mf-run-outputs");
  const std::string run = dir + "/run";
  const mftest::CliResult r = mftest::expectCli(
    "run --box 0 0 0 1 1 1 --preset layers2d --k 10 --depth 2 --timings -o " + run, 0, "run: ");
  // --timings: one row per stage, then the total with the share of writing.
  for (const char* row : {"stage             compute     write  (cpu: compute     write)",
                          "\nmesh ",
                          "\nmetric ",
                          "\ncoefficients ",
                          "\nframes ",
                          "\nsingularities ",
                          "\ntotal "})
    EXPECT_NE(r.output.find(row), std::string::npos) << row << "\n" << r.output;
  EXPECT_NE(r.output.find("\nwall "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" % of it"), std::string::npos) << r.output;

  const auto mesh = read<vtkXMLUnstructuredGridReader>(run + "/mesh.vtu");
  EXPECT_NE(mesh->GetPointData()->GetArray("MetricSqrt"), nullptr);
  const auto coefficients = read<vtkXMLImageDataReader>(run + "/coefficients.vti");
  const auto frames = read<vtkXMLImageDataReader>(run + "/frames.vti");
  ASSERT_EQ(frames->GetNumberOfPoints(), 512);
  ASSERT_EQ(coefficients->GetNumberOfPoints(), 512);
  for (const char* name : kCoefficientArrays) {
    ASSERT_NE(coefficients->GetPointData()->GetArray(name), nullptr) << name;
    EXPECT_EQ(frames->GetPointData()->GetArray(name), nullptr) << name;
  }
  for (const char* name : {"SH", "Energy", "Mask", "Constraint"})
    EXPECT_NE(frames->GetPointData()->GetArray(name), nullptr) << name;
  // SH is the optimiser's work vector, stored in float by default (compact storage, docs/memory.md;
  // `--double-precision` writes it as double).
  EXPECT_EQ(frames->GetPointData()->GetArray("SH")->GetDataType(), VTK_FLOAT);

  // Frame and Rotation in single precision: R orthonormal and F = A^-1 R to float accuracy.
  vtkDataArray* F = frames->GetPointData()->GetArray("Frame");
  vtkDataArray* R = frames->GetPointData()->GetArray("Rotation");
  vtkDataArray* A = coefficients->GetPointData()->GetArray("MetricSqrt");
  ASSERT_NE(F, nullptr);
  ASSERT_NE(R, nullptr);
  EXPECT_EQ(F->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(R->GetDataType(), VTK_FLOAT);
  double worstOrthogonality = 0, worstFrame = 0;
  for (vtkIdType v = 0; v < frames->GetNumberOfPoints(); ++v) {
    const Eigen::Matrix3d rv = matrixAt(R, v), av = matrixAt(A, v);
    worstOrthogonality =
      std::max(worstOrthogonality, (rv.transpose() * rv - Eigen::Matrix3d::Identity()).norm());
    worstFrame = std::max(worstFrame, (av * matrixAt(F, v) - rv).norm());
  }
  EXPECT_LT(worstOrthogonality, 1e-6);
  EXPECT_GT(worstOrthogonality, 0.0); // float32 indeed: the round-off is visible
  EXPECT_LT(worstFrame, 1e-6);

  // The stage command on these files gives the run's curves.
  const auto curves = read<vtkXMLPolyDataReader>(run + "/singularities.vtp");
  ASSERT_GT(field(curves, "NumberOfCurves"), 0);
  mftest::expectCli("singularities " + run + "/frames.vti --coefficients " + run +
                      "/coefficients.vti -o " + dir + "/again.vtp",
                    0,
                    "singularities: ");
  expectSameCurves(read<vtkXMLPolyDataReader>(dir + "/again.vtp"), curves, "from the files");

  // --all-arrays: one self-contained frames.vti, whose curves are the same.
  mftest::expectCli("run --box 0 0 0 1 1 1 --preset layers2d --k 10 --depth 2 --all-arrays -o " +
                      dir + "/all",
                    0,
                    "run: ");
  const auto all = read<vtkXMLImageDataReader>(dir + "/all/frames.vti");
  for (const char* name : kCoefficientArrays)
    EXPECT_NE(all->GetPointData()->GetArray(name), nullptr) << name;
  mftest::expectCli(
    "singularities " + dir + "/all/frames.vti -o " + dir + "/all.vtp", 0, "singularities: ");
  expectSameCurves(read<vtkXMLPolyDataReader>(dir + "/all.vtp"), curves, "--all-arrays");

  // --no-intermediates: no coefficients.vti, so frames.vti keeps the coefficient arrays.
  mftest::expectCli("run --box 0 0 0 1 1 1 --preset layers2d --k 10 --depth 2 --no-intermediates "
                    "-o " +
                      dir + "/noint",
                    0,
                    "run: ");
  EXPECT_FALSE(std::filesystem::exists(dir + "/noint/coefficients.vti"));
  const auto noint = read<vtkXMLImageDataReader>(dir + "/noint/frames.vti");
  for (const char* name : kCoefficientArrays)
    EXPECT_NE(noint->GetPointData()->GetArray(name), nullptr) << name;
  std::filesystem::remove_all(dir);
}
