// vtkMFAdaptiveFrameField: the leaves tile the inside of the domain with rotations and frames
// F = A^-1 R, the resampled image carries vtkMFFrameField's arrays from the leaf at every voxel
// centre, the singular graph of the ball is the uniform runs' one, flat boxes get cubic leaves and
// no singular curve (one thinner than the coarsest cut's cubes too), and bad input is refused.
#include "mfFilterTesting.h"

#include "vtkMFAdaptiveFrameField.h"
#include "vtkMFMeditReader.h"
#include "vtkMFMetricField.h"

#include "vtkAbstractArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVariant.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {
const std::string kDataDir = METRICFIELDS_DATA_DIR;

Eigen::Matrix3d matrix(vtkDataArray* a, vtkIdType i)
{
  double t[9];
  a->GetTuple(i, t);
  return Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(t);
}

double field(vtkDataObject* d, const char* name)
{
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : -1;
}

// The unit ball (sphere_r0.17.mesh) with a preset metric; the filter keeps its reader alive.
vtkSmartPointer<vtkMFMetricField> ballMetric(int preset)
{
  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName((kDataDir + "/sphere_r0.17.mesh").c_str());
  auto metric = vtkSmartPointer<vtkMFMetricField>::New();
  metric->SetInputConnection(reader->GetOutputPort());
  metric->SetSourceToPreset();
  metric->SetPreset(preset);
  return metric;
}

TEST(AdaptiveFrameField, BallLeavesImageAndGraph)
{
  auto metric = ballMetric(vtkMFMetricField::PRESET_CONSTANT);
  vtkNew<vtkMFAdaptiveFrameField> adaptive;
  adaptive->SetInputConnection(metric->GetOutputPort());
  adaptive->SetDepth(4);
  adaptive->SetInteriorDepth(2);
  adaptive->SetResampleDepth(3);
  ASSERT_TRUE(mftest::update(adaptive).succeeded);

  vtkUnstructuredGrid* leaves = adaptive->GetOutput();
  const vtkIdType n = leaves->GetNumberOfCells();
  EXPECT_EQ(n, static_cast<vtkIdType>(field(leaves, "InsideLeaves")));
  EXPECT_LT(n, static_cast<vtkIdType>(field(leaves, "Leaves")));
  vtkDataArray* rotation = leaves->GetCellData()->GetArray("Rotation");
  vtkDataArray* frame = leaves->GetCellData()->GetArray("Frame");
  vtkDataArray* depth = leaves->GetCellData()->GetArray("Depth");
  ASSERT_TRUE(rotation && frame && depth && leaves->GetCellData()->GetArray("SH") &&
              leaves->GetCellData()->GetArray("Energy"));
  int minDepth = 99, maxDepth = -1;
  for (vtkIdType c = 0; c < n; ++c) {
    EXPECT_EQ(leaves->GetCellType(c), VTK_VOXEL);
    const Eigen::Matrix3d R = matrix(rotation, c);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_LT((matrix(frame, c) - R).norm(), 1e-12); // A = I
    // The cell's size is its depth's (the box of the ball is [-1, 1]^3 up to the mesh's bounds).
    double b[6];
    leaves->GetCell(c)->GetBounds(b);
    const int d = static_cast<int>(depth->GetTuple1(c));
    EXPECT_NEAR((b[1] - b[0]) * (1 << (d + 1)), 2.0, 0.01);
    minDepth = std::min(minDepth, d);
    maxDepth = std::max(maxDepth, d);
  }
  EXPECT_EQ(minDepth, 2);
  EXPECT_EQ(maxDepth, 4);

  vtkImageData* image = adaptive->GetResampledOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 16);
  EXPECT_EQ(dims[2], 16);
  for (const char* name : {"Frame", "Rotation", "SH", "Energy", "Mask", "Constraint", "Depth"})
    EXPECT_TRUE(image->GetPointData()->GetArray(name)) << name;

  vtkPolyData* graph = adaptive->GetSingularGraphOutput();
  EXPECT_EQ(field(graph, "Junctions"), 8);
  EXPECT_EQ(field(graph, "NumberOfCurves"), 20);
  EXPECT_GT(field(graph, "Iterations"), 0);
}

