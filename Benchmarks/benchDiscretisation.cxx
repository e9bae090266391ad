// Study (not a test): what each discretisation of the connection buys (docs/discretisation.md).
// The four schemes of mf::ConnectionScheme (thesis, recovered, centroid, piecewise-constant) are
// compared on
//   accuracy: R_qp of voxel pairs (axis-aligned and diagonal, 8^3 voxels over the unit cube)
//             against exact references, under mesh refinement: flat metrics pulled back through a
//             sine warp and a twist (R_qp = Q(p)^T Q(q), MATH.md 3) and the conformal metric
//             A = e^u I (W = [grad u]_x, integrated to round-off along the segment by RK4), on
//             Kuhn lattices (structured) and TetGen box meshes (unstructured);
//   effect:   energy, singular graph (curves by valence, junctions, ends, length) and the frame
//             angle to the recovered solution on the finest mesh of the domain, per grid depth
//             (--depths, default 3, 4, 5; cubic voxels, the same grid for every mesh of a domain),
//             tet-mesh size (three per domain) and scheme, for the thesis experiments (2D-analogue
//             and isotropic layers, k = 10 and 4) on the unit cube and for two shared meshes (the
//             ball with the radial metric, the bunny with the isotropic layers; --domains picks);
//   cost:     the CPU time of the rotation coefficients (vtkMFRotationCoefficients) per scheme.
//
//   benchDiscretisation [--part accuracy|effect|cost|all] [--out DIR] [--levels L] [--depth D]
//                       [--depths D1,D2,...] [--domains cube,ball,bunny] [--steps N]
//                       [--threads N] [--shared-data DIR]
//
// Writes DIR/accuracy.csv, DIR/effect.csv, DIR/cost.csv (default DIR: .) and prints each row;
// scripts/plot-discretisation.py turns them into the tables and plots of the report, and
// scripts/discretisation-study.sh runs both.
#include "benchCommon.h"

#include "vtkMFFrameField.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"
#include "vtkMFSingularities.h"
#include "vtkMFTetMeshConversion.h"
#include "vtkMFTetrahedralize.h"

#include "mfConnection.h"
#include "mfPiecewiseConstant.h"
#include "mfTestMeshes.h"
#include "mfTetMesh.h"
#include "mfTransport.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
const mf::ConnectionScheme kSchemes[4] = {mf::ConnectionScheme::Thesis,
                                          mf::ConnectionScheme::Recovered,
                                          mf::ConnectionScheme::Centroid,
                                          mf::ConnectionScheme::PiecewiseConstant};

/// Writes a CSV row to the file and, prefixed with the part's name, to stdout.
void emit(FILE* csv, const char* part, const char* row)
{
  std::fputs(row, csv);
  std::fflush(csv);
  std::printf("%s,%s", part, row);
  std::fflush(stdout);
}

// ---- exact references -----------------------------------------------------------------------

/// J = Q S (polar): S = sqrt(J^T J), Q = J S^-1.
void polar(const Matrix3d& J, Matrix3d& S, Matrix3d& Q)
{
  const Eigen::SelfAdjointEigenSolver<Matrix3d> es(J.transpose() * J);
  S = es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
  Q = J * S.inverse();
}

struct Reference
{
  std::string name;
  std::function<Matrix3d(const Vector3d&)> A;
  std::function<Matrix3d(const Vector3d&, const Vector3d&)> exact;
};

/// The flat metric g = J^T J of a map with Jacobian J: A = S, R_qp = Q(p)^T Q(q).
Reference flat(const std::string& name, const std::function<Matrix3d(const Vector3d&)>& J)
{
  Reference r;
  r.name = name;
  r.A = [J](const Vector3d& x) {
    Matrix3d S, Q;
    polar(J(x), S, Q);
    return S;
  };
  r.exact = [J](const Vector3d& q, const Vector3d& p) {
    Matrix3d S, Qq, Qp;
    polar(J(q), S, Qq);
    polar(J(p), S, Qp);
    return Matrix3d(Qp.transpose() * Qq);
  };
  return r;
}

