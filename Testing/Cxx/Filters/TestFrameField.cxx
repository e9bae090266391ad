// Filter tests of vtkMFFrameField and vtkMFSingularities on the real pipeline (Medit mesh ->
// vtkMFMetricField -> vtkMFRotationCoefficients -> frames -> singularities): constant metric on
// the cube (exact answer), the thesis's 2D analogue (straight singular lines along y), the unit
// ball (a stable singular network), the mesh-input mode, bad input, and the CLI.
#include "vtkMFFrameField.h"
#include "vtkMFMeditReader.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFSingularities.h"

#include "mfFilterTesting.h"
#include "mfRotation.h"
#include "mfSphericalHarmonics.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {
const std::string kDataDir = METRICFIELDS_DATA_DIR;

vtkSmartPointer<vtkUnstructuredGrid> meshWithMetric(const std::string& file, int preset, double k)
{
  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName((kDataDir + "/" + file).c_str());
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputConnection(reader->GetOutputPort());
  metric->SetSourceToPreset();
  metric->SetPreset(preset);
  metric->SetK(k);
  metric->Update();
  vtkSmartPointer<vtkUnstructuredGrid> out = metric->GetOutput();
  return out;
}

vtkSmartPointer<vtkImageData> coefficients(vtkUnstructuredGrid* mesh, int depth, int scheme)
{
  vtkNew<vtkMFRotationCoefficients> coef;
  coef->SetInputData(mesh);
  coef->SetDepth(depth);
  coef->SetScheme(scheme);
  coef->Update();
  vtkSmartPointer<vtkImageData> out = coef->GetOutput();
  return out;
}

struct Pipeline
{
  vtkSmartPointer<vtkImageData> frames;
  vtkSmartPointer<vtkPolyData> curves;
};

Pipeline run(vtkImageData* coef, vtkUnstructuredGrid* boundary, bool singlePrecision = false)
{
  vtkNew<vtkMFFrameField> frames;
  frames->SetInputData(coef);
  frames->SetSinglePrecision(singlePrecision);
  if (boundary)
    frames->SetBoundaryMeshData(boundary);
  const mftest::UpdateResult r = mftest::update(frames);
  EXPECT_TRUE(r.succeeded) << r.all();
  vtkNew<vtkMFSingularities> sing;
  sing->SetInputData(frames->GetOutput());
  const mftest::UpdateResult s = mftest::update(sing);
  EXPECT_TRUE(s.succeeded) << s.all();
  Pipeline p;
  p.frames = frames->GetOutput();
  p.curves = sing->GetOutput();
  return p;
}

double field(vtkDataObject* d, const char* name)
{
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : std::nan("");
}

Eigen::Matrix3d rowMajor(vtkDataArray* a, vtkIdType i)
{
  double t[9];
  a->GetTuple(i, t);
  Eigen::Matrix3d m;
  m << t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7], t[8];
  return m;
}

// Distance of a rotation to the octahedral group: 1 - max |R_ij| per column (0 iff a signed
// permutation).
double offAxis(const Eigen::Matrix3d& R)
{
  double worst = 0;
  for (int c = 0; c < 3; ++c)
    worst = std::max(worst, 1 - R.col(c).cwiseAbs().maxCoeff());
  return worst;
}
} // namespace

// ---------------------------------------------------------------------------------------------
TEST(FrameField, ConstantMetricOnTheCubeIsConstantAndAxisAligned)
{
  auto mesh = meshWithMetric("cubeS.mesh", vtkMFMetricField::PRESET_CONSTANT, 1);
  auto coef = coefficients(mesh, 3, vtkMFRotationCoefficients::THESIS);
  const Pipeline p = run(coef, mesh);
  vtkPointData* pd = p.frames->GetPointData();
  for (const char* name :
       {"Frame", "Rotation", "SH", "Energy", "Mask", "Constraint", "RotationXPlus", "MetricSqrt"})
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
  vtkDataArray* F = pd->GetArray("Frame");
  vtkDataArray* R = pd->GetArray("Rotation");
  EXPECT_EQ(p.frames->GetNumberOfPoints(), 16 * 16 * 16);
  for (vtkIdType v = 0; v < p.frames->GetNumberOfPoints(); ++v) {
    // A = I: F = R, a signed permutation.
    EXPECT_LT((rowMajor(F, v) - rowMajor(R, v)).norm(), 1e-12);
    ASSERT_LT(offAxis(rowMajor(R, v)), 1e-9) << "voxel " << v;
  }
  EXPECT_LT(field(p.frames, "FinalEnergy"), 1e-20);
  EXPECT_GT(field(p.frames, "Iterations"), 0);
  EXPECT_EQ(field(p.curves, "NumberOfCurves"), 0);
  EXPECT_EQ(p.curves->GetNumberOfCells(), 0);
  EXPECT_EQ(field(p.curves, "TotalLength"), 0);
  // 14^2 * 6 face voxels aligned, 12 * 14 + 8 edge/corner voxels fixed (box normals).
  vtkDataArray* c = pd->GetArray("Constraint");
  std::map<int, int> kinds;
  for (vtkIdType v = 0; v < c->GetNumberOfTuples(); ++v)
    ++kinds[static_cast<int>(c->GetTuple1(v))];
  EXPECT_EQ(kinds[1], 14 * 14 * 14);
  EXPECT_EQ(kinds[2], 6 * 14 * 14);
  EXPECT_EQ(kinds[3], 12 * 14 + 8);
}