TEST(AdaptiveFrameField, FlatBoxesGetCubicLeavesAndNoCurve)
{
  // cubeS's tets scaled to 1 x 0.5 x 0.25: the root is the cube around the box, so every leaf
  // is a cube of side 2^-(depth + 1) (a root over the box made them 1 x 0.5 x 0.25 too), the image
  // has equal spacings, and the constant metric gives the box's axes everywhere: no curve. And
  // 1 x 0.5 x 0.05, thinner than the coarsest cut's cubes: no centre of theirs lies inside it, so
  // the solve starts at the first cut that has one (it used to stop on "the domain is empty").
  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName((kDataDir + "/cubeS.mesh").c_str());
  reader->Update();
  for (double thickness : {0.25, 0.05}) {
    vtkNew<vtkUnstructuredGrid> flat;
    flat->DeepCopy(reader->GetOutput());
    for (vtkIdType i = 0; i < flat->GetNumberOfPoints(); ++i) {
      double p[3];
      flat->GetPoint(i, p);
      const double q[3] = {p[0], 0.5 * p[1], thickness * p[2]};
      flat->GetPoints()->SetPoint(i, q);
    }
    double bounds[6];
    flat->GetBounds(bounds);
    ASSERT_NEAR(bounds[1] - bounds[0], 1, 1e-12);
    vtkNew<vtkMFMetricField> metric;
    metric->SetInputData(flat);
    metric->SetSourceToPreset();
    metric->SetPreset(vtkMFMetricField::PRESET_CONSTANT);
    vtkNew<vtkMFAdaptiveFrameField> adaptive;
    adaptive->SetInputConnection(metric->GetOutputPort());
    adaptive->SetDepth(4);
    adaptive->SetInteriorDepth(2);
    adaptive->SetResampleDepth(3);
    ASSERT_TRUE(mftest::update(adaptive).succeeded) << thickness;

    vtkUnstructuredGrid* leaves = adaptive->GetOutput();
    vtkDataArray* depth = leaves->GetCellData()->GetArray("Depth");
    ASSERT_TRUE(depth && leaves->GetNumberOfCells() > 0);
    int finest = 0;
    for (vtkIdType c = 0; c < leaves->GetNumberOfCells(); ++c) {
      double b[6];
      leaves->GetCell(c)->GetBounds(b);
      const int d = static_cast<int>(depth->GetTuple1(c));
      const double side = std::ldexp(1.0, -(d + 1));
      for (int a = 0; a < 3; ++a)
        ASSERT_NEAR(b[2 * a + 1] - b[2 * a], side, 1e-12) << "leaf " << c << " axis " << a;
      finest = std::max(finest, d);
    }
    EXPECT_EQ(finest, 4);
    double spacing[3];
    adaptive->GetResampledOutput()->GetSpacing(spacing);
    for (double h : spacing)
      EXPECT_NEAR(h, 1.0 / 16, 1e-12);
    vtkPolyData* graph = adaptive->GetSingularGraphOutput();
    EXPECT_EQ(field(graph, "NumberOfCurves"), 0) << thickness;
    EXPECT_EQ(field(graph, "BoundaryEnds"), 0) << thickness;
  }
}

TEST(AdaptiveFrameField, EverySchemeIsTaken)
{
  // The four connection schemes of vtkMFRotationCoefficients, piecewise-constant (3) included: it
  // used to be clamped to centroid (2), so `run --adaptive --scheme piecewise-constant` silently
  // gave the centroid field.
  auto metric = ballMetric(vtkMFMetricField::PRESET_RADIAL);
  std::vector<Eigen::Matrix3d> first;
  for (int scheme : {2, 3}) {
    vtkNew<vtkMFAdaptiveFrameField> adaptive;
    adaptive->SetInputConnection(metric->GetOutputPort());
    adaptive->SetDepth(3);
    adaptive->SetScheme(scheme);
    EXPECT_EQ(adaptive->GetScheme(), scheme);
    ASSERT_TRUE(mftest::update(adaptive).succeeded);
    vtkDataArray* frame = adaptive->GetOutput()->GetCellData()->GetArray("Frame");
    ASSERT_NE(frame, nullptr);
    // The resampled image names its scheme, as the coefficients do: `export --perm` matches the
    // faces with the same connection.
    vtkAbstractArray* name =
      adaptive->GetResampledOutput()->GetFieldData()->GetAbstractArray("ConnectionScheme");
    ASSERT_NE(name, nullptr);
    EXPECT_EQ(name->GetVariantValue(0).ToString(), scheme == 2 ? "centroid" : "piecewise-constant");
    if (first.empty()) {
      for (vtkIdType c = 0; c < frame->GetNumberOfTuples(); ++c)
        first.push_back(matrix(frame, c));
      continue;
    }
    ASSERT_EQ(static_cast<std::size_t>(frame->GetNumberOfTuples()), first.size());
    double largest = 0;
    for (vtkIdType c = 0; c < frame->GetNumberOfTuples(); ++c)
      largest = std::max(largest, (matrix(frame, c) - first[static_cast<std::size_t>(c)]).norm());
    EXPECT_GT(largest, 1e-3) << "piecewise-constant gave the centroid scheme's frames";
  }
  vtkNew<vtkMFAdaptiveFrameField> adaptive;
  adaptive->SetScheme(4);
  EXPECT_EQ(adaptive->GetScheme(), 3);
}

