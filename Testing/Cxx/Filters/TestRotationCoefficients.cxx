// Tests of vtkMFRotationCoefficients and of the `transport` / `coefficients` subcommands: closed
// forms of the thesis's layered metric, flat-metric transports, non-convex domains, independence
// of the cell order, threads, abort, and bad input.
#include "mfFilterTesting.h"
#include "mfLatticeGrid.h"
#include "mfTestMeshes.h"

#include "mfPiecewiseConstant.h"

#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kK = 10.0;
double layerH(double z)
{
  return z <= 1.0 / 3 ? 1.0 : z >= 2.0 / 3 ? kK : 3 * z * (kK - 1) - kK + 2;
}
double layerDH(double z)
{
  return z <= 1.0 / 3 || z >= 2.0 / 3 ? 0.0 : 3 * (kK - 1);
}

vtkSmartPointer<vtkUnstructuredGrid> withLayers2D(vtkUnstructuredGrid* mesh)
{
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputData(mesh);
  metric->SetSourceToPreset();
  metric->SetPreset(vtkMFMetricField::PRESET_LAYERS_2D);
  metric->SetK(kK);
  EXPECT_TRUE(mftest::update(metric).succeeded);
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(metric->GetOutput());
  return out;
}

/// Sets `MetricSqrt` from a function of the point coordinates.
void setMetric(vtkUnstructuredGrid* mesh, const std::function<Matrix3d(const Vector3d&)>& A)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName("MetricSqrt");
  array->SetNumberOfComponents(9);
  array->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i) {
    Vector3d x;
    mesh->GetPoint(i, x.data());
    const Matrix3d a = A(x);
    double row[9];
    for (int k = 0; k < 9; ++k)
      row[k] = a(k / 3, k % 3);
    array->SetTypedTuple(i, row);
  }
  mesh->GetPointData()->AddArray(array);
}

Matrix3d rotationAt(vtkImageData* image, const char* name, vtkIdType v)
{
  double q[4];
  image->GetPointData()->GetArray(name)->GetTuple(v, q);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
}

const char* const kNames[3] = {"RotationXPlus", "RotationYPlus", "RotationZPlus"};

/// The 6-tets-per-cube lattice of [0, 1]^3 minus the cells whose cube (i, j, k) satisfies
/// `removed`: a non-convex domain with exact lattice coordinates.
vtkSmartPointer<vtkUnstructuredGrid> latticeWithout(
  int n,
  const std::function<bool(int, int, int)>& removed)
{
  auto full = mftest::latticeGrid(n);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(full->GetPoints());
  vtkNew<vtkCellArray> cells;
  for (vtkIdType c = 0; c < full->GetNumberOfCells(); ++c) {
    const vtkIdType cube = c / 6;
    const int i = static_cast<int>(cube % n), j = static_cast<int>((cube / n) % n),
              k = static_cast<int>(cube / (n * n));
    if (removed(i, j, k))
      continue;
    vtkIdType npts;
    const vtkIdType* pts;
    full->GetCellPoints(c, npts, pts);
    cells->InsertNextCell(npts, pts);
  }
  grid->SetCells(VTK_TETRA, cells);
  return grid;
}