TEST(FrameField, MeshInputRunsTheCoefficientsInternally)
{
  auto mesh = meshWithMetric("cubeS.mesh", vtkMFMetricField::PRESET_LAYERS_2D, 10);
  auto coef = coefficients(mesh, 2, vtkMFRotationCoefficients::RECOVERED);
  const Pipeline a = run(coef, mesh, /*singlePrecision, the default*/ true);
  vtkNew<vtkMFFrameField> direct;
  direct->SetInputData(mesh);
  direct->SetDepth(2);
  EXPECT_EQ(direct->GetCoefficientScheme(), vtkMFRotationCoefficients::RECOVERED); // the default
  EXPECT_TRUE(direct->GetSinglePrecision());                                       // the default
  const mftest::UpdateResult r = mftest::update(direct);
  ASSERT_TRUE(r.succeeded) << r.all();
  vtkImageData* b = direct->GetOutput();
  ASSERT_EQ(b->GetNumberOfPoints(), a.frames->GetNumberOfPoints());
  vtkDataArray* ra = a.frames->GetPointData()->GetArray("Rotation");
  vtkDataArray* rb = b->GetPointData()->GetArray("Rotation");
  for (vtkIdType v = 0; v < b->GetNumberOfPoints(); ++v)
    ASSERT_EQ((rowMajor(ra, v) - rowMajor(rb, v)).norm(), 0.0) << v;
  EXPECT_EQ(field(b, "FinalEnergy"), field(a.frames, "FinalEnergy"));
  double oa[3], ob[3];
  a.frames->GetOrigin(oa);
  b->GetOrigin(ob);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(oa[k], ob[k]);
}

TEST(FrameField, MeshInputThroughAPipelineAnnouncesTheCubicGrid)
{
  // octopus-low (box 0.99 x 0.74 x 0.55) at depth 3: cubic voxels of 0.99 / 16, 16 x 12 x 9 of
  // them (12 and 9 allow no halving: nothing padded). The extent is known before the reader
  // upstream has run, and the field equals the one on the coefficients image.
  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName((kDataDir + "/octopus-low.mesh").c_str());
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputConnection(reader->GetOutputPort());
  metric->SetSourceToPreset();
  metric->SetPreset(vtkMFMetricField::PRESET_CONSTANT);
  vtkNew<vtkMFFrameField> frames;
  frames->SetInputConnection(metric->GetOutputPort());
  frames->SetDepth(3);
  frames->SetMaximumIterations(20);
  frames->UpdateInformation();
  int extent[6];
  frames->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  EXPECT_EQ(extent[1] + 1, 16);
  EXPECT_EQ(extent[3] + 1, 12);
  EXPECT_EQ(extent[5] + 1, 9);
  ASSERT_TRUE(mftest::update(frames).succeeded);
  int dims[3];
  frames->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 16);
  EXPECT_EQ(dims[1], 12);
  EXPECT_EQ(dims[2], 9);
  double spacing[3];
  frames->GetOutput()->GetSpacing(spacing);
  EXPECT_EQ(spacing[0], spacing[1]);
  EXPECT_EQ(spacing[0], spacing[2]);
  auto coef = coefficients(metric->GetOutput(), 3, vtkMFRotationCoefficients::RECOVERED);
  vtkNew<vtkMFFrameField> onImage;
  onImage->SetInputData(coef);
  onImage->SetBoundaryMeshData(metric->GetOutput());
  onImage->SetMaximumIterations(20);
  ASSERT_TRUE(mftest::update(onImage).succeeded);
  EXPECT_EQ(field(frames->GetOutput(), "FinalEnergy"), field(onImage->GetOutput(), "FinalEnergy"));
}