/// phi = x + a (sin 2 pi y, sin 2 pi z, sin 2 pi x), a = 0.08: det J >= 1 - (2 pi a)^3 > 0.
Matrix3d sineWarpJacobian(const Vector3d& x)
{
  const double b = 0.08 * 2 * kPi;
  Matrix3d J = Matrix3d::Identity();
  J(0, 1) = b * std::cos(2 * kPi * x.y());
  J(1, 2) = b * std::cos(2 * kPi * x.z());
  J(2, 0) = b * std::cos(2 * kPi * x.x());
  return J;
}

/// phi = (R_z(tau (z - 1/2)) (x - 1/2, y - 1/2), z), tau = 1.5: a twist about the cube's axis.
Matrix3d twistJacobian(const Vector3d& x)
{
  const double tau = 1.5, t = tau * (x.z() - 0.5), c = std::cos(t), s = std::sin(t);
  const double X = x.x() - 0.5, Y = x.y() - 0.5;
  Matrix3d J;
  J << c, -s, tau * (-s * X - c * Y), //
    s, c, tau * (c * X - s * Y),      //
    0, 0, 1;
  return J;
}

/// A = e^u I with u = 0.5 sin(pi x) sin(pi y) cos(pi z): W = [grad u]_x (MATH.md 2); the
/// reference integrates dR/dt = [W^T (p - q)]_x R along the segment with 256 RK4 steps.
Reference conformal()
{
  auto u = [](const Vector3d& x) {
    return 0.5 * std::sin(kPi * x.x()) * std::sin(kPi * x.y()) * std::cos(kPi * x.z());
  };
  auto gradU = [](const Vector3d& x) {
    const double sx = std::sin(kPi * x.x()), sy = std::sin(kPi * x.y()), cz = std::cos(kPi * x.z());
    return Vector3d(0.5 * kPi * std::cos(kPi * x.x()) * sy * cz,
                    0.5 * kPi * sx * std::cos(kPi * x.y()) * cz,
                    -0.5 * kPi * sx * sy * std::sin(kPi * x.z()));
  };
  Reference r;
  r.name = "conformal";
  r.A = [u](const Vector3d& x) { return Matrix3d(std::exp(u(x)) * Matrix3d::Identity()); };
  r.exact = [gradU](const Vector3d& q, const Vector3d& p) {
    const Vector3d d = p - q;
    auto f = [&](double t, const Matrix3d& R) {
      const Vector3d w = mf::crossMatrix(gradU(q + t * d)).transpose() * d;
      return Matrix3d(mf::crossMatrix(w) * R);
    };
    const int n = 256;
    const double h = 1.0 / n;
    Matrix3d R = Matrix3d::Identity();
    for (int i = 0; i < n; ++i) {
      const double t = i * h;
      const Matrix3d k1 = f(t, R), k2 = f(t + h / 2, R + h / 2 * k1),
                     k3 = f(t + h / 2, R + h / 2 * k2), k4 = f(t + h, R + h * k3);
      R += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    const Eigen::JacobiSVD<Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    return Matrix3d(svd.matrixU() * svd.matrixV().transpose());
  };
  return r;
}

// ---- accuracy -------------------------------------------------------------------------------

struct Pair
{
  Vector3d q, p;
  int kind; // 0 axis-aligned, 1 diagonal
};

/// Voxel centres of an m^3 grid over the unit cube: the +x, +y, +z neighbours and the (1,1,0),
/// (0,1,1), (1,0,1), (1,1,1) diagonals.
std::vector<Pair> voxelPairs(int m)
{
  const int steps[7][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 1, 1}};
  std::vector<Pair> pairs;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        for (int s = 0; s < 7; ++s) {
          const int c[3] = {i + steps[s][0], j + steps[s][1], k + steps[s][2]};
          if (c[0] >= m || c[1] >= m || c[2] >= m)
            continue;
          pairs.push_back({Vector3d(i + 0.5, j + 0.5, k + 0.5) / m,
                           Vector3d(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5) / m,
                           s < 3 ? 0 : 1});
        }
  return pairs;
}