/// The same mesh with its cells in a random order.
vtkSmartPointer<vtkUnstructuredGrid> shuffledCells(vtkUnstructuredGrid* mesh, unsigned seed)
{
  std::vector<vtkIdType> order(static_cast<std::size_t>(mesh->GetNumberOfCells()));
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = static_cast<vtkIdType>(i);
  std::mt19937 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  vtkNew<vtkCellArray> cells;
  for (vtkIdType c : order) {
    vtkIdType npts;
    const vtkIdType* pts;
    mesh->GetCellPoints(c, npts, pts);
    cells->InsertNextCell(npts, pts);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(mesh->GetPoints());
  grid->GetPointData()->ShallowCopy(mesh->GetPointData());
  grid->SetCells(VTK_TETRA, cells);
  return grid;
}

TEST(RotationCoefficients, Layers2DOnAlignedLatticeIsExact)
{
  // Lattice n = 6 has vertex planes at z = 1/3 and 2/3, so the piecewise-linear metric equals
  // diag(h, 1, h) exactly, every tet's curl is exact and the thesis W = solve(A(x), curl) is the
  // analytic W: transports along x rotate about +y by -(h'/h) dx, along y and z they are the
  // identity (MATH.md sections 2, 3). Depth 2: 8 voxels per axis, centres at (2i + 1) / 16.
  auto mesh = withLayers2D(mftest::latticeGrid(6));
  vtkNew<vtkMFRotationCoefficients> filter;
  filter->SetInputData(mesh);
  filter->SetDepth(2);
  filter->SetEpsilon(1e-10);
  filter->SetSchemeToThesis(); // the exactness argument above is the thesis scheme's
  const auto r = mftest::update(filter);
  ASSERT_TRUE(r.succeeded) << r.all();
  vtkImageData* image = filter->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 8);
  ASSERT_EQ(dims[1], 8);
  ASSERT_EQ(dims[2], 8);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(origin[a], 1.0 / 16);
    EXPECT_DOUBLE_EQ(spacing[a], 1.0 / 8);
  }
  vtkPointData* pd = image->GetPointData();
  vtkDataArray* mask = pd->GetArray("Mask");
  vtkDataArray* valid = pd->GetArray("PairValid");
  vtkDataArray* metric = pd->GetArray("MetricSqrt");
  ASSERT_TRUE(mask && valid && metric);
  ASSERT_EQ(valid->GetNumberOfComponents(), 3);
  for (int a = 0; a < 3; ++a)
    ASSERT_EQ(pd->GetArray(kNames[a])->GetNumberOfComponents(), 4);

  int rotatedPairs = 0;
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v) {
    Vector3d x;
    image->GetPoint(v, x.data());
    const int c[3] = {
      static_cast<int>(v % 8), static_cast<int>((v / 8) % 8), static_cast<int>(v / 64)};
    EXPECT_EQ(mask->GetTuple1(v), 1.0);
    double a9[9];
    metric->GetTuple(v, a9);
    EXPECT_NEAR(a9[0], layerH(x.z()), 1e-13);
    EXPECT_NEAR(a9[4], 1.0, 1e-13);
    EXPECT_NEAR(a9[8], layerH(x.z()), 1e-13);
    EXPECT_NEAR(std::abs(a9[1]) + std::abs(a9[2]) + std::abs(a9[5]), 0.0, 1e-13);
    for (int a = 0; a < 3; ++a) {
      const bool hasNeighbour = c[a] + 1 < 8;
      EXPECT_EQ(valid->GetComponent(v, a), hasNeighbour ? 1.0 : 0.0);
      const Matrix3d R = rotationAt(image, kNames[a], v);
      Matrix3d expected = Matrix3d::Identity();
      if (a == 0 && hasNeighbour) {
        const double angle = -layerDH(x.z()) / layerH(x.z()) * spacing[0];
        expected = Eigen::AngleAxisd(angle, Vector3d::UnitY()).toRotationMatrix();
        rotatedPairs += angle != 0.0 ? 1 : 0;
      }
      EXPECT_LT((R - expected).norm(), 1e-12) << "voxel " << v << " axis " << a;
    }
  }
  EXPECT_EQ(rotatedPairs, 7 * 8 * 2); // the two voxel layers z = 7/16, 9/16 of the middle third

  vtkFieldData* fd = image->GetFieldData();
  EXPECT_EQ(fd->GetArray("Depth")->GetTuple1(0), 2.0);
  EXPECT_EQ(fd->GetArray("Epsilon")->GetTuple1(0), 1e-10);
  EXPECT_EQ(fd->GetArray("InvalidPairs")->GetTuple1(0), 0.0);
  EXPECT_EQ(fd->GetArray("SubdivisionCapHits")->GetTuple1(0), 0.0);
  auto* scheme = vtkStringArray::SafeDownCast(fd->GetAbstractArray("ConnectionScheme"));
  ASSERT_TRUE(scheme);
  EXPECT_EQ(scheme->GetValue(0), "thesis");
  double vb[6];
  for (int k = 0; k < 6; ++k)
    vb[k] = fd->GetArray("VoxelBounds")->GetTuple1(k);
  EXPECT_EQ(vb[0], 0.0);
  EXPECT_EQ(vb[1], 1.0);
  EXPECT_EQ(vb[5], 1.0);
}

TEST(RotationCoefficients, EverySchemeRotatesAboutYOnlyForLayers2D)
{
  // On the aligned lattice all three schemes keep W's only entry W[0][1] (the per-tet curls and
  // the vertex averages all have that single entry), so every coefficient is a rotation about y.
  // On a TetGen mesh the interpolated metric no longer has the layer structure, and the axis is
  // only approximately y: a few per cent off, falling with the tet size.
  for (int scheme : {vtkMFRotationCoefficients::THESIS,
                     vtkMFRotationCoefficients::RECOVERED,
                     vtkMFRotationCoefficients::CENTROID}) {
    vtkNew<vtkMFRotationCoefficients> filter;
    filter->SetInputData(withLayers2D(mftest::latticeGrid(6)));
    filter->SetDepth(1);
    filter->SetScheme(scheme);
    ASSERT_TRUE(mftest::update(filter).succeeded);
    vtkImageData* image = filter->GetOutput();
    for (int a = 0; a < 3; ++a) {
      vtkDataArray* q = image->GetPointData()->GetArray(kNames[a]);
      for (vtkIdType v = 0; v < q->GetNumberOfTuples(); ++v) {
        EXPECT_NEAR(q->GetComponent(v, 0) * q->GetComponent(v, 0) +
                      q->GetComponent(v, 2) * q->GetComponent(v, 2),
                    1.0,
                    1e-14);
        EXPECT_LT(std::abs(q->GetComponent(v, 1)) + std::abs(q->GetComponent(v, 3)), 1e-14);
        if (a != 0) { // along y and z: the identity for every scheme
          EXPECT_LT(std::abs(q->GetComponent(v, 2)), 1e-14);
        }
      }
    }
  }
}