TEST(FrameField, SinglePrecisionGivesFloatFramesAndTheSameCurves)
{
  auto mesh = meshWithMetric("cubeS.mesh", vtkMFMetricField::PRESET_LAYERS_2D, 10);
  auto coef = coefficients(mesh, 3, vtkMFRotationCoefficients::RECOVERED);
  const Pipeline d = run(coef, mesh), f = run(coef, mesh, true);
  vtkPointData* pd = f.frames->GetPointData();
  EXPECT_EQ(pd->GetArray("Frame")->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(pd->GetArray("Rotation")->GetDataType(), VTK_FLOAT);
  // SH is the optimiser's float work vector itself (a double array would hold the same values).
  EXPECT_EQ(pd->GetArray("SH")->GetDataType(), VTK_FLOAT);
  vtkPointData* pdd = d.frames->GetPointData();
  for (const char* name : {"Frame", "Rotation", "SH"})
    EXPECT_EQ(pdd->GetArray(name)->GetDataType(), VTK_DOUBLE) << name;
  vtkDataArray* F = pd->GetArray("Frame");
  vtkDataArray* R = pd->GetArray("Rotation");
  vtkDataArray* A = pd->GetArray("MetricSqrt");
  vtkDataArray* M = pd->GetArray("Mask");
  vtkDataArray* S = pd->GetArray("SH");
  for (vtkIdType v = 0; v < f.frames->GetNumberOfPoints(); ++v) {
    // F = A^-1 R and R a rotation, to float precision; SH = D(R) x_ref to float precision.
    const Eigen::Matrix3d r = rowMajor(R, v);
    EXPECT_LT((rowMajor(A, v) * rowMajor(F, v) - r).norm(), 1e-6) << v;
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-6) << v;
    if (M->GetTuple1(v) != 0) {
      mf::SH9 sh;
      S->GetTuple(v, sh.data());
      EXPECT_LT((sh - mf::frameSH(mf::quaternionFromMatrix(r))).norm(), 1e-5) << v;
    }
  }
  EXPECT_NEAR(field(f.frames, "FinalEnergy"),
              field(d.frames, "FinalEnergy"),
              1e-3 * field(d.frames, "FinalEnergy"));
  for (const char* name : {"NumberOfCurves", "Valence3Curves", "Valence5Curves", "Junctions"})
    EXPECT_EQ(field(f.curves, name), field(d.curves, name)) << name;
  EXPECT_LT(vtkMFFrameField::EstimateMemory(1 << 21, true, true),
            0.75 * vtkMFFrameField::EstimateMemory(1 << 21, true, false));
  // The default's whole run at depth 6 (2^21 voxels) under 400 bytes per voxel, process included
  // (docs/memory.md: 370 measured).
  EXPECT_LT(vtkMFFrameField::EstimateMemory(1 << 21, true, true) * 1048576.0 / (1 << 21), 400.0);
}

TEST(FrameField, FramesAreMetricOrthonormalAndAbortable)
{
  auto mesh = meshWithMetric("cubeS.mesh", vtkMFMetricField::PRESET_LAYERS_2D, 10);
  auto coef = coefficients(mesh, 2, vtkMFRotationCoefficients::RECOVERED);
  const Pipeline p = run(coef, mesh);
  vtkDataArray* F = p.frames->GetPointData()->GetArray("Frame");
  vtkDataArray* A = p.frames->GetPointData()->GetArray("MetricSqrt");
  vtkDataArray* E = p.frames->GetPointData()->GetArray("Energy");
  double sum = 0;
  for (vtkIdType v = 0; v < p.frames->GetNumberOfPoints(); ++v) {
    // F = A^-1 R has g-orthonormal columns: F^T g F = I with g = A^2.
    const Eigen::Matrix3d f = rowMajor(F, v), a = rowMajor(A, v);
    EXPECT_LT((f.transpose() * a * a * f - Eigen::Matrix3d::Identity()).norm(), 1e-12) << v;
    sum += E->GetTuple1(v);
  }
  EXPECT_NEAR(sum, field(p.frames, "FinalEnergy"), 1e-9 * sum);
  vtkDataArray* h = p.frames->GetFieldData()->GetArray("EnergyHistory");
  ASSERT_NE(h, nullptr);
  EXPECT_GE(h->GetNumberOfTuples(), field(p.frames, "Iterations"));
  EXPECT_DOUBLE_EQ(h->GetTuple1(h->GetNumberOfTuples() - 1), field(p.frames, "FinalEnergy"));

  // Abort from a progress observer: the field reached so far, marked aborted.
  vtkNew<vtkMFFrameField> frames;
  frames->SetInputData(coef);
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void* data) {
    if (*static_cast<double*>(data) > 0.05)
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  });
  frames->AddObserver(vtkCommand::ProgressEvent, abort);
  frames->Update();
  EXPECT_EQ(field(frames->GetOutput(), "Aborted"), 1);
  EXPECT_LT(field(frames->GetOutput(), "Iterations"), field(p.frames, "Iterations"));
  EXPECT_EQ(frames->GetOutput()->GetNumberOfPoints(), coef->GetNumberOfPoints());
}