struct StudyMesh
{
  std::string kind;
  int level;
  mf::TetMesh mesh;
};

mf::TetMesh tetgenBox(double maxVolume)
{
  vtkNew<vtkMFTetrahedralize> tg;
  tg->SetMaxVolume(maxVolume);
  tg->Update();
  return mfvtk::toTetMesh(tg->GetOutput());
}

void accuracy(const std::string& out, int levels)
{
  FILE* csv = std::fopen((out + "/accuracy.csv").c_str(), "w");
  std::fprintf(csv,
               "metric,mesh,level,tets,h,scheme,pairs,mean_axis,max_axis,mean_diagonal,"
               "max_diagonal,seconds\n");
  const std::vector<Reference> refs = {
    flat("sine-warp", sineWarpJacobian), flat("twist", twistJacobian), conformal()};
  const std::vector<Pair> pairs = voxelPairs(8);
  std::vector<std::vector<Matrix3d>> exact(refs.size());
  for (std::size_t r = 0; r < refs.size(); ++r)
    for (const Pair& p : pairs)
      exact[r].push_back(refs[r].exact(p.q, p.p));
  mf::TransportSettings settings;
  settings.epsilon = 1e-12;
  for (const std::string kind : {"structured", "unstructured"}) {
    for (int level = 0; level < levels; ++level) {
      const int n = 4 << level;
      StudyMesh m{kind,
                  level,
                  kind == "structured" ? mftest::kuhnCube(n)
                                       : tetgenBox(1e-2 / std::pow(10.0, level))};
      const double h = std::cbrt(1.0 / m.mesh.numberOfTets());
      for (std::size_t r = 0; r < refs.size(); ++r) {
        std::vector<Matrix3d> a;
        for (const Vector3d& x : m.mesh.points)
          a.push_back(refs[r].A(x));
        // The four schemes, and piecewise-constant once more with the edge-length (Regge) cell
        // metric instead of the vertex mean.
        for (int s = 0; s < 5; ++s) {
          const mf::ConnectionScheme scheme = kSchemes[std::min(s, 3)];
          const std::string name =
            s < 4 ? mf::connectionSchemeName(scheme) : "piecewise-constant-edge";
          const auto t0 = std::chrono::steady_clock::now();
          const mf::Connection conn(m.mesh,
                                    a,
                                    scheme,
                                    s < 4 ? std::vector<Matrix3d>()
                                          : mf::tetEdgeLengthMetricSqrt(m.mesh, a));
          mf::MeshTransporter transporter(m.mesh, conn, settings);
          double sum[2] = {0, 0}, worst[2] = {0, 0};
          long long count[2] = {0, 0};
          for (std::size_t i = 0; i < pairs.size(); ++i) {
            const mf::SegmentTransport t = transporter.transport(pairs[i].q, pairs[i].p);
            const double e = t.valid ? (t.rotation - exact[r][i]).norm() : NAN;
            const int k = pairs[i].kind;
            sum[k] += e;
            worst[k] = std::max(worst[k], e);
            ++count[k];
          }
          const double seconds = bench::seconds(t0);
          char row[512];
          std::snprintf(row,
                        sizeof row,
                        "%s,%s,%d,%d,%.6g,%s,%zu,%.6e,%.6e,%.6e,%.6e,%.4f\n",
                        refs[r].name.c_str(),
                        kind.c_str(),
                        level,
                        m.mesh.numberOfTets(),
                        h,
                        name.c_str(),
                        pairs.size(),
                        sum[0] / count[0],
                        worst[0],
                        sum[1] / count[1],
                        worst[1],
                        seconds);
          emit(csv, "accuracy", row);
        }
      }
    }
  }
  std::fclose(csv);
}

