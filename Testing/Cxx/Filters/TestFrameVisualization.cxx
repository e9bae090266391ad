// Frame glyphs and frame streamlines on synthetic frame images with known geometry.
#include "vtkMFFrameGlyphs.h"
#include "vtkMFFrameStreamlines.h"

#include "mfFilterTesting.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMassProperties.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {
// An n^3 image over [-1, 1]^3 whose points carry Frame = frameAt(x) and Mask = inside(x).
vtkSmartPointer<vtkImageData> frameImage(
  int n,
  const std::function<Eigen::Matrix3d(const Eigen::Vector3d&)>& frameAt,
  const std::function<bool(const Eigen::Vector3d&)>& inside = nullptr)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetOrigin(-1, -1, -1);
  image->SetSpacing(2.0 / (n - 1), 2.0 / (n - 1), 2.0 / (n - 1));
  vtkNew<vtkDoubleArray> frames;
  frames->SetName("Frame");
  frames->SetNumberOfComponents(9);
  frames->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i) {
    Eigen::Vector3d x;
    image->GetPoint(i, x.data());
    const Eigen::Matrix3d F = frameAt(x);
    for (int c = 0; c < 9; ++c)
      frames->SetComponent(i, c, F(c / 3, c % 3));
    mask->SetValue(i, inside ? inside(x) : 1);
  }
  image->GetPointData()->AddArray(frames);
  image->GetPointData()->AddArray(mask);
  return image;
}

Eigen::Matrix3d rotationZ(double angle)
{
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
} // namespace

TEST(FrameGlyphs, BoxesHaveTheFrameShape)
{
  // F = R_z(30 deg) diag(1, 2, 0.5): every glyph is that parallelepiped, scaled.
  const Eigen::Matrix3d F = rotationZ(M_PI / 6) * Eigen::Vector3d(1, 2, 0.5).asDiagonal();
  auto image = frameImage(
    9,
    [&](const Eigen::Vector3d&) { return F; },
    [](const Eigen::Vector3d& x) { return x.z() < 0.1; });
  vtkNew<vtkMFFrameGlyphs> glyphs;
  glyphs->SetInputData(image);
  glyphs->SetStride(2);
  glyphs->SetScaleFactor(0.5);
  ASSERT_TRUE(mftest::update(glyphs).succeeded);
  vtkPolyData* out = glyphs->GetOutput();
  // Samples at i, j, k in {0, 2, 4, 6, 8}; z < 0.1 keeps k in {0, 2, 4}: 5 * 5 * 3 boxes.
  const int boxes = 5 * 5 * 3;
  ASSERT_EQ(out->GetNumberOfCells(), 6 * boxes);
  ASSERT_NE(out->GetCellData()->GetArray("FrameAxis"), nullptr);

  // Total volume: boxes * det(scale F), scale = 0.5 * (2 * 0.25) / max|F_i| = 0.25 / 2.
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(out);
  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(triangles->GetOutputPort());
  mass->Update();
  const double scale = 0.5 * (2 * 0.25) / 2.0;
  EXPECT_NEAR(mass->GetVolume(), boxes * std::pow(scale, 3) * F.determinant(), 1e-12);
  // Every face is oriented outwards: its normal points away from its box's centre.
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c) {
    const vtkIdType box = c / 6;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int k = 0; k < 8; ++k) {
      Eigen::Vector3d x;
      out->GetPoint(8 * box + k, x.data());
      centre += x / 8.0;
    }
    const vtkIdType* ids;
    vtkIdType n;
    out->GetCellPoints(c, n, ids);
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k)
      out->GetPoint(ids[k], p[k].data());
    const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[3] - p[0]);
    EXPECT_GT(normal.dot((p[0] + p[2]) / 2.0 - centre), 0.0) << "face " << c;
  }
}

TEST(FrameGlyphs, RejectsMissingFrames)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 3, 3);
  vtkNew<vtkMFFrameGlyphs> glyphs;
  glyphs->SetInputData(image);
  mftest::expectFailure(glyphs, "no frame array");
}

