// The stage-by-stage commands of the README (mesh, metric, coefficients, frames) compute the
// frames `metricfields run` computes from the same options: every subcommand takes the same
// defaults (connection scheme, depth, eps, meshing bound, optimiser settings), and `run` sets up
// each step with the stage command's own function.
#include "mfFilterTesting.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkVariant.h"
#include "vtkXMLImageDataReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace {
vtkSmartPointer<vtkImageData> readImage(const std::string& path)
{
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

// Largest |a - b| over the array `name` of two images (infinity if either lacks it or the sizes
// differ).
double largestDifference(vtkImageData* a, vtkImageData* b, const char* name)
{
  vtkDataArray* x = a->GetPointData()->GetArray(name);
  vtkDataArray* y = b->GetPointData()->GetArray(name);
  if (!x || !y || x->GetNumberOfTuples() != y->GetNumberOfTuples() ||
      x->GetNumberOfComponents() != y->GetNumberOfComponents() || x->GetNumberOfTuples() == 0) {
    return INFINITY;
  }
  double largest = 0.0;
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i) {
    for (int c = 0; c < x->GetNumberOfComponents(); ++c) {
      largest = std::max(largest, std::abs(x->GetComponent(i, c) - y->GetComponent(i, c)));
    }
  }
  return largest;
}

std::string schemeOf(vtkImageData* image)
{
  vtkAbstractArray* scheme = image->GetFieldData()->GetAbstractArray("ConnectionScheme");
  return scheme && scheme->GetNumberOfValues() > 0 ? scheme->GetVariantValue(0).ToString() : "";
}

void expectSameFrames(vtkImageData* run, vtkImageData* stages, const std::string& what)
{
  int runDims[3], stageDims[3];
  run->GetDimensions(runDims);
  stages->GetDimensions(stageDims);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(runDims[a], stageDims[a]) << what << ", axis " << a;
  }
  EXPECT_EQ(schemeOf(run), schemeOf(stages)) << what;
  for (const char* name : {"Frame", "Rotation", "SH", "Mask", "Constraint"}) {
    EXPECT_LE(largestDifference(run, stages, name), 1e-12) << what << ", array " << name;
  }
}
} // namespace

TEST(StageCommands, GiveTheFramesOfRun)
{
  const std::string dir = mftest::workDir("mf-stages-vs-run");
  const std::string box = "--box 0 0 0 1 1 1";
  auto r = mftest::runCli("run " + box + " --preset radial --depth 3 -o " + dir + "/run");
  ASSERT_EQ(r.code, 0) << r.output;

  // The README's stage-by-stage commands, all on their defaults but the depth.
  r = mftest::runCli("mesh " + box + " -o " + dir + "/cube.vtu");
  ASSERT_EQ(r.code, 0) << r.output;
  r = mftest::runCli("metric " + dir + "/cube.vtu --preset radial -o " + dir + "/cube-metric.vtu");
  ASSERT_EQ(r.code, 0) << r.output;
  // --threads 1 (mapped onto the filters' ThreadNumber): the result does not depend on it.
  r = mftest::runCli("--threads 1 coefficients " + dir + "/cube-metric.vtu --depth 3 -o " + dir +
                     "/coefficients.vti");
  ASSERT_EQ(r.code, 0) << r.output;
  r = mftest::runCli("--threads 1 frames " + dir + "/coefficients.vti --mesh " + dir +
                     "/cube-metric.vtu -o " + dir + "/frames.vti");
  ASSERT_EQ(r.code, 0) << r.output;
  // frames straight from the mesh (the filter computes the coefficients itself)
  r = mftest::runCli("frames " + dir + "/cube-metric.vtu --depth 3 -o " + dir +
                     "/frames-from-mesh.vti");
  ASSERT_EQ(r.code, 0) << r.output;

  const auto run = readImage(dir + "/run/frames.vti");
  ASSERT_GT(run->GetNumberOfPoints(), 0);
  EXPECT_EQ(schemeOf(run), "recovered");
  expectSameFrames(run, readImage(dir + "/frames.vti"), "frames from coefficients.vti");
  expectSameFrames(run, readImage(dir + "/frames-from-mesh.vti"), "frames from the mesh");
  std::filesystem::remove_all(dir);
}