// ---- effect on the frame field --------------------------------------------------------------

struct Experiment
{
  const char* name;
  int preset;
  double k;
};

struct Run
{
  vtkSmartPointer<vtkImageData> frames;
  double energy = 0, length = 0, valence3Length = 0, valence5Length = 0;
  double coefficientSeconds = 0, runSeconds = 0; // CPU, all threads
  int curves = 0, valence3 = 0, valence5 = 0, junctions = 0, boundaryEnds = 0, interiorEnds = 0;
  bool ok = false;
};

/// The metric preset, coefficients, frames and singular curves at `depth` (cubic voxels over
/// `bounds`, so that every mesh of a domain gets the same grid); with edgeMetric the mesh gets the
/// cell array MetricSqrt of mf::tetEdgeLengthMetricSqrt (for piecewise-constant).
Run runPipeline(vtkUnstructuredGrid* mesh,
                const Experiment& e,
                mf::ConnectionScheme scheme,
                bool edgeMetric,
                int depth,
                const double bounds[6],
                int steps,
                int threads)
{
  Run run;
  const double runCpu = bench::cpuSeconds();
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputData(mesh);
  metric->SetSourceToPreset();
  metric->SetPreset(e.preset);
  metric->SetK(e.k);
  metric->Update();
  auto input = vtkSmartPointer<vtkUnstructuredGrid>::New();
  input->ShallowCopy(metric->GetOutput());
  if (edgeMetric) {
    const mf::TetMesh tets = mfvtk::toTetMesh(input);
    const std::vector<Matrix3d> tetA = mf::tetEdgeLengthMetricSqrt(
      tets,
      mfvtk::toMatrices(
        input->GetPointData()->GetArray("MetricSqrt"), input->GetNumberOfPoints(), "MetricSqrt"));
    vtkNew<vtkDoubleArray> cells;
    cells->SetName("MetricSqrt");
    cells->SetNumberOfComponents(9);
    for (const Matrix3d& a : tetA) {
      const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r = a;
      cells->InsertNextTypedTuple(r.data());
    }
    input->GetCellData()->AddArray(cells);
  }
  const double cpu = bench::cpuSeconds();
  vtkNew<vtkMFRotationCoefficients> coefficients;
  coefficients->SetInputData(input);
  coefficients->SetDepth(depth);
  coefficients->SetUseCustomBounds(true);
  coefficients->SetBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  coefficients->SetScheme(static_cast<int>(scheme));
  bench::applyThreads(coefficients.Get(), threads);
  coefficients->Update();
  run.coefficientSeconds = bench::cpuSeconds() - cpu; // CPU: the machine is shared
  vtkNew<vtkMFFrameField> frames;
  frames->SetInputData(coefficients->GetOutput());
  frames->SetBoundaryMeshData(metric->GetOutput());
  frames->SetMaximumIterations(steps);
  bench::applyThreads(frames.Get(), threads);
  frames->Update();
  vtkNew<vtkMFSingularities> singular;
  singular->SetInputData(frames->GetOutput());
  singular->Update();
  run.runSeconds = bench::cpuSeconds() - runCpu;
  if (metric->GetErrorCode() || coefficients->GetErrorCode() || frames->GetErrorCode() ||
      singular->GetErrorCode())
    return run;
  run.frames = vtkSmartPointer<vtkImageData>::New();
  run.frames->ShallowCopy(frames->GetOutput());
  vtkFieldData* ff = frames->GetOutput()->GetFieldData();
  vtkFieldData* sf = singular->GetOutput()->GetFieldData();
  run.energy = ff->GetArray("FinalEnergy")->GetTuple1(0);
  run.curves = static_cast<int>(sf->GetArray("NumberOfCurves")->GetTuple1(0));
  run.valence3 = static_cast<int>(sf->GetArray("Valence3Curves")->GetTuple1(0));
  run.valence5 = static_cast<int>(sf->GetArray("Valence5Curves")->GetTuple1(0));
  run.junctions = static_cast<int>(sf->GetArray("Junctions")->GetTuple1(0));
  run.boundaryEnds = static_cast<int>(sf->GetArray("BoundaryEnds")->GetTuple1(0));
  run.interiorEnds = static_cast<int>(sf->GetArray("InteriorEnds")->GetTuple1(0));
  run.length = sf->GetArray("TotalLength")->GetTuple1(0);
  run.valence3Length = sf->GetArray("Valence3Length")->GetTuple1(0);
  run.valence5Length = sf->GetArray("Valence5Length")->GetTuple1(0);
  run.ok = true;
  return run;
}