TEST(RotationCoefficients, NonConvexDomainMasksVoxelsAndInvalidatesPairs)
{
  // The unit cube minus the slot 0.45 < x < 0.55, z > 0.5 (lattice n = 20: cubes i = 9, 10 with
  // k >= 10). Depth 2: voxel centres x = 7/16 and 9/16 lie on either side of the slot, so the +x
  // pair between them is invalid above z = 0.5 (the segment crosses the void) although both
  // centres are inside; no voxel centre falls into the slot itself. With depth 3 (centres at
  // odd / 32) the centres 15/32 and 17/32 are in the slot: Mask 0 there.
  auto mesh = withLayers2D(
    latticeWithout(20, [](int i, int, int k) { return (i == 9 || i == 10) && k >= 10; }));
  vtkNew<vtkMFRotationCoefficients> filter;
  filter->SetInputData(mesh);
  filter->SetDepth(2);
  ASSERT_TRUE(mftest::update(filter).succeeded);
  vtkImageData* image = filter->GetOutput();
  vtkDataArray* mask = image->GetPointData()->GetArray("Mask");
  vtkDataArray* valid = image->GetPointData()->GetArray("PairValid");
  int invalidAcrossSlot = 0;
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v) {
    const int i = static_cast<int>(v % 8), k = static_cast<int>(v / 64);
    EXPECT_EQ(mask->GetTuple1(v), 1.0);
    const bool crossesSlot = i == 3 && k >= 4;
    EXPECT_EQ(valid->GetComponent(v, 0), i < 7 && !crossesSlot ? 1.0 : 0.0) << "voxel " << v;
    invalidAcrossSlot += crossesSlot && valid->GetComponent(v, 0) == 0.0 ? 1 : 0;
    if (crossesSlot) { // an invalid pair stores the identity
      EXPECT_EQ(image->GetPointData()->GetArray("RotationXPlus")->GetComponent(v, 0), 1.0);
    }
    EXPECT_EQ(valid->GetComponent(v, 1), (v / 8) % 8 < 7 ? 1.0 : 0.0);
    EXPECT_EQ(valid->GetComponent(v, 2), k < 7 ? 1.0 : 0.0);
  }
  EXPECT_EQ(invalidAcrossSlot, 8 * 4);
  EXPECT_EQ(image->GetFieldData()->GetArray("InvalidPairs")->GetTuple1(0), 8 * 4);

  filter->SetDepth(3);
  ASSERT_TRUE(mftest::update(filter).succeeded);
  image = filter->GetOutput();
  mask = image->GetPointData()->GetArray("Mask");
  valid = image->GetPointData()->GetArray("PairValid");
  vtkDataArray* metric = image->GetPointData()->GetArray("MetricSqrt");
  int outside = 0;
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v) {
    const int i = static_cast<int>(v % 16), k = static_cast<int>(v / 256);
    const bool inSlot = (i == 7 || i == 8) && k >= 8;
    EXPECT_EQ(mask->GetTuple1(v), inSlot ? 0.0 : 1.0) << "voxel " << v;
    if (inSlot) {
      ++outside;
      EXPECT_EQ(metric->GetComponent(v, 0), 0.0);
      for (int a = 0; a < 3; ++a)
        EXPECT_EQ(valid->GetComponent(v, a), 0.0);
    }
  }
  EXPECT_EQ(outside, 2 * 16 * 8);
}

TEST(RotationCoefficients, ResultDoesNotDependOnCellOrder)
{
  // Lattice n = 8 with 4 voxels per axis: the voxel centres (2i + 1) / 8 are lattice points, so
  // every neighbour segment runs along lattice edges, shared by up to 6 tets (the tie rule of
  // MATH.md section 3). The radial metric makes the tets' W differ, so the rule matters. The
  // result must be bit-identical after shuffling the cells; with half the cells written
  // negatively oriented (the kernel normalises by swapping two vertices, so barycentric
  // coordinates are computed in another vertex order) it agrees to round-off.
  auto make = [](vtkUnstructuredGrid* grid, int scheme) {
    vtkNew<vtkMFMetricField> metric;
    metric->SetInputData(grid);
    metric->SetPreset(vtkMFMetricField::PRESET_RADIAL);
    vtkNew<vtkMFRotationCoefficients> filter;
    filter->SetInputConnection(metric->GetOutputPort());
    filter->SetDimensions(4, 4, 4);
    filter->SetScheme(scheme);
    EXPECT_TRUE(mftest::update(filter).succeeded);
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(filter->GetOutput());
    return image;
  };
  // The recovered scheme sums the curls around each vertex in cell order, so its W (and the
  // result) can change in the last bits when the cells are shuffled: compared to round-off.
  for (int scheme : {vtkMFRotationCoefficients::THESIS,
                     vtkMFRotationCoefficients::CONSTANT_METRIC,
                     vtkMFRotationCoefficients::RECOVERED}) {
    const bool bitwise = scheme != vtkMFRotationCoefficients::RECOVERED;
    auto base = mftest::latticeGrid(8);
    auto reference = make(base, scheme);
    auto shuffled = make(shuffledCells(base, 5), scheme);
    auto flipped = make(mftest::latticeGrid(8, true), scheme);
    double maxRotation = 0.0;
    for (int a = 0; a < 3; ++a) {
      vtkDataArray* r = reference->GetPointData()->GetArray(kNames[a]);
      vtkDataArray* s = shuffled->GetPointData()->GetArray(kNames[a]);
      vtkDataArray* f = flipped->GetPointData()->GetArray(kNames[a]);
      for (vtkIdType v = 0; v < r->GetNumberOfTuples(); ++v)
        for (int c = 0; c < 4; ++c) {
          if (bitwise)
            EXPECT_EQ(r->GetComponent(v, c), s->GetComponent(v, c));
          else
            EXPECT_NEAR(r->GetComponent(v, c), s->GetComponent(v, c), 1e-14);
          EXPECT_NEAR(r->GetComponent(v, c), f->GetComponent(v, c), 1e-14);
        }
      for (vtkIdType v = 0; v < r->GetNumberOfTuples(); ++v)
        maxRotation = std::max(maxRotation,
                               std::abs(r->GetComponent(v, 1)) + std::abs(r->GetComponent(v, 2)) +
                                 std::abs(r->GetComponent(v, 3)));
    }
    EXPECT_GT(maxRotation, 0.05); // the radial metric does rotate frames: a non-trivial check
  }
}

// ---- flat metric: R_qp = Q(p)^T Q(q) ------------------------------------------------------------