TEST(AdaptiveFrameField, SizeIsEstimatedAndTooLargeIsRefused)
{
  // The ball's tree at depth 4 fits the estimate's count: the estimate is its exact leaf count,
  // and the resampled voxels are 8^(ResampleDepth + 1).
  auto metric = ballMetric(vtkMFMetricField::PRESET_CONSTANT);
  metric->Update();
  vtkNew<vtkMFAdaptiveFrameField> adaptive;
  adaptive->SetInputConnection(metric->GetOutputPort());
  adaptive->SetDepth(4);
  adaptive->SetInteriorDepth(2);
  adaptive->SetResampleDepth(3);
  ASSERT_EQ(adaptive->EstimateSize(metric->GetOutput()), 1);
  EXPECT_EQ(adaptive->GetEstimatedFirstPassLeaves(), 0);
  EXPECT_FALSE(adaptive->GetEstimateLacksSingularBand());
  EXPECT_EQ(adaptive->GetEstimatedResampledVoxels(), 4096);
  EXPECT_GT(adaptive->GetEstimatedMemory(), 64);
  ASSERT_TRUE(mftest::update(adaptive).succeeded);
  EXPECT_EQ(adaptive->GetEstimatedLeaves(), field(adaptive->GetOutput(), "Leaves"));

  // With the singular-curve criterion the first pass is estimated, the final tree without the
  // singular band.
  adaptive->SetSingularDepth(4);
  ASSERT_EQ(adaptive->EstimateSize(metric->GetOutput()), 1);
  EXPECT_GT(adaptive->GetEstimatedFirstPassLeaves(), 0);
  EXPECT_LT(adaptive->GetEstimatedFirstPassLeaves(), adaptive->GetEstimatedLeaves());
  EXPECT_TRUE(adaptive->GetEstimateLacksSingularBand());

  // Every leaf to depth 12: 8^13 leaves, refused before anything is allocated; and a limit below
  // the estimate of a small tree.
  adaptive->SetSingularDepth(-1);
  adaptive->SetDepth(12);
  adaptive->SetInteriorDepth(12);
  mftest::expectFailure(adaptive,
                        "the octree of depth 12 needs an estimated 549755813888 leaves and 4096 "
                        "resampled voxels");
  adaptive->SetDepth(4);
  adaptive->SetInteriorDepth(2);
  adaptive->SetMaximumMemory(10);
  mftest::expectFailure(adaptive, "more than the limit of 10 MiB; refused before allocating");
}

TEST(AdaptiveFrameField, BadInputIsRefused)
{
  vtkNew<vtkMFAdaptiveFrameField> adaptive;
  vtkNew<vtkUnstructuredGrid> empty;
  adaptive->SetInputData(empty);
  adaptive->SetDepth(13);
  mftest::expectFailure(adaptive, "Depth must be in [0, 12]");
  adaptive->SetDepth(3);
  adaptive->SetResampleDepth(11);
  mftest::expectFailure(adaptive, "ResampleDepth must be -1 or in [0, 10]");
  adaptive->SetResampleDepth(-1);
  adaptive->SetHolonomyDepth(13);
  mftest::expectFailure(adaptive, "the criteria's depths must be -1 (off) or in [0, 12]; got 13");
  adaptive->SetHolonomyDepth(-1);
  adaptive->SetCellMetric(2);
  mftest::expectFailure(adaptive, "CellMetric 2 is not one of 0 (mean) and 1 (edge lengths)");
  adaptive->SetCellMetric(0);
  mftest::expectFailure(adaptive, "empty");
}
} // namespace