// Progress of the optimiser: it used to advance by steps / MaximumIterations per level and jump
// from 0.15 to 1 when the finest level stopped early (after 8 of 300 steps at depth 5). Now each
// level's share follows its voxels and, within the level, the steps its stopping tests predict
// (mfMBOStep.h): the events never go back, end at 1 and no event jumps by more than two steps of
// the finest level (its share n_f / N over its step count; one step is the resolution of the
// events, the second the prediction's error).
TEST(FrameField, ProgressIsMonotoneAndFollowsTheSteps)
{
  auto mesh = meshWithMetric("cubeM.mesh", vtkMFMetricField::PRESET_LAYERS_2D, 10);
  auto coef = coefficients(mesh, 4, vtkMFRotationCoefficients::RECOVERED);
  vtkNew<vtkMFFrameField> frames;
  frames->SetInputData(coef);
  std::vector<double> events;
  vtkNew<vtkCallbackCommand> record;
  record->SetClientData(&events);
  record->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(data));
  });
  frames->AddObserver(vtkCommand::ProgressEvent, record);
  const mftest::UpdateResult r = mftest::update(frames);
  ASSERT_TRUE(r.succeeded) << r.all();
  vtkFieldData* fd = frames->GetOutput()->GetFieldData();
  vtkDataArray* dims = fd->GetArray("LevelDimensions");
  vtkDataArray* its = fd->GetArray("LevelIterations");
  ASSERT_NE(dims, nullptr);
  ASSERT_NE(its, nullptr);
  const vtkIdType levels = its->GetNumberOfTuples();
  ASSERT_GE(levels, 2);
  double voxels = 0, finest = 0;
  for (vtkIdType l = 0; l < levels; ++l) {
    double d[3];
    dims->GetTuple(l, d);
    finest = d[0] * d[1] * d[2];
    voxels += finest;
  }
  const double finestSteps = its->GetTuple1(levels - 1);
  // The finest level stops early here (the case of the jump), long before MaximumIterations.
  ASSERT_GE(finestSteps, 2);
  ASSERT_LT(finestSteps, 0.2 * frames->GetMaximumIterations());
  const double bound = 2 * (finest / voxels) / finestSteps;
  ASSERT_GE(events.size(), 3u);
  EXPECT_EQ(events.back(), 1.0);
  double largest = 0;
  for (std::size_t i = 1; i < events.size(); ++i) {
    EXPECT_GE(events[i], events[i - 1]) << "event " << i;
    largest = std::max(largest, events[i] - events[i - 1]);
  }
  EXPECT_LE(largest, bound);
}

// ---------------------------------------------------------------------------------------------
// The thesis's 2D analogue through the tet mesh (cubeM, 21,877 tets) with the vertex-recovered
// connection. (The thesis scheme's per-tet constant curl makes W jump between the tets that a
// voxel segment crosses; at depth 4 its x-transports below z = 1/3, exactly 0, scatter over
// [-0.71, 0.13] rad and the field breaks into ~160 short singular pieces. The recovered W is
// continuous and gives the clean lines.)
struct LineSet
{
  int valence3 = 0, valence5 = 0, others = 0; // curves, by type
  bool allAlongY = true; // every valence-3/5 curve stays within a one-voxel jog of a y line
  bool allSpan = true;   // every curve runs from y = 0 to y = 1 (boundary to boundary)
};

// The singular graph's curves (cells after the node vertices) read as lines along y: a line may
// jog by one voxel in x or z (the tet mesh is not y-invariant), which the smoothed geometry
// keeps within a voxel of the line, and must keep its one type across the jog.
LineSet linesAlongY(vtkPolyData* curves, double h)
{
  LineSet s;
  vtkDataArray* type = curves->GetCellData()->GetArray("Type");
  for (vtkIdType c = curves->GetNumberOfVerts(); c < curves->GetNumberOfCells(); ++c) {
    const int t = static_cast<int>(type->GetTuple1(c));
    if (t != 1 && t != 2) {
      ++s.others;
      continue;
    }
    (t == 1 ? s.valence3 : s.valence5) += 1;
    vtkIdList* ids = curves->GetCell(c)->GetPointIds();
    double first[3], y0 = 1e300, y1 = -1e300;
    curves->GetPoint(ids->GetId(0), first);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double q[3];
      curves->GetPoint(ids->GetId(k), q);
      if (std::abs(q[0] - first[0]) > 1.5 * h || std::abs(q[2] - first[2]) > 1.5 * h)
        s.allAlongY = false;
      y0 = std::min(y0, q[1]);
      y1 = std::max(y1, q[1]);
    }
    if (y0 > 1e-9 || y1 < 1 - 1e-9)
      s.allSpan = false;
  }
  return s;
}