/// phi = (x + 0.3 sin 2y, y + 0.2 z^2 + 0.1 x, z + 0.25 x y + 0.2 sin x): J, S = sqrt(J^T J),
/// Q = J S^-1.
void polar(const Vector3d& p, Matrix3d& S, Matrix3d& Q)
{
  const double x = p.x(), y = p.y(), z = p.z();
  Matrix3d J;
  J << 1.0, 0.6 * std::cos(2 * y), 0.0, 0.1, 1.0, 0.4 * z, 0.25 * y + 0.2 * std::cos(x), 0.25 * x,
    1.0;
  const Eigen::SelfAdjointEigenSolver<Matrix3d> es(J.transpose() * J);
  const Vector3d s = es.eigenvalues().cwiseSqrt();
  S = es.eigenvectors() * s.asDiagonal() * es.eigenvectors().transpose();
  Q = J * es.eigenvectors() * s.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
}

double flatMetricMaxError(int latticeN, int scheme)
{
  auto mesh = mftest::latticeGrid(latticeN);
  setMetric(mesh, [](const Vector3d& x) {
    Matrix3d S, Q;
    polar(x, S, Q);
    return S;
  });
  vtkNew<vtkMFRotationCoefficients> filter;
  filter->SetInputData(mesh);
  filter->SetDepth(2);
  filter->SetEpsilon(1e-10);
  filter->SetScheme(scheme);
  EXPECT_TRUE(mftest::update(filter).succeeded);
  vtkImageData* image = filter->GetOutput();
  const vtkIdType stride[3] = {1, 8, 64};
  double worst = 0.0;
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v) {
    const int c[3] = {
      static_cast<int>(v % 8), static_cast<int>((v / 8) % 8), static_cast<int>(v / 64)};
    for (int a = 0; a < 3; ++a) {
      if (c[a] == 7)
        continue;
      Vector3d q, p;
      image->GetPoint(v, q.data());
      image->GetPoint(v + stride[a], p.data());
      Matrix3d Sq, Qq, Sp, Qp;
      polar(q, Sq, Qq);
      polar(p, Sp, Qp);
      worst = std::max(worst, (rotationAt(image, kNames[a], v) - Qp.transpose() * Qq).norm());
    }
  }
  return worst;
}

TEST(RotationCoefficients, FlatMetricMatchesPolarRotationAndConverges)
{
  // Voxel-neighbour segments are axis-aligned: the thesis scheme converges only at O(h) in the
  // mesh size there, the recovered scheme at O(h^2) (MATH.md section 3). Relative to the
  // segment length (1/8) the errors must be small and fall under refinement of the mesh
  // (lattice n = 5 -> 10 -> 20; n not a multiple of 8 keeps the segments off the lattice faces).
  for (int scheme : {vtkMFRotationCoefficients::THESIS, vtkMFRotationCoefficients::RECOVERED}) {
    const double e5 = flatMetricMaxError(5, scheme), e10 = flatMetricMaxError(10, scheme),
                 e20 = flatMetricMaxError(20, scheme);
    // measured max errors (n = 5, 10, 20): thesis 7.2e-3 3.4e-3 1.1e-3, recovered 1.1e-2 2.3e-3
    // 3.4e-4
    EXPECT_LT(e10, e5);
    const double order = std::log2(e10 / e20);
    EXPECT_GT(order, scheme == vtkMFRotationCoefficients::RECOVERED ? 1.6 : 0.8);
    EXPECT_LT(e20, 0.01 * (1.0 / 8));
  }
}

// ---- grid parameters --------------------------------------------------------------------------

TEST(RotationCoefficients, CustomBoundsAndDimensions)
{
  // A box larger than the mesh: voxels outside the domain are masked, their pairs invalid, their
  // metric zero; the geometry follows the requested bounds and counts.
  auto mesh = withLayers2D(mftest::latticeGrid(3));
  vtkNew<vtkMFRotationCoefficients> filter;
  filter->SetInputData(mesh);
  filter->SetDimensions(6, 3, 4);
  filter->UseCustomBoundsOn();
  filter->SetBounds(-0.5, 1.0, 0.0, 1.0, 0.0, 2.0);
  ASSERT_TRUE(mftest::update(filter).succeeded);
  vtkImageData* image = filter->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 6);
  EXPECT_EQ(dims[1], 3);
  EXPECT_EQ(dims[2], 4);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  EXPECT_DOUBLE_EQ(spacing[0], 0.25);
  EXPECT_DOUBLE_EQ(spacing[1], 1.0 / 3);
  EXPECT_DOUBLE_EQ(spacing[2], 0.5);
  EXPECT_DOUBLE_EQ(origin[0], -0.375);
  EXPECT_DOUBLE_EQ(origin[2], 0.25);
  EXPECT_EQ(image->GetFieldData()->GetArray("Depth")->GetTuple1(0), -1.0);
  vtkDataArray* mask = image->GetPointData()->GetArray("Mask");
  vtkDataArray* valid = image->GetPointData()->GetArray("PairValid");
  int inside = 0;
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v) {
    Vector3d x;
    image->GetPoint(v, x.data());
    const bool in = x.x() > 0 && x.z() < 1;
    EXPECT_EQ(mask->GetTuple1(v), in ? 1.0 : 0.0);
    inside += in ? 1 : 0;
    if (!in) {
      EXPECT_EQ(valid->GetComponent(v, 0) + valid->GetComponent(v, 1) + valid->GetComponent(v, 2),
                0);
    }
  }
  EXPECT_EQ(inside, 4 * 3 * 2);
}