TEST(FrameGlyphs, RejectsANaNScale)
{
  // The clamping setter lets NaN through; the glyphs would have been NaN points.
  auto image = frameImage(3, [](const Eigen::Vector3d&) { return Eigen::Matrix3d::Identity(); });
  vtkNew<vtkMFFrameGlyphs> glyphs;
  glyphs->SetInputData(image);
  glyphs->SetScaleFactor(std::nan(""));
  mftest::expectFailure(glyphs, "ScaleFactor must be a finite number in [1e-6, 100], got nan");
}

TEST(FrameStreamlines, RejectsANaNStep)
{
  auto image = frameImage(3, [](const Eigen::Vector3d&) { return Eigen::Matrix3d::Identity(); });
  vtkNew<vtkMFFrameStreamlines> lines;
  lines->SetInputData(image);
  lines->SetStepLength(std::nan(""));
  mftest::expectFailure(lines, "StepLength must be a finite number in [1e-3, 10], got nan");
}

TEST(FrameGlyphs, SubExtentKeepsWorldPositions)
{
  // The same frames on points (2..6)^3 of the 9^3 image, as vtkExtractVOI would give them: the
  // glyphs must sit at the same world positions as the full image's glyphs there.
  const Eigen::Matrix3d F = rotationZ(0.4) * Eigen::Vector3d(1, 0.7, 0.5).asDiagonal();
  auto full = frameImage(9, [&](const Eigen::Vector3d&) { return F; });
  auto part = vtkSmartPointer<vtkImageData>::New();
  part->SetExtent(2, 6, 2, 6, 2, 6);
  part->SetOrigin(full->GetOrigin());
  part->SetSpacing(full->GetSpacing());
  vtkNew<vtkDoubleArray> frames;
  frames->SetName("Frame");
  frames->SetNumberOfComponents(9);
  frames->SetNumberOfTuples(part->GetNumberOfPoints());
  for (vtkIdType i = 0; i < part->GetNumberOfPoints(); ++i)
    for (int c = 0; c < 9; ++c)
      frames->SetComponent(i, c, F(c / 3, c % 3));
  part->GetPointData()->AddArray(frames);
  vtkNew<vtkMFFrameGlyphs> glyphs;
  glyphs->SetInputData(part);
  glyphs->SetStride(4);
  ASSERT_TRUE(mftest::update(glyphs).succeeded);
  vtkPolyData* out = glyphs->GetOutput();
  // Samples at local 0 and 4 per axis, i.e. image indices 2 and 6: 8 boxes.
  ASSERT_EQ(out->GetNumberOfCells(), 6 * 8);
  const double h = full->GetSpacing()[0];
  for (vtkIdType box = 0; box < 8; ++box) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int k = 0; k < 8; ++k) {
      Eigen::Vector3d x;
      out->GetPoint(8 * box + k, x.data());
      centre += x / 8.0;
    }
    const Eigen::Vector3d expected(
      -1 + h * (box & 1 ? 6 : 2), -1 + h * (box & 2 ? 6 : 2), -1 + h * (box & 4 ? 6 : 2));
    EXPECT_LT((centre - expected).norm(), 1e-14) << "box " << box;
  }
}

TEST(FrameGlyphs, RejectsAMaskOfTheWrongSize)
{
  auto image = frameImage(3, [](const Eigen::Vector3d&) { return Eigen::Matrix3d::Identity(); });
  image->GetPointData()->GetArray("Mask")->SetNumberOfTuples(5);
  vtkNew<vtkMFFrameGlyphs> glyphs;
  glyphs->SetInputData(image);
  mftest::expectFailure(glyphs, "array 'Mask' has 5 tuples; the frame array has 27");
}

TEST(FrameGlyphs, RejectsANonPositiveSpacing)
{
  auto image = frameImage(3, [](const Eigen::Vector3d&) { return Eigen::Matrix3d::Identity(); });
  image->SetSpacing(1, 0, 1);
  vtkNew<vtkMFFrameGlyphs> glyphs;
  glyphs->SetInputData(image);
  mftest::expectFailure(glyphs, "must be positive and finite");
  image->SetSpacing(1, 1, -1);
  vtkNew<vtkMFFrameStreamlines> lines;
  lines->SetInputData(image);
  mftest::expectFailure(lines, "must be positive and finite");
}