TEST(FrameField, Layers2DSingularitiesAreLinesAlongY)
{
  int lines[2] = {0, 0};
  int idx = 0;
  for (const double k : {10.0, 4.0}) {
    auto mesh = meshWithMetric("cubeM.mesh", vtkMFMetricField::PRESET_LAYERS_2D, k);
    auto coef = coefficients(mesh, 4, vtkMFRotationCoefficients::RECOVERED);
    const Pipeline p = run(coef, mesh);
    const LineSet s = linesAlongY(p.curves, 1.0 / 32);
    EXPECT_TRUE(s.allAlongY) << "k = " << k;
    EXPECT_TRUE(s.allSpan) << "k = " << k;
    // Index balance (Gauss-Bonnet on the aligned square: the curvature of the layers integrates
    // to 0): as many valence-3 as valence-5 lines.
    EXPECT_EQ(s.valence3, s.valence5) << "k = " << k;
    EXPECT_GT(s.valence3, 0) << "k = " << k;
    lines[idx++] = s.valence3 + s.valence5;
    // One curve per line: no other curves, no junctions, every end on the boundary.
    EXPECT_EQ(s.others, 0) << "k = " << k;
    EXPECT_EQ(field(p.curves, "Junctions"), 0) << "k = " << k;
    EXPECT_EQ(field(p.curves, "InteriorEnds"), 0) << "k = " << k;
    EXPECT_EQ(field(p.curves, "BoundaryEnds"), 2 * (s.valence3 + s.valence5)) << "k = " << k;
    // No singular edge whose loop is a half turn or a 120-degree turn.
    vtkDataArray* edges = p.curves->GetFieldData()->GetArray("SingularEdges");
    EXPECT_EQ(edges->GetComponent(0, 3) + edges->GetComponent(0, 5), 0) << "k = " << k;
  }
  // Measured at depth 4: 8 lines for k = 10 (4 valence 5 just above z = 1/3, 4 valence 3 in the
  // upper half), 4 for k = 4.
  EXPECT_EQ(lines[0], 8);
  EXPECT_LT(lines[1], lines[0]);
}

// Frames without the coefficient arrays plus the coefficients image on the singularities' second
// port give the curves of the frames that carry them.
TEST(FrameField, SingularitiesTakeTheTransportsFromTheCoefficientsPort)
{
  auto mesh = meshWithMetric("cubeM.mesh", vtkMFMetricField::PRESET_LAYERS_2D, 10);
  auto coef = coefficients(mesh, 3, vtkMFRotationCoefficients::RECOVERED);
  const Pipeline passed = run(coef, mesh, /*singlePrecision, as the filter below*/ true);
  ASSERT_GT(field(passed.curves, "NumberOfCurves"), 0);

  vtkNew<vtkMFFrameField> frames;
  frames->SetInputData(coef);
  frames->SetBoundaryMeshData(mesh);
  EXPECT_TRUE(frames->GetPassCoefficientArrays()); // the default
  frames->PassCoefficientArraysOff();
  ASSERT_TRUE(mftest::update(frames).succeeded);
  vtkPointData* pd = frames->GetOutput()->GetPointData();
  for (const char* name :
       {"RotationXPlus", "RotationYPlus", "RotationZPlus", "PairValid", "MetricSqrt"})
    EXPECT_EQ(pd->GetArray(name), nullptr) << name;
  for (const char* name : {"Frame", "Rotation", "SH", "Energy", "Mask", "Constraint"})
    EXPECT_NE(pd->GetArray(name), nullptr) << name;

  // The warnings of the singularities filters below.
  std::string warnings;
  vtkNew<vtkCallbackCommand> onWarning;
  onWarning->SetClientData(&warnings);
  onWarning->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
    *static_cast<std::string*>(clientData) += static_cast<const char*>(callData);
  });
  vtkNew<vtkMFSingularities> sing;
  sing->AddObserver(vtkCommand::WarningEvent, onWarning);
  sing->SetInputConnection(frames->GetOutputPort());
  sing->SetCoefficientsData(coef);
  const mftest::UpdateResult r = mftest::update(sing);
  ASSERT_TRUE(r.succeeded) << r.all();
  EXPECT_EQ(warnings, "");
  for (const char* name : {"NumberOfCurves",
                           "Valence3Curves",
                           "Valence5Curves",
                           "Junctions",
                           "TotalLength",
                           "MaxResidualAngle",
                           "LoopsTested"})
    EXPECT_EQ(field(sing->GetOutput(), name), field(passed.curves, name)) << name;
  EXPECT_EQ(sing->GetOutput()->GetNumberOfPoints(), passed.curves->GetNumberOfPoints());

  // Without either: the flat grid, with a warning that says where the transports go.
  vtkNew<vtkMFSingularities> flat;
  flat->AddObserver(vtkCommand::WarningEvent, onWarning);
  flat->SetInputConnection(frames->GetOutputPort());
  const mftest::UpdateResult f = mftest::update(flat);
  EXPECT_TRUE(f.succeeded) << f.all();
  EXPECT_NE(warnings.find("no coefficients image is on input 1"), std::string::npos) << warnings;

  // A coefficients image of another grid, or one without transports, is refused.
  vtkNew<vtkMFSingularities> other;
  other->SetInputConnection(frames->GetOutputPort());
  other->SetCoefficientsData(coefficients(mesh, 2, vtkMFRotationCoefficients::RECOVERED));
  const mftest::UpdateResult o = mftest::update(other);
  EXPECT_FALSE(o.succeeded);
  EXPECT_TRUE(o.mentions("is not the frames' voxel grid: 8 x 8 x 8")) << o.all();
  vtkNew<vtkImageData> bare;
  bare->CopyStructure(coef);
  other->SetCoefficientsData(bare);
  const mftest::UpdateResult b = mftest::update(other);
  EXPECT_FALSE(b.succeeded);
  EXPECT_TRUE(b.mentions("the coefficients image has no point array 'RotationXPlus'")) << b.all();
}