TEST(RotationCoefficients, CubicVoxelsOverANonCubicBoxThroughAPipeline)
{
  // A 1 x 0.5 x 0.25 box at depth 5: 64 x 32 x 16 voxels of one size (not 64^3 stretched ones),
  // announced before RequestData (the extent depends on the mesh, which the metric filter
  // upstream has not produced yet), and again when the mesh changes.
  const double lo[3] = {0, 0, 0}, hi[3] = {1, 0.5, 0.25}, hi2[3] = {0.5, 1, 0.5};
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputData(mftest::latticeGrid(4, false, lo, hi));
  metric->SetSourceToPreset();
  metric->SetPreset(vtkMFMetricField::PRESET_CONSTANT);
  vtkNew<vtkMFRotationCoefficients> filter;
  filter->SetInputConnection(metric->GetOutputPort());
  filter->SetDepth(5);
  auto wholeExtent = [&]() {
    filter->UpdateInformation();
    int e[6];
    filter->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), e);
    return std::array<int, 3>{{e[1] + 1, e[3] + 1, e[5] + 1}};
  };
  auto grid = [&](bool cubic = true) {
    EXPECT_TRUE(mftest::update(filter).succeeded);
    std::array<int, 3> dims;
    filter->GetOutput()->GetDimensions(dims.data());
    double spacing[3];
    filter->GetOutput()->GetSpacing(spacing);
    EXPECT_EQ(spacing[0] == spacing[1] && spacing[0] == spacing[2], cubic);
    return dims;
  };
  EXPECT_EQ(wholeExtent(), (std::array<int, 3>{{64, 32, 16}}));
  EXPECT_EQ(grid(), (std::array<int, 3>{{64, 32, 16}}));
  EXPECT_EQ(filter->GetOutput()->GetSpacing()[0], 1.0 / 64);
  vtkFieldData* fd = filter->GetOutput()->GetFieldData();
  EXPECT_EQ(fd->GetArray("VoxelBounds")->GetTuple1(1), 1.0);
  EXPECT_EQ(fd->GetArray("VoxelBounds")->GetTuple1(3), 0.5);
  EXPECT_EQ(fd->GetArray("VoxelBounds")->GetTuple1(5), 0.25);
  EXPECT_EQ(fd->GetArray("Depth")->GetTuple1(0), 5.0);
  metric->SetInputData(mftest::latticeGrid(4, false, lo, hi2));
  EXPECT_EQ(wholeExtent(), (std::array<int, 3>{{32, 64, 32}}));
  EXPECT_EQ(grid(), (std::array<int, 3>{{32, 64, 32}}));
  // The grids of before on request; a voxel size instead of a depth.
  filter->StretchedVoxelsOn();
  EXPECT_EQ(grid(false), (std::array<int, 3>{{64, 64, 64}}));
  filter->StretchedVoxelsOff();
  filter->SetVoxelSize(0.125);
  EXPECT_EQ(grid(), (std::array<int, 3>{{4, 8, 4}}));
  EXPECT_EQ(filter->GetOutput()->GetFieldData()->GetArray("Depth")->GetTuple1(0), -1.0);
  filter->SetVoxelSize(-1);
  mftest::expectFailure(filter, "VoxelSize must be finite and > 0");
}

TEST(RotationCoefficients, UsesThreadsAndCanBeAborted)
{
  // ParaView's VTK starts with the sequential backend; the filter uses threads for its own loops
  // (vtkMFThreads.h) but leaves the application's backend alone, and the result does not depend
  // on the thread count, bit for bit.
  vtkSMPTools::SetBackend("Sequential");
  vtkNew<vtkMFRotationCoefficients> filter;
  filter->SetInputData(withLayers2D(mftest::latticeGrid(4)));
  filter->SetDepth(3);
  ASSERT_TRUE(mftest::update(filter).succeeded);
  EXPECT_STREQ(vtkSMPTools::GetBackend(), "Sequential");
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 16 * 16 * 16);
  {
    auto threaded = vtkSmartPointer<vtkImageData>::New();
    threaded->DeepCopy(filter->GetOutput());
    filter->UseAllCoresOff();
    filter->SetThreadNumber(1);
    ASSERT_TRUE(mftest::update(filter).succeeded);
    vtkPointData* one = filter->GetOutput()->GetPointData();
    for (const char* name : {"RotationXPlus", "RotationYPlus", "RotationZPlus", "MetricSqrt"}) {
      vtkDataArray* a = threaded->GetPointData()->GetArray(name);
      vtkDataArray* b = one->GetArray(name);
      ASSERT_TRUE(a && b && a->GetNumberOfTuples() == b->GetNumberOfTuples()) << name;
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
        for (int c = 0; c < a->GetNumberOfComponents(); ++c)
          ASSERT_EQ(a->GetComponent(i, c), b->GetComponent(i, c)) << name;
    }
    filter->UseAllCoresOn();
  }

  // Abort from a progress observer: the filter stops between batches and leaves an empty output.
  vtkNew<vtkCallbackCommand> abort;
  int calls = 0;
  abort->SetClientData(&calls);
  abort->SetCallback([](vtkObject* caller, unsigned long, void* data, void* progress) {
    ++*static_cast<int*>(data);
    if (*static_cast<double*>(progress) > 0.3)
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  });
  filter->SetDepth(4);
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  filter->Modified();
  filter->Update();
  EXPECT_GT(calls, 2);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(RotationCoefficients, EmptyArraySelectionMeansMetricSqrt)
{
  // ParaView's array list leaves the name empty when the input has not run yet (pvpython
  // `RotationCoefficients(Input=metric)` before metric.UpdatePipeline()): it failed with "missing
  // point array ''".
  vtkNew<vtkMFRotationCoefficients> filter;
  filter->SetInputData(withLayers2D(mftest::latticeGrid(2)));
  filter->SetDepth(1);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
  const auto r = mftest::update(filter);
  EXPECT_TRUE(r.succeeded) << r.all();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 64);
  // A name that is given but absent is still refused with that name.
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Nope");
  EXPECT_TRUE(mftest::update(filter).mentions("missing point array 'Nope'"));
}