/// The 24 rotations of the chiral octahedral group (signed permutation matrices, det +1).
std::vector<Matrix3d> octahedralGroup()
{
  std::vector<Matrix3d> g;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int s = 0; s < 8; ++s) {
      Matrix3d m = Matrix3d::Zero();
      for (int i = 0; i < 3; ++i)
        m(p[i], i) = (s >> i) & 1 ? -1.0 : 1.0;
      if (m.determinant() > 0)
        g.push_back(m);
    }
  return g;
}

/// Mean and max angle (degrees) between the frames of two fields on the same grid, modulo the
/// octahedral symmetry, over the voxels that both fields mask in.
void frameAngles(vtkImageData* a, vtkImageData* b, double& mean, double& worst)
{
  static const std::vector<Matrix3d> group = octahedralGroup();
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1] || da[2] != db[2]) {
    mean = worst = NAN;
    return;
  }
  vtkDataArray* ra = a->GetPointData()->GetArray("Rotation");
  vtkDataArray* rb = b->GetPointData()->GetArray("Rotation");
  vtkDataArray* ma = a->GetPointData()->GetArray("Mask");
  vtkDataArray* mb = b->GetPointData()->GetArray("Mask");
  double sum = 0;
  long long n = 0;
  worst = 0;
  for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v) {
    if (ma->GetComponent(v, 0) == 0 || mb->GetComponent(v, 0) == 0)
      continue;
    double x[9], y[9];
    ra->GetTuple(v, x);
    rb->GetTuple(v, y);
    const Matrix3d M =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(x).transpose() *
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(y);
    double best = -1;
    for (const Matrix3d& G : group)
      best = std::max(best, (M * G).trace());
    const double angle = std::acos(std::max(-1.0, std::min(1.0, (best - 1) / 2))) * 180 / kPi;
    sum += angle;
    worst = std::max(worst, angle);
    ++n;
  }
  mean = n ? sum / n : NAN;
}

struct DomainMesh
{
  std::string name;
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
};

struct Domain
{
  std::string name;
  std::vector<DomainMesh> meshes; // coarse first; the last one is the reference's
  std::vector<Experiment> experiments;
};

double meshVolume(vtkUnstructuredGrid* grid)
{
  const mf::TetMesh mesh = mfvtk::toTetMesh(grid);
  double v = 0;
  for (const auto& t : mesh.tets) {
    const Vector3d& a = mesh.points[static_cast<std::size_t>(t[0])];
    v += std::abs((mesh.points[static_cast<std::size_t>(t[1])] - a)
                    .dot((mesh.points[static_cast<std::size_t>(t[2])] - a)
                           .cross(mesh.points[static_cast<std::size_t>(t[3])] - a))) /
         6;
  }
  return v;
}