// ---------------------------------------------------------------------------------------------
// The unit ball with a constant metric: boundary normals from the mesh's boundary faces.
struct BallGraph
{
  double length = 0;
  int components = 0, junctions = 0, valence3 = 0, valence5 = 0;
};

BallGraph ball(const char* file, int depth)
{
  auto mesh = meshWithMetric(file, vtkMFMetricField::PRESET_CONSTANT, 1);
  auto coef = coefficients(mesh, depth, vtkMFRotationCoefficients::THESIS);
  const Pipeline p = run(coef, mesh);
  BallGraph g;
  g.length = field(p.curves, "TotalLength");
  g.valence3 = static_cast<int>(field(p.curves, "Valence3Curves"));
  g.valence5 = static_cast<int>(field(p.curves, "Valence5Curves"));
  // Connected components and junctions (points of degree > 2) of the whole network.
  std::map<vtkIdType, std::set<vtkIdType>> adj;
  for (vtkIdType c = 0; c < p.curves->GetNumberOfCells(); ++c) {
    vtkIdList* ids = p.curves->GetCell(c)->GetPointIds();
    for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k) {
      adj[ids->GetId(k)].insert(ids->GetId(k + 1));
      adj[ids->GetId(k + 1)].insert(ids->GetId(k));
    }
  }
  std::set<vtkIdType> seen;
  for (const auto& [start, nb] : adj) {
    g.junctions += nb.size() > 2 ? 1 : 0;
    if (seen.count(start))
      continue;
    ++g.components;
    std::vector<vtkIdType> stack{start};
    seen.insert(start);
    while (!stack.empty()) {
      const vtkIdType u = stack.back();
      stack.pop_back();
      for (vtkIdType w : adj[u])
        if (seen.insert(w).second)
          stack.push_back(w);
    }
  }
  return g;
}

TEST(FrameField, UnitBallSingularNetworkIsStableUnderRefinement)
{
  const BallGraph coarse = ball("sphere_r0.17.mesh", 3);
  const BallGraph fine = ball("sphere_r0.17.mesh", 4);
  const BallGraph finerMesh = ball("sphere_r0.12.mesh", 4);
  for (const BallGraph* g : {&coarse, &fine, &finerMesh}) {
    // One connected network of valence-3 curves meeting at 8 junctions (Palmer et al.'s MBO ball:
    // "one connected network"; the positive curvature of the sphere needs index +1/4 only).
    EXPECT_EQ(g->components, 1);
    EXPECT_EQ(g->junctions, 8);
    EXPECT_GT(g->valence3, 0);
    EXPECT_EQ(g->valence5, 0);
  }
  // Total length (along voxel edges): measured 12.96 (16^3), 14.52 (32^3), 15.05 (64^3) on
  // sphere_r0.17 and 14.34 (32^3) on sphere_r0.12.
  EXPECT_GT(coarse.length, 10.0);
  EXPECT_LT(std::abs(fine.length - coarse.length), 0.15 * fine.length);
  EXPECT_LT(std::abs(finerMesh.length - fine.length), 0.05 * fine.length);
}