// ---- bad input ----------------------------------------------------------------------------------

TEST(RotationCoefficients, PiecewiseConstantTakesACellMetricAndIsExactWhenItIsFlat)
{
  // A cell array MetricSqrt alone (no point array): the metric of a piecewise-affine map phi,
  // flat, so every transport is Q(p)^T Q(q) with the polar rotations of the tets that hold the
  // voxel centres (the kernel's findTet), and the output MetricSqrt is those tets' metric.
  const int n = 3;
  auto mesh = mftest::latticeGrid(n);
  const mf::TetMesh kernelMesh = mftest::kuhnCube(n); // the same points and cells
  auto phi = [](const Vector3d& p) {
    return Vector3d(p.x() + 0.3 * std::sin(2 * p.y()),
                    p.y() + 0.2 * p.z() * p.z() + 0.1 * p.x(),
                    p.z() + 0.25 * p.x() * p.y());
  };
  vtkNew<vtkDoubleArray> cells;
  cells->SetName("MetricSqrt");
  cells->SetNumberOfComponents(9);
  std::vector<Matrix3d> S, Q;
  for (const Matrix3d& J : mftest::piecewiseAffineJacobians(kernelMesh, phi)) {
    const Eigen::SelfAdjointEigenSolver<Matrix3d> es(J.transpose() * J);
    S.push_back(es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() *
                es.eigenvectors().transpose());
    Q.push_back(J * S.back().inverse());
    double row[9];
    for (int k = 0; k < 9; ++k)
      row[k] = S.back()(k / 3, k % 3);
    cells->InsertNextTypedTuple(row);
  }
  mesh->GetCellData()->AddArray(cells);
  vtkNew<vtkMFRotationCoefficients> filter;
  filter->SetInputData(mesh);
  filter->SetDepth(1);
  filter->SetSchemeToPiecewiseConstant();
  ASSERT_TRUE(mftest::update(filter).succeeded);
  vtkImageData* image = filter->GetOutput();
  EXPECT_EQ(std::string(vtkStringArray::SafeDownCast(
                          image->GetFieldData()->GetAbstractArray("ConnectionScheme"))
                          ->GetValue(0)),
            "piecewise-constant");
  double worst = 0.0, worstA = 0.0, largest = 0.0;
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v) {
    Vector3d q;
    image->GetPoint(v, q.data());
    const int tq = kernelMesh.findTet(q);
    double a[9];
    image->GetPointData()->GetArray("MetricSqrt")->GetTuple(v, a);
    for (int k = 0; k < 9; ++k)
      worstA = std::max(worstA, std::abs(a[k] - S[tq](k / 3, k % 3)));
    const int* dims = image->GetDimensions();
    int ijk[3] = {static_cast<int>(v % dims[0]),
                  static_cast<int>((v / dims[0]) % dims[1]),
                  static_cast<int>(v / (dims[0] * dims[1]))};
    for (int axis = 0; axis < 3; ++axis) {
      int next[3] = {ijk[0], ijk[1], ijk[2]};
      if (++next[axis] == dims[axis])
        continue;
      Vector3d p;
      image->GetPoint(image->ComputePointId(next), p.data());
      const Matrix3d exact = Q[kernelMesh.findTet(p)].transpose() * Q[tq];
      worst = std::max(worst, (rotationAt(image, kNames[axis], v) - exact).norm());
      largest = std::max(largest, (exact - Matrix3d::Identity()).norm());
    }
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worstA, 1e-14);
  EXPECT_GT(largest, 0.05); // not trivially the identity
  // The other schemes interpolate point values: a cell array alone is not enough.
  filter->SetSchemeToRecovered();
  const auto r = mftest::update(filter);
  EXPECT_FALSE(r.succeeded);
  EXPECT_TRUE(r.mentions("missing point array 'MetricSqrt'")) << r.all();
}