/// TetGen's tets of the unit cube (mesh null) or of the boundary surface of `mesh` (the same
/// domain as the shared mesh, another size); maxVolume <= 0: no bound. Null, with a message, on
/// failure.
vtkSmartPointer<vtkUnstructuredGrid> tetgen(vtkUnstructuredGrid* mesh,
                                            double maxVolume,
                                            double radiusEdgeRatio = 1.4)
{
  vtkNew<vtkMFTetrahedralize> tg;
  vtkNew<vtkDataSetSurfaceFilter> surface;
  if (mesh) {
    surface->SetInputData(mesh);
    tg->SetInputConnection(surface->GetOutputPort());
  }
  tg->SetMaxVolume(maxVolume);
  tg->SetRadiusEdgeRatio(radiusEdgeRatio);
  tg->Update();
  if (tg->GetErrorCode() || tg->GetOutput()->GetNumberOfCells() == 0) {
    std::fprintf(stderr, "TetGen failed\n");
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(tg->GetOutput());
  return out;
}

/// The domains of the effect study, three tet-mesh sizes each: the cube (the two TetGen meshes
/// of Testing/Data and a finer one), the ball (the two shared sphere meshes and a TetGen
/// refinement of the finer one's surface), the bunny (the shared mesh between TetGen meshes of its
/// surface: radius-edge bound 2 and no volume bound, the coarsest its surface allows, and a finer
/// one).
std::vector<Domain> effectDomains(const std::string& shared, const std::string& only)
{
  const std::string data = METRICFIELDS_DATA_DIR;
  auto wanted = [&](const char* name) {
    return only.empty() ||
           ("," + only + ",").find(std::string(",") + name + ",") != std::string::npos;
  };
  std::vector<Domain> domains;
  if (wanted("cube"))
    domains.push_back({"cube",
                       {{"cubeS", bench::readMesh(data + "/cubeS.mesh")},
                        {"cubeM", bench::readMesh(data + "/cubeM.mesh")},
                        {"cubeL", tetgen(nullptr, 1e-5)}},
                       {{"layers2d-k10", vtkMFMetricField::PRESET_LAYERS_2D, 10},
                        {"layers2d-k4", vtkMFMetricField::PRESET_LAYERS_2D, 4},
                        {"layers-iso-k10", vtkMFMetricField::PRESET_LAYERS_ISOTROPIC, 10},
                        {"layers-iso-k4", vtkMFMetricField::PRESET_LAYERS_ISOTROPIC, 4}}});
  if (wanted("ball")) {
    const auto r12 = bench::readMesh(shared + "/sphere_r0.12.mesh");
    domains.push_back({"ball",
                       {{"sphere_r0.17", bench::readMesh(shared + "/sphere_r0.17.mesh")},
                        {"sphere_r0.12", r12},
                        {"sphere_fine", r12 ? tetgen(r12, meshVolume(r12) / 30000) : nullptr}},
                       {{"radial-k10", vtkMFMetricField::PRESET_RADIAL, 10}}});
  }
  if (wanted("bunny")) {
    const auto bunny = bench::readMesh(shared + "/bunny.mesh");
    domains.push_back({"bunny",
                       {{"bunny_q2", bunny ? tetgen(bunny, 0, 2.0) : nullptr},
                        {"bunny", bunny},
                        {"bunny_fine", bunny ? tetgen(bunny, meshVolume(bunny) / 30000) : nullptr}},
                       {{"layers-iso-k10", vtkMFMetricField::PRESET_LAYERS_ISOTROPIC, 10}}});
  }
  return domains;
}

/// Per grid depth (the cheap ones first: a cut run still has whole depths), per experiment (those
/// with k = 10 first), mesh and scheme: the run and its angle to the reference (recovered on the
/// domain's finest mesh at the same depth).
void effect(const std::string& out,
            const std::string& shared,
            const std::string& only,
            const std::vector<int>& depths,
            int steps,
            int threads,
            FILE* cost)
{
  FILE* csv = std::fopen((out + "/effect.csv").c_str(), "w");
  std::fprintf(csv,
               "depth,domain,experiment,mesh,tets,scheme,energy,curves,valence3,valence5,"
               "junctions,boundary_ends,interior_ends,length,valence3_length,valence5_length,"
               "mean_angle,max_angle,coefficient_seconds,run_seconds\n");
  const std::vector<Domain> domains = effectDomains(shared, only);
  for (const Domain& d : domains)
    for (const auto& m : d.meshes)
      std::printf("effect mesh %s %s: %lld tets\n",
                  d.name.c_str(),
                  m.name.c_str(),
                  m.mesh ? static_cast<long long>(m.mesh->GetNumberOfCells()) : -1LL);
  for (const int depth : depths) {
    for (int pass = 0; pass < 2; ++pass) {
      for (const Domain& d : domains) {
        if (std::any_of(
              d.meshes.begin(), d.meshes.end(), [](const DomainMesh& m) { return !m.mesh; }))
          continue;
        double bounds[6];
        d.meshes.back().mesh->GetBounds(bounds);
        for (const Experiment& e : d.experiments) {
          if ((e.k == 10) != (pass == 0))
            continue;
          const Run reference = runPipeline(d.meshes.back().mesh,
                                            e,
                                            mf::ConnectionScheme::Recovered,
                                            false,
                                            depth,
                                            bounds,
                                            steps,
                                            threads);
          for (const auto& m : d.meshes) {
            for (int s = 0; s < 5; ++s) {
              const mf::ConnectionScheme scheme = kSchemes[std::min(s, 3)];
              const std::string name =
                s < 4 ? mf::connectionSchemeName(scheme) : "piecewise-constant-edge";
              const bool isReference =
                &m == &d.meshes.back() && scheme == mf::ConnectionScheme::Recovered;
              const Run run =
                isReference ? reference
                            : runPipeline(m.mesh, e, scheme, s == 4, depth, bounds, steps, threads);
              if (!run.ok || !reference.ok) {
                std::printf("effect %d %s %s %s %s: failed\n",
                            depth,
                            d.name.c_str(),
                            e.name,
                            m.name.c_str(),
                            name.c_str());
                continue;
              }
              double mean = 0, worst = 0;
              frameAngles(run.frames, reference.frames, mean, worst);
              const long long tets = m.mesh->GetNumberOfCells();
              char row[768];
              std::snprintf(row,
                            sizeof row,
                            "%d,%s,%s,%s,%lld,%s,%.6g,%d,%d,%d,%d,%d,%d,%.6g,%.6g,%.6g,%.4f,%.4f,"
                            "%.4f,%.4f\n",
                            depth,
                            d.name.c_str(),
                            e.name,
                            m.name.c_str(),
                            tets,
                            name.c_str(),
                            run.energy,
                            run.curves,
                            run.valence3,
                            run.valence5,
                            run.junctions,
                            run.boundaryEnds,
                            run.interiorEnds,
                            run.length,
                            run.valence3Length,
                            run.valence5Length,
                            mean,
                            worst,
                            run.coefficientSeconds,
                            run.runSeconds);
              emit(csv, "effect", row);
              if (cost)
                std::fprintf(cost,
                             "%s,%s,%lld,%d,%s,%.4f\n",
                             e.name,
                             m.name.c_str(),
                             tets,
                             depth,
                             name.c_str(),
                             run.coefficientSeconds);
            }
          }
        }
      }
    }
  }
  std::fclose(csv);
}

/// Coefficient CPU time (all threads) per scheme on cubeM, layers2d k = 10, at depth, best of
/// `repeat` (CPU rather than wall time: on a shared machine the wall time measures the others).
void cost(FILE* csv, int depth, int threads, int repeat)
{
  auto mesh = bench::readMesh(std::string(METRICFIELDS_DATA_DIR) + "/cubeM.mesh");
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputData(mesh);
  metric->SetSourceToPreset();
  metric->SetPreset(vtkMFMetricField::PRESET_LAYERS_2D);
  metric->SetK(10);
  metric->Update();
  for (mf::ConnectionScheme scheme : kSchemes) {
    double best = 1e30;
    for (int r = 0; r < repeat; ++r) {
      vtkNew<vtkMFRotationCoefficients> coefficients;
      coefficients->SetInputData(metric->GetOutput());
      coefficients->SetDepth(depth);
      coefficients->SetScheme(static_cast<int>(scheme));
      bench::applyThreads(coefficients.Get(), threads);
      const double cpu = bench::cpuSeconds();
      coefficients->Update();
      best = std::min(best, bench::cpuSeconds() - cpu);
    }
    std::fprintf(csv,
                 "layers2d-k10,cubeM,%lld,%d,%s,%.4f\n",
                 static_cast<long long>(mesh->GetNumberOfCells()),
                 depth,
                 mf::connectionSchemeName(scheme),
                 best);
    std::printf("cost cubeM depth %d %-18s coefficients %.3f s (best of %d)\n",
                depth,
                mf::connectionSchemeName(scheme),
                best,
                repeat);
    std::fflush(stdout);
  }
}

int usage()
{
  std::fprintf(stderr,
               "usage: benchDiscretisation [--part accuracy|effect|cost|all] [--out DIR] "
               "[--levels L] [--depth D] [--depths D1,D2,...] [--domains cube,ball,bunny] "
               "[--steps N] [--threads N] [--shared-data DIR]\n");
  return 2;
}
} // namespace