// The singular graph of the ball (recovered connection, the default of every entry point): the
// cube-shaped graph, 8 junctions where 3 cube edges and one ray meet, 12 cube edges and 8 rays to
// the boundary, all valence 3, at every depth; the junctions near the cube corners (+-1/2)^3.
TEST(FrameField, UnitBallSingularGraphIsTheCubeGraphAtEveryDepth)
{
  double lengths[2] = {0, 0};
  for (int depth : {3, 4}) {
    auto mesh = meshWithMetric("sphere_r0.17.mesh", vtkMFMetricField::PRESET_CONSTANT, 1);
    const Pipeline p = run(coefficients(mesh, depth, vtkMFRotationCoefficients::RECOVERED), mesh);
    EXPECT_EQ(field(p.curves, "Junctions"), 8) << "depth " << depth;
    EXPECT_EQ(field(p.curves, "BoundaryEnds"), 8) << "depth " << depth;
    EXPECT_EQ(field(p.curves, "InteriorEnds"), 0) << "depth " << depth;
    EXPECT_EQ(field(p.curves, "NumberOfCurves"), 20) << "depth " << depth;
    EXPECT_EQ(field(p.curves, "Valence3Curves"), 20) << "depth " << depth;
    vtkDataArray* nodeType = p.curves->GetCellData()->GetArray("NodeType");
    vtkDataArray* degree = p.curves->GetCellData()->GetArray("Degree");
    vtkDataArray* valence = p.curves->GetCellData()->GetArray("Valence");
    std::set<int> octants;
    for (vtkIdType c = 0; c < p.curves->GetNumberOfCells(); ++c) {
      if (c >= p.curves->GetNumberOfVerts()) {
        EXPECT_EQ(valence->GetTuple1(c), 3) << "curve cell " << c;
        continue;
      }
      if (nodeType->GetTuple1(c) != 0)
        continue;
      EXPECT_EQ(degree->GetTuple1(c), 4) << "junction cell " << c;
      double x[3];
      p.curves->GetPoint(p.curves->GetCell(c)->GetPointId(0), x);
      // |x_a| from 0.37 to 0.5 at depths 3 and 4 (boundary voxels: those the surface crosses).
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(std::abs(x[a]), 0.5, 0.15) << "junction cell " << c << ", depth " << depth;
      octants.insert((x[0] > 0) + 2 * (x[1] > 0) + 4 * (x[2] > 0));
    }
    EXPECT_EQ(octants.size(), 8u) << "depth " << depth;
    lengths[depth - 3] = field(p.curves, "TotalLength");
  }
  // Geometric length, measured 12.96 and 13.28 at depths 3 and 4 (13.30 and 13.45 at 5 and 6).
  EXPECT_LT(std::abs(lengths[1] - lengths[0]), 0.04 * lengths[1]);
}