TEST(RotationCoefficients, PiecewiseConstantCellMetricFromEdgeLengths)
{
  // CellMetric EDGE_LENGTHS: every voxel reports the edge-length metric of the tet that holds it
  // (for a constant point metric: that constant, and the transports are the identity), and the
  // field data says which rule made the per-tet metric.
  const int n = 3;
  auto mesh = mftest::latticeGrid(n);
  const mf::TetMesh kernelMesh = mftest::kuhnCube(n); // the same points and cells
  Matrix3d c;
  c << 2.0, 0.4, -0.1, 0.4, 1.2, 0.3, -0.1, 0.3, 0.8;
  auto A = [&](const Vector3d& x) {
    return Matrix3d(c * (1 + 0.8 * x.x() * x.y()) + Matrix3d::Identity() * x.z());
  };
  setMetric(mesh, A);
  std::vector<Matrix3d> vertexA;
  for (const Vector3d& x : kernelMesh.points)
    vertexA.push_back(A(x));
  int fallbacks = -1; // this metric varies fast enough for one coarse tet to keep the mean
  const std::vector<Matrix3d> edge = mf::tetEdgeLengthMetricSqrt(kernelMesh, vertexA, &fallbacks);
  const std::vector<Matrix3d> mean = mf::tetMeanMetricSqrt(kernelMesh, vertexA);
  vtkNew<vtkMFRotationCoefficients> filter;
  filter->SetInputData(mesh);
  filter->SetDepth(1);
  filter->SetSchemeToPiecewiseConstant();
  filter->SetCellMetricToEdgeLengths();
  ASSERT_TRUE(mftest::update(filter).succeeded);
  vtkImageData* image = filter->GetOutput();
  vtkFieldData* fd = image->GetFieldData();
  EXPECT_EQ(
    std::string(vtkStringArray::SafeDownCast(fd->GetAbstractArray("CellMetric"))->GetValue(0)),
    "edge-lengths");
  EXPECT_EQ(fallbacks, 1);
  EXPECT_EQ(fd->GetArray("CellMetricFallbacks")->GetTuple1(0), fallbacks);
  double worst = 0.0, apart = 0.0;
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v) {
    Vector3d q;
    image->GetPoint(v, q.data());
    const int t = kernelMesh.findTet(q);
    double a[9];
    image->GetPointData()->GetArray("MetricSqrt")->GetTuple(v, a);
    for (int k = 0; k < 9; ++k) {
      worst = std::max(worst, std::abs(a[k] - edge[t](k / 3, k % 3)));
      apart = std::max(apart, std::abs(a[k] - mean[t](k / 3, k % 3)));
    }
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_GT(apart, 1e-3); // the mean would be another metric

  setMetric(mesh, [&](const Vector3d&) { return c; });
  ASSERT_TRUE(mftest::update(filter).succeeded);
  double worstA = 0.0, worstR = 0.0;
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v) {
    double a[9];
    image->GetPointData()->GetArray("MetricSqrt")->GetTuple(v, a);
    for (int k = 0; k < 9; ++k)
      worstA = std::max(worstA, std::abs(a[k] - c(k / 3, k % 3)));
    for (const char* name : kNames)
      worstR = std::max(worstR, (rotationAt(image, name, v) - Matrix3d::Identity()).norm());
  }
  EXPECT_LT(worstA, 1e-12);
  EXPECT_LT(worstR, 1e-12);
  EXPECT_EQ(image->GetFieldData()->GetArray("CellMetricFallbacks")->GetTuple1(0), 0.0);

  // Bad input: a value that is no rule, and the rule together with a given cell metric.
  filter->SetCellMetric(2);
  mftest::expectFailure(filter, "CellMetric 2 is not one of 0 (mean) and 1 (edge lengths)");
  filter->SetCellMetricToEdgeLengths();
  vtkNew<vtkDoubleArray> cells;
  cells->SetName("MetricSqrt");
  cells->SetNumberOfComponents(9);
  for (vtkIdType t = 0; t < mesh->GetNumberOfCells(); ++t) {
    const double row[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    cells->InsertNextTypedTuple(row);
  }
  mesh->GetCellData()->AddArray(cells);
  mftest::expectFailure(filter, "the cell metric rule 'edge-lengths' cannot apply");
  EXPECT_EQ(image->GetNumberOfPoints(), 0);
  filter->SetCellMetricToMean(); // the cell array is the metric
  ASSERT_TRUE(mftest::update(filter).succeeded);
  EXPECT_EQ(
    std::string(vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("CellMetric"))
                  ->GetValue(0)),
    "cell-array");
}

TEST(RotationCoefficients, BadInputIsRefusedWithAClearMessage)
{
  auto good = withLayers2D(mftest::latticeGrid(2));
  auto expectError = [](vtkUnstructuredGrid* input,
                        const std::function<void(vtkMFRotationCoefficients*)>& setup,
                        const std::string& fragment) {
    vtkNew<vtkMFRotationCoefficients> filter;
    filter->SetInputData(input);
    filter->SetDepth(1);
    setup(filter);
    const auto r = mftest::update(filter);
    EXPECT_FALSE(r.succeeded) << fragment;
    EXPECT_TRUE(r.mentions(fragment)) << "expected '" << fragment << "' in:\n" << r.all();
  };
  auto none = [](vtkMFRotationCoefficients*) {};
  // missing metric
  expectError(mftest::latticeGrid(2), none, "missing point array 'MetricSqrt'");
  // NaN metric
  {
    auto m = vtkSmartPointer<vtkUnstructuredGrid>::New();
    m->DeepCopy(good);
    m->GetPointData()->GetArray("MetricSqrt")->SetComponent(5, 4, std::nan(""));
    expectError(m, none, "point 5: MetricSqrt has a non-finite entry");
  }
  // non-SPD metric
  {
    auto m = vtkSmartPointer<vtkUnstructuredGrid>::New();
    m->DeepCopy(good);
    m->GetPointData()->GetArray("MetricSqrt")->SetComponent(7, 0, -2.0);
    expectError(m, none, "point 7");
  }
  // wrong component count
  {
    auto m = vtkSmartPointer<vtkUnstructuredGrid>::New();
    m->DeepCopy(good);
    vtkNew<vtkDoubleArray> six;
    six->SetName("MetricSqrt");
    six->SetNumberOfComponents(6);
    six->SetNumberOfTuples(m->GetNumberOfPoints());
    six->Fill(1.0);
    m->GetPointData()->AddArray(six);
    expectError(m, none, "components");
  }
  // absurd grids: refused before allocating
  expectError(
    good, [](vtkMFRotationCoefficients* f) { f->SetDepth(11); }, "Depth 11 is outside");
  expectError(
    good, [](vtkMFRotationCoefficients* f) { f->SetDepth(-1); }, "Depth -1 is outside");
  expectError(
    good,
    [](vtkMFRotationCoefficients* f) { f->SetDimensions(100000, 100000, 100000); },
    "refusing before allocating");
  expectError(
    good,
    [](vtkMFRotationCoefficients* f) { f->SetDimensions(4, 0, 4); },
    "Dimensions must be all > 0");
  expectError(
    good, [](vtkMFRotationCoefficients* f) { f->SetEpsilon(0.0); }, "Epsilon");
  expectError(
    good, [](vtkMFRotationCoefficients* f) { f->SetEpsilon(std::nan("")); }, "Epsilon");
  expectError(
    good,
    [](vtkMFRotationCoefficients* f) {
      f->UseCustomBoundsOn();
      f->SetBounds(0, 1, 1, 1, 0, 1);
    },
    "axis 1 has [1, 1]");
  // non-tet cells
  {
    vtkNew<vtkUnstructuredGrid> m;
    m->SetPoints(good->GetPoints());
    m->GetPointData()->ShallowCopy(good->GetPointData());
    vtkIdType tri[3] = {0, 1, 2};
    m->InsertNextCell(VTK_TRIANGLE, 3, tri);
    expectError(m, none, "cell 0");
  }
}