TEST(FrameStreamlines, ConstantFieldGivesStraightLinesDespiteRelabelling)
{
  // The same frame everywhere, but every other voxel stores it with permuted, negated columns
  // (an octahedral relabelling): the streamline must not notice.
  const Eigen::Matrix3d R = rotationZ(0.3);
  Eigen::Matrix3d G;
  G << 0, 0, 1, -1, 0, 0, 0, -1, 0; // a chiral octahedral element
  auto image = frameImage(17, [&](const Eigen::Vector3d& x) {
    const int parity = static_cast<int>(std::lround((x.x() + x.y() + x.z() + 3) * 8)) % 2;
    return Eigen::Matrix3d(parity ? R * G : R);
  });
  vtkNew<vtkPolyData> seeds;
  vtkNew<vtkPoints> seedPoints;
  seedPoints->InsertNextPoint(0.0, 0.0, 0.0);
  seeds->SetPoints(seedPoints);
  vtkNew<vtkMFFrameStreamlines> lines;
  lines->SetInputData(image);
  lines->SetInputData(1, seeds);
  lines->SetDirection(0);
  ASSERT_TRUE(mftest::update(lines).succeeded);
  vtkPolyData* out = lines->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), 1);
  const Eigen::Vector3d axis = R.col(0);
  double maxOffLine = 0.0, maxAlong = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i) {
    Eigen::Vector3d x;
    out->GetPoint(i, x.data());
    maxOffLine = std::max(maxOffLine, (x - x.dot(axis) * axis).norm());
    maxAlong = std::max(maxAlong, std::abs(x.dot(axis)));
  }
  EXPECT_LT(maxOffLine, 1e-12);
  // The line runs to the image boundary (|x| <= 1 on the x axis of slope 0.3 rad: x = 1).
  EXPECT_GT(maxAlong, 1.0 / std::cos(0.3) - 0.2);
}

TEST(FrameStreamlines, CircularFieldGivesCircles)
{
  // Frame vector 0 radial, vector 1 tangential: a tangential streamline is a circle.
  auto image =
    frameImage(41, [](const Eigen::Vector3d& x) { return rotationZ(std::atan2(x.y(), x.x())); });
  vtkNew<vtkPolyData> seeds;
  vtkNew<vtkPoints> seedPoints;
  seedPoints->InsertNextPoint(0.6, 0.0, 0.0);
  seeds->SetPoints(seedPoints);
  vtkNew<vtkMFFrameStreamlines> lines;
  lines->SetInputData(image);
  lines->SetInputData(1, seeds);
  lines->SetDirection(1);
  lines->SetMaximumNumberOfSteps(150);
  ASSERT_TRUE(mftest::update(lines).succeeded);
  vtkPolyData* out = lines->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), 1);
  ASSERT_GT(out->GetNumberOfPoints(), 200);
  double polylineLength = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i) {
    double x[3];
    out->GetPoint(i, x);
    EXPECT_NEAR(std::hypot(x[0], x[1]), 0.6, 0.01) << "point " << i;
    EXPECT_NEAR(x[2], 0.0, 1e-12);
    if (i > 0) {
      double y[3];
      out->GetPoint(i - 1, y);
      polylineLength += std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
    }
  }
  // Cell data: the seed's index and the arc length (every step is StepLength * spacing long).
  vtkDataArray* seedId = out->GetCellData()->GetArray("SeedId");
  vtkDataArray* length = out->GetCellData()->GetArray("Length");
  ASSERT_TRUE(seedId && length);
  EXPECT_EQ(seedId->GetComponent(0, 0), 0.0);
  EXPECT_NEAR(length->GetComponent(0, 0), polylineLength, 1e-12 * polylineLength);
  EXPECT_NEAR(length->GetComponent(0, 0), 0.25 * 0.05 * (out->GetNumberOfPoints() - 1), 1e-12);
}