// ---------------------------------------------------------------------------------------------
TEST(FrameField, BadInputIsRefusedWithAClearMessage)
{
  auto mesh = meshWithMetric("cubeS.mesh", vtkMFMetricField::PRESET_CONSTANT, 1);
  auto good = coefficients(mesh, 1, vtkMFRotationCoefficients::THESIS);
  auto expectFailure =
    [](vtkDataObject* input, const std::string& fragment, double memoryMiB = 0, int depth = 4) {
      vtkNew<vtkMFFrameField> frames;
      frames->SetInputData(input);
      frames->SetMaximumMemory(memoryMiB);
      frames->SetDepth(depth);
      const mftest::UpdateResult r = mftest::update(frames);
      EXPECT_FALSE(r.succeeded) << fragment;
      EXPECT_TRUE(r.mentions(fragment)) << "expected '" << fragment << "', got: " << r.all();
    };
  {
    vtkNew<vtkImageData> img;
    img->DeepCopy(good);
    img->GetPointData()->RemoveArray("RotationYPlus");
    expectFailure(img, "no point array 'RotationYPlus'");
  }
  {
    vtkNew<vtkImageData> img;
    img->DeepCopy(good);
    vtkDataArray* m = img->GetPointData()->GetArray("Mask");
    for (vtkIdType v = 0; v < m->GetNumberOfTuples(); ++v)
      m->SetTuple1(v, 0);
    expectFailure(img, "every voxel is masked");
  }
  {
    vtkNew<vtkImageData> img;
    img->DeepCopy(good);
    double q[4] = {std::nan(""), 0, 0, 0};
    img->GetPointData()->GetArray("RotationXPlus")->SetTuple(5, q);
    expectFailure(img, "the transport from voxel 5 (1, 1, 0) along +x is not a unit quaternion");
  }
  {
    vtkNew<vtkImageData> img;
    img->DeepCopy(good);
    vtkDataArray* a = img->GetPointData()->GetArray("MetricSqrt");
    a->SetComponent(7, 4, std::nan(""));
    expectFailure(img, "MetricSqrt at voxel 7");
  }
  {
    vtkNew<vtkImageData> img;
    img->DeepCopy(good);
    vtkNew<vtkDoubleArray> wrong;
    wrong->SetName("MetricSqrt");
    wrong->SetNumberOfComponents(6);
    wrong->SetNumberOfTuples(img->GetNumberOfPoints());
    img->GetPointData()->AddArray(wrong);
    expectFailure(img, "'MetricSqrt' has 6 components");
  }
  // Depth 9 (1024^3 voxels) is refused before anything is allocated, with the estimate.
  expectFailure(mesh, "depth 9 means", 0, 9);
  expectFailure(mesh, "refused before allocating", 1.0, 3);
  expectFailure(mesh, "Depth must be in [0, 10]", 0, 11);
  {
    // VoxelSize set: Depth is unused, so an out-of-range one does not matter (as in
    // vtkMFRotationCoefficients); before, the frame filter refused it.
    vtkNew<vtkMFFrameField> frames;
    frames->SetInputData(mesh);
    frames->SetDepth(-1);
    frames->SetVoxelSize(0.5);
    frames->SetMaximumIterations(1);
    const mftest::UpdateResult r = mftest::update(frames);
    EXPECT_TRUE(r.succeeded) << r.all();
    int dims[3];
    frames->GetOutput()->GetDimensions(dims);
    EXPECT_EQ(dims[0] * dims[1] * dims[2], 8);
    frames->SetVoxelSize(1e300);
    EXPECT_TRUE(mftest::update(frames).mentions("is larger than half the longest side"));
  }
  {
    // Feature parameters are checked before the coefficients are computed.
    vtkNew<vtkMFFrameField> frames;
    frames->SetInputData(mesh);
    frames->SetRoundingWidth(-0.1);
    const mftest::UpdateResult r = mftest::update(frames);
    EXPECT_FALSE(r.succeeded);
    EXPECT_TRUE(r.mentions("rounding width must be a finite length >= 0; got -0.1")) << r.all();
  }
  // A mesh without MetricSqrt: the coefficients' own message.
  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName((kDataDir + "/cubeS.mesh").c_str());
  reader->Update();
  expectFailure(reader->GetOutput(), "rotation coefficients failed", 0, 1);

  // Singularities: a frames image without Rotation.
  vtkNew<vtkMFSingularities> sing;
  sing->SetInputData(good);
  const mftest::UpdateResult s = mftest::update(sing);
  EXPECT_FALSE(s.succeeded);
  EXPECT_TRUE(s.mentions("no point array 'Rotation'")) << s.all();
}

// ---------------------------------------------------------------------------------------------
TEST(FrameField, CommandLine)
{
  const std::string dir = mftest::workDir("mf-frames-cli");
  const std::string out = dir + "/run";
  mftest::CliResult r =
    mftest::runCli("run --box 0 0 0 1 1 1 --preset constant --depth 2 -o " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("run: 512 voxels (512 inside)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 singular curves"), std::string::npos) << r.output;
  for (const char* f : {"mesh.vtu", "coefficients.vti", "frames.vti", "singularities.vtp"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  r = mftest::runCli("frames " + out + "/coefficients.vti --mesh " + out +
                     "/mesh.vtu --steps 5 -o " + dir + "/f.vti");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("frames: 8 x 8 x 8 voxels (512 inside)"), std::string::npos) << r.output;
  r = mftest::runCli("singularities " + dir + "/f.vti --coefficients " + out +
                     "/coefficients.vti -o " + dir + "/s.vtp");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("singularities: 0 singular curves"), std::string::npos) << r.output;
  mftest::expectCli(
    "frames " + out + "/mesh.vtu --depth 1 -o " + dir + "/g.vti", 0, "4 x 4 x 4 voxels");
  // Usage and data errors.
  mftest::expectCli("frames " + out + "/coefficients.vti --depth 3 -o " + dir + "/x.vti",
                    2,
                    "--depth and --scheme apply to a mesh input");
  mftest::expectCli("frames " + out + "/mesh.vtu --depth 9 --max-memory 100 -o " + dir + "/x.vti",
                    1,
                    "refused before allocating");
  mftest::expectCli("singularities " + out + "/coefficients.vti -o " + dir + "/x.vtp",
                    1,
                    "no point array 'Rotation'");
  mftest::expectCli(
    "run --box 0 0 0 1 1 1 --preset constant -o " + dir + "/y", 2, "--depth D is required");
  std::filesystem::remove_all(dir);
}