// ---- command line -------------------------------------------------------------------------------

/// Files of the CLI tests live in a per-process directory (ctest runs cases in parallel).
std::string tempPath(const std::string& name)
{
  return mftest::workDir("mf-rotation-coefficients") + "/" + name; // creates it if needed
}
void removeTempFiles()
{
  std::filesystem::remove_all(mftest::workDir("mf-rotation-coefficients"));
}

TEST(RotationCoefficients, TransportCommandWritesClosedFormRotations)
{
  const std::string meshPath = tempPath("mesh.vtu"), segPath = tempPath("segs.txt"),
                    outPath = tempPath("rots.txt");
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(withLayers2D(mftest::latticeGrid(6)));
  writer->SetFileName(meshPath.c_str());
  writer->SetDataModeToBinary();
  ASSERT_EQ(writer->Write(), 1);
  {
    std::ofstream segs(segPath);
    segs << "# along x in the middle layer, along y, along z, leaving the domain\n"
         << "0.1 0.3 0.5 0.85 0.3 0.5\n"
         << "0.5 0.1 0.4 0.5 0.9 0.4\n\n"
         << "0.4 0.4 0.05 0.4 0.4 0.95\n"
         << "0.5 0.5 0.5 1.5 0.5 0.5\n";
  }
  const mftest::CliResult r = mftest::runCli("transport " + meshPath + " --segments " + segPath +
                                             " --eps 1e-10 --scheme thesis -o " + outPath);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 segments, 1 leaving the domain"), std::string::npos) << r.output;
  std::ifstream in(outPath);
  std::vector<Matrix3d> rows;
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line))
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  for (int s = 0; s < 3; ++s) {
    std::istringstream f(lines[s]);
    Matrix3d R;
    for (int k = 0; k < 9; ++k)
      ASSERT_TRUE(f >> R(k / 3, k % 3)) << lines[s];
    rows.push_back(R);
  }
  const double angle = -layerDH(0.5) / layerH(0.5) * 0.75;
  EXPECT_LT((rows[0] - Eigen::AngleAxisd(angle, Vector3d::UnitY()).toRotationMatrix()).norm(),
            1e-12);
  EXPECT_LT((rows[1] - Matrix3d::Identity()).norm(), 1e-13);
  EXPECT_LT((rows[2] - Matrix3d::Identity()).norm(), 1e-13);
  EXPECT_EQ(lines[3], "nan nan nan nan nan nan nan nan nan");

  // bad input: missing metric array, malformed segment line
  vtkNew<vtkXMLUnstructuredGridWriter> bare;
  bare->SetInputData(mftest::latticeGrid(2));
  const std::string barePath = tempPath("bare.vtu");
  bare->SetFileName(barePath.c_str());
  bare->SetDataModeToBinary();
  ASSERT_EQ(bare->Write(), 1);
  const mftest::CliResult missing =
    mftest::runCli("transport " + barePath + " --segments " + segPath + " -o " + outPath);
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.output.find("no point array 'MetricSqrt'"), std::string::npos)
    << missing.output;
  {
    std::ofstream segs(segPath);
    segs << "0 0 0 1 1\n";
  }
  const mftest::CliResult malformed =
    mftest::runCli("transport " + meshPath + " --segments " + segPath + " -o " + outPath);
  EXPECT_EQ(malformed.code, 1);
  EXPECT_NE(malformed.output.find(":1: expected 6 numbers"), std::string::npos) << malformed.output;
  removeTempFiles();
}

TEST(RotationCoefficients, CoefficientsCommandWritesTheImage)
{
  const std::string meshPath = tempPath("cmesh.vtu"), outPath = tempPath("coeffs.vti");
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(withLayers2D(mftest::latticeGrid(6)));
  writer->SetFileName(meshPath.c_str());
  writer->SetDataModeToBinary();
  ASSERT_EQ(writer->Write(), 1);
  // The closed form below is the thesis scheme's (the default is the recovered connection).
  const mftest::CliResult r =
    mftest::runCli("coefficients " + meshPath + " --depth 1 --scheme thesis -o " + outPath);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 x 4 x 4 voxels, 64 inside"), std::string::npos) << r.output;
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(outPath.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  ASSERT_EQ(image->GetNumberOfPoints(), 64);
  // voxel (0, 0, 1) at z = 3/8 in the middle layer: +x rotation about y by -(h'/h) / 4
  const double angle = -layerDH(0.375) / layerH(0.375) * 0.25;
  EXPECT_LT((rotationAt(image, "RotationXPlus", 16) -
             Eigen::AngleAxisd(angle, Vector3d::UnitY()).toRotationMatrix())
              .norm(),
            1e-5);
  removeTempFiles();
}
} // namespace