int main(int argc, char** argv)
{
  std::string part = "all", out = ".", shared = std::string(METRICFIELDS_DATA_DIR);
  std::string domains;
  std::vector<int> depths = {3, 4, 5};
  int levels = 4, depth = 4, steps = 300, threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (!v)
      return usage();
    ++i;
    if (a == "--part")
      part = v;
    else if (a == "--out")
      out = v;
    else if (a == "--levels")
      levels = std::atoi(v);
    else if (a == "--depth")
      depth = std::atoi(v);
    else if (a == "--depths") {
      depths.clear();
      for (const char* c = v; *c;) {
        char* end = nullptr;
        depths.push_back(static_cast<int>(std::strtol(c, &end, 10)));
        if (end == c || (*end && *end != ','))
          return usage();
        c = *end ? end + 1 : end;
      }
    } else if (a == "--domains")
      domains = v;
    else if (a == "--steps")
      steps = std::atoi(v);
    else if (a == "--threads")
      threads = std::atoi(v);
    else if (a == "--shared-data")
      shared = v;
    else
      return usage();
  }
  const bool depthsOk = !depths.empty() && std::all_of(depths.begin(), depths.end(), [](int d) {
    return d >= 1 && d <= 6;
  });
  if (levels < 1 || levels > 6 || depth < 1 || depth > 6 || !depthsOk || steps < 1 ||
      (part != "all" && part != "accuracy" && part != "effect" && part != "cost"))
    return usage();
  const int threadCount = bench::setUpThreads(threads);
  std::printf("benchDiscretisation: %s, %d threads\n", part.c_str(), threadCount);
  if (part == "all" || part == "accuracy")
    accuracy(out, levels);
  FILE* costCsv = nullptr;
  if (part == "all" || part == "effect" || part == "cost") {
    costCsv = std::fopen((out + "/cost.csv").c_str(), "w");
    std::fprintf(costCsv, "experiment,mesh,tets,depth,scheme,coefficient_seconds\n");
  }
  if (part == "all" || part == "cost")
    cost(costCsv, depth + 1, threads, 2);
  if (part == "all" || part == "effect")
    effect(out, shared, domains, depths, steps, threads, costCsv);
  if (costCsv)
    std::fclose(costCsv);
  std::printf(
    "benchDiscretisation: %.1f s CPU, peak %.0f MiB\n", bench::cpuSeconds(), bench::peakMiB());
  return 0;
}
