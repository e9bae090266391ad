#include "mfMetricDesign.h"

#include "mfError.h"
#include "mfMetric.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <sstream>

namespace mf {
namespace {
using SparseMatrix = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

// The six independent components of a symmetric matrix (XX, YY, ZZ, XY, YZ, XZ) and back.
using Vector6d = Eigen::Matrix<double, 6, 1>;
Vector6d components(const Eigen::Matrix3d& m)
{
  Vector6d c;
  c << m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(1, 2), m(0, 2);
  return c;
}
Eigen::Matrix3d symmetricFromComponents(const Vector6d& c)
{
  Eigen::Matrix3d m;
  m << c[0], c[3], c[5], c[3], c[1], c[4], c[5], c[4], c[2];
  return m;
}

int findRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

void checkOption(double value, const char* name)
{
  if (!std::isfinite(value) || value < 0.0) {
    std::ostringstream message;
    message << "metric design: " << name << " must be finite and >= 0 (0 turns it off), got "
            << value;
    throw InputError(message.str());
  }
}

// The clamped stiffness weights as a graph Laplacian (diagonal = sum of the row's weights) and
// the lumped vertex volumes.
void assembleLaplacian(const TetMesh& mesh, SparseMatrix& laplacian, std::vector<double>& mass)
{
  const int n = mesh.numberOfPoints();
  std::vector<Triplet> stiffness;
  stiffness.reserve(static_cast<std::size_t>(mesh.numberOfTets()) * 12);
  mass.assign(n, 0.0);
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    const Eigen::Matrix<double, 3, 4> gradients = mesh.barycentricGradients(t);
    const double volume = mesh.volume(t);
    for (int i = 0; i < 4; ++i) {
      mass[mesh.tets[t][i]] += volume / 4.0;
      for (int j = 0; j < 4; ++j) {
        if (i != j) {
          stiffness.emplace_back(
            mesh.tets[t][i], mesh.tets[t][j], volume * gradients.col(i).dot(gradients.col(j)));
        }
      }
    }
  }
  SparseMatrix k(n, n);
  k.setFromTriplets(stiffness.begin(), stiffness.end());
  std::vector<Triplet> entries;
  entries.reserve(static_cast<std::size_t>(k.nonZeros()) + n);
  std::vector<double> diagonal(n, 0.0);
  for (int col = 0; col < k.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(k, col); it; ++it) {
      const double weight = std::max(-it.value(), 0.0);
      if (weight > 0.0) {
        entries.emplace_back(static_cast<int>(it.row()), col, -weight);
        diagonal[col] += weight;
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, diagonal[i]);
  }
  laplacian.resize(n, n);
  laplacian.setFromTriplets(entries.begin(), entries.end());
}

// Edges of the tets as adjacency lists (for the grading).
std::vector<std::vector<int>> vertexNeighbours(const TetMesh& mesh)
{
  std::vector<std::vector<int>> neighbours(mesh.numberOfPoints());
  for (const auto& tet : mesh.tets) {
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        if (i != j) {
          neighbours[tet[i]].push_back(tet[j]);
        }
      }
    }
  }
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return neighbours;
}

double largestEigenvalue(const Eigen::Matrix3d& g)
{
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(g, Eigen::EigenvaluesOnly).eigenvalues()[2];
}

// Makes the metric finer where it grows faster than `grading` allows (see the header), finest
// vertices first so that most vertices are settled by one visit. Returns the number of free
// vertices that changed.
int applyGrading(const TetMesh& mesh,
                 const std::vector<char>& constrained,
                 double grading,
                 std::vector<Eigen::Matrix3d>& metric)
{
  const int n = mesh.numberOfPoints();
  const std::vector<std::vector<int>> neighbours = vertexNeighbours(mesh);
  using Entry = std::pair<double, int>; // (largest eigenvalue of g, vertex): finest first
  std::priority_queue<Entry> queue;
  for (int v = 0; v < n; ++v) {
    if (!neighbours[v].empty()) {
      queue.emplace(largestEigenvalue(metric[v]), v);
    }
  }
  std::vector<char> changed(n, 0);
  // Each accepted change makes g_v strictly finer by a relative 1e-9 in some direction, so the
  // process terminates; the cap guards against pathological slow convergence.
  long long budget = 200LL * n + 1000;
  while (!queue.empty() && budget-- > 0) {
    const int u = queue.top().second;
    queue.pop();
    const Eigen::Matrix3d& gu = metric[u];
    for (const int v : neighbours[u]) {
      if (constrained[v]) {
        continue;
      }
      const Eigen::Vector3d e = mesh.points[v] - mesh.points[u];
      const double growth = 1.0 + grading * std::sqrt(std::max(e.dot(gu * e), 0.0));
      const Eigen::Matrix3d propagated = gu / (growth * growth);
      // g_v already inside the propagated bound unless g_v^-1 propagated has an eigenvalue > 1.
      const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> reduction(
        propagated, metric[v], Eigen::EigenvaluesOnly);
      if (reduction.eigenvalues()[2] <= 1.0 + 1e-9) {
        continue;
      }
      metric[v] = intersectMetrics(metric[v], propagated);
      changed[v] = 1;
      queue.emplace(largestEigenvalue(metric[v]), v);
    }
  }
  return static_cast<int>(std::count(changed.begin(), changed.end(), 1));
}
} // namespace

MetricDesignMode metricDesignModeFromName(const std::string& name)
{
  if (name == "harmonic") {
    return MetricDesignMode::Harmonic;
  }
  if (name == "low-curvature") {
    return MetricDesignMode::LowCurvature;
  }
  throw InputError("unknown metric design '" + name + "' (expected harmonic or low-curvature)");
}

const char* metricDesignModeName(MetricDesignMode mode)
{
  return mode == MetricDesignMode::Harmonic ? "harmonic" : "low-curvature";
}

Eigen::Matrix3d stretchedMetricSqrt(double size, const Eigen::Vector3d& direction, double ratio)
{
  if (!std::isfinite(size) || size <= 0.0) {
    std::ostringstream message;
    message << "size must be finite and > 0, got " << size;
    throw InputError(message.str());
  }
  if (!std::isfinite(ratio) || ratio <= 0.0) {
    std::ostringstream message;
    message << "stretch ratio must be finite and > 0, got " << ratio;
    throw InputError(message.str());
  }
  const double length = direction.norm();
  if (!std::isfinite(length) || length == 0.0) {
    throw InputError("stretch direction must be finite and nonzero");
  }
  const Eigen::Vector3d d = direction / length;
  // Unit metric edges are `size` long across d and ratio * size along it.
  return (Eigen::Matrix3d::Identity() + (1.0 / ratio - 1.0) * d * d.transpose()) / size;
}

int nearestVertex(const TetMesh& mesh, const Eigen::Vector3d& x)
{
  int best = -1;
  double bestDistance = 0.0;
  const auto consider = [&](int v) {
    const double d = (mesh.points[v] - x).squaredNorm();
    if (best < 0 || d < bestDistance || (d == bestDistance && v < best)) {
      best = v;
      bestDistance = d;
    }
  };
  const int tet = mesh.locate(x);
  if (tet >= 0) {
    for (const int v : mesh.tets[tet]) {
      consider(v);
    }
  } else {
    for (int v = 0; v < mesh.numberOfPoints(); ++v) {
      consider(v);
    }
  }
  return best;
}

std::vector<int> boundaryVertices(const TetMesh& mesh)
{
  std::vector<int> vertices;
  vertices.reserve(mesh.boundaryFaces.size() * 3);
  for (const BoundaryFace& face : mesh.boundaryFaces) {
    vertices.insert(vertices.end(), face.vertices.begin(), face.vertices.end());
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

Eigen::Matrix3d logSymmetricPositiveDefinite(const Eigen::Matrix3d& g)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (g + g.transpose()));
  return eigen.eigenvectors() * eigen.eigenvalues().array().log().matrix().asDiagonal() *
         eigen.eigenvectors().transpose();
}

Eigen::Matrix3d expSymmetric(const Eigen::Matrix3d& l)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (l + l.transpose()));
  return eigen.eigenvectors() * eigen.eigenvalues().array().exp().matrix().asDiagonal() *
         eigen.eigenvectors().transpose();
}

Eigen::Matrix3d intersectMetrics(const Eigen::Matrix3d& g1, const Eigen::Matrix3d& g2)
{
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> reduction(g2, g1);
  const Eigen::Matrix3d inverseP = reduction.eigenvectors().inverse();
  const Eigen::Vector3d scale = reduction.eigenvalues().cwiseMax(1.0);
  const Eigen::Matrix3d result = inverseP.transpose() * scale.asDiagonal() * inverseP;
  return 0.5 * (result + result.transpose());
}

MetricDesignResult designMetric(const TetMesh& mesh,
                                const std::vector<MetricConstraint>& constraints,
                                const MetricDesignOptions& options)
{
  checkOption(options.interiorSize, "interior size");
  checkOption(options.transitionLength, "transition length");
  checkOption(options.grading, "grading");
  const int n = mesh.numberOfPoints();
  const bool screened = options.interiorSize > 0.0;
  if (constraints.empty() && !screened) {
    throw InputError("metric design: no constraint and no interior size; give at least one");
  }
  if (n == 0 || mesh.numberOfTets() == 0) {
    throw InputError("metric design: the mesh has no tetrahedra");
  }

  // Constraint values in log space, averaged per vertex.
  std::vector<Vector6d> constraintSum(n, Vector6d::Zero());
  std::vector<int> constraintCount(n, 0);
  for (const MetricConstraint& c : constraints) {
    if (c.vertex < 0 || c.vertex >= n) {
      std::ostringstream message;
      message << "metric design: constraint on vertex " << c.vertex << ", but the mesh has " << n
              << " points";
      throw InputError(message.str());
    }
    const Eigen::Matrix3d a =
      checkSymmetricPositiveDefinite(c.metricSqrt, c.vertex, "constraint MetricSqrt");
    constraintSum[c.vertex] += components(2.0 * logSymmetricPositiveDefinite(a));
    ++constraintCount[c.vertex];
  }

  MetricDesignResult result;
  SparseMatrix laplacian;
  std::vector<double> mass;
  assembleLaplacian(mesh, laplacian, mass);

  // Which points are solved for; unused points get the mean of the constraints.
  std::vector<char> constrained(n, 0);
  std::vector<char> used(n, 0);
  for (const auto& tet : mesh.tets) {
    for (const int v : tet) {
      used[v] = 1;
    }
  }
  std::vector<Vector6d> logMetric(n, Vector6d::Zero());
  Vector6d constraintMean = Vector6d::Zero();
  for (int v = 0; v < n; ++v) {
    if (constraintCount[v] > 0) {
      constrained[v] = 1;
      logMetric[v] = constraintSum[v] / constraintCount[v];
      constraintMean += logMetric[v];
      ++result.constrainedVertices;
    }
  }
  const Vector6d interior =
    screened ? components(-2.0 * std::log(options.interiorSize) * Eigen::Matrix3d::Identity())
             : Vector6d::Zero();
  constraintMean = result.constrainedVertices > 0
                     ? Vector6d(constraintMean / result.constrainedVertices)
                     : interior;

  if (screened) {
    result.transitionLength = options.transitionLength;
    if (result.transitionLength == 0.0) {
      Eigen::AlignedBox3d box;
      for (const Eigen::Vector3d& p : mesh.points) {
        box.extend(p);
      }
      result.transitionLength = 0.1 * box.diagonal().norm();
    }
  } else {
    // Every connected part (through positive weights) needs a constraint.
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    for (int col = 0; col < laplacian.outerSize(); ++col) {
      for (SparseMatrix::InnerIterator it(laplacian, col); it; ++it) {
        if (it.row() != col) {
          parent[findRoot(parent, static_cast<int>(it.row()))] = findRoot(parent, col);
        }
      }
    }
    std::vector<char> rootConstrained(n, 0);
    for (int v = 0; v < n; ++v) {
      if (constrained[v]) {
        rootConstrained[findRoot(parent, v)] = 1;
      }
    }
    for (int v = 0; v < n; ++v) {
      if (used[v] && !rootConstrained[findRoot(parent, v)]) {
        std::ostringstream message;
        message << "metric design: the part of the mesh containing vertex " << v
                << " has no constraint (give one there, or an interior size)";
        throw InputError(message.str());
      }
    }
  }

  // The free unknowns.
  std::vector<int> unknown(n, -1);
  int free = 0;
  for (int v = 0; v < n; ++v) {
    if (!constrained[v] && used[v]) {
      unknown[v] = free++;
    } else if (!used[v]) {
      ++result.unusedVertices;
      if (!constrained[v]) {
        logMetric[v] = constraintMean;
      }
    }
  }

  if (free > 0) {
    SparseMatrix system = laplacian;
    if (options.mode == MetricDesignMode::LowCurvature) {
      Eigen::VectorXd inverseMass(n);
      for (int v = 0; v < n; ++v) {
        inverseMass[v] = mass[v] > 0.0 ? 1.0 / mass[v] : 0.0;
      }
      system = SparseMatrix(laplacian.transpose() * inverseMass.asDiagonal() * laplacian);
    }
    Eigen::VectorXd screening = Eigen::VectorXd::Zero(n);
    if (screened) {
      // The screening term has the units of the smoothness energy: 1/l^2 beside the gradient
      // energy, 1/l^4 beside the squared Laplacian; either way l is the blending length.
      const double l2 = result.transitionLength * result.transitionLength;
      const double weight =
        options.mode == MetricDesignMode::LowCurvature ? 1.0 / (l2 * l2) : 1.0 / l2;
      for (int v = 0; v < n; ++v) {
        screening[v] = mass[v] * weight;
      }
    }
    // Split into the free block and the right-hand side from the constrained values.
    std::vector<Triplet> block;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(free, 6);
    for (int col = 0; col < system.outerSize(); ++col) {
      for (SparseMatrix::InnerIterator it(system, col); it; ++it) {
        const int row = unknown[it.row()];
        if (row < 0) {
          continue;
        }
        if (unknown[col] >= 0) {
          block.emplace_back(row, unknown[col], it.value());
        } else {
          rhs.row(row) -= it.value() * logMetric[col].transpose();
        }
      }
    }
    for (int v = 0; v < n; ++v) {
      if (unknown[v] >= 0 && screening[v] > 0.0) {
        block.emplace_back(unknown[v], unknown[v], screening[v]);
        rhs.row(unknown[v]) += screening[v] * interior.transpose();
      }
    }
    SparseMatrix reduced(free, free);
    reduced.setFromTriplets(block.begin(), block.end());
    const Eigen::SimplicialLDLT<SparseMatrix> solver(reduced);
    if (solver.info() != Eigen::Success) {
      throw InputError("metric design: the interpolation system could not be factorised "
                       "(a part of the mesh without constraints?)");
    }
    const Eigen::MatrixXd solution = solver.solve(rhs);
    for (int v = 0; v < n; ++v) {
      if (unknown[v] >= 0) {
        logMetric[v] = solution.row(unknown[v]).transpose();
      }
    }
  }

  result.metricSqrt.resize(n);
  if (options.grading > 0.0) {
    std::vector<Eigen::Matrix3d> metric(n);
    for (int v = 0; v < n; ++v) {
      metric[v] = expSymmetric(symmetricFromComponents(logMetric[v]));
    }
    result.gradedVertices = applyGrading(mesh, constrained, options.grading, metric);
    for (int v = 0; v < n; ++v) {
      result.metricSqrt[v] = constrained[v]
                               ? expSymmetric(0.5 * symmetricFromComponents(logMetric[v]))
                               : metricSqrt(metric[v]);
    }
  } else {
    for (int v = 0; v < n; ++v) {
      result.metricSqrt[v] = expSymmetric(0.5 * symmetricFromComponents(logMetric[v]));
    }
  }
  for (int v = 0; v < n; ++v) {
    if (!result.metricSqrt[v].allFinite()) {
      std::ostringstream message;
      message << "metric design: the designed metric at vertex " << v
              << " is not finite (constraints too far apart in scale?)";
      throw InputError(message.str());
    }
  }
  return result;
}
} // namespace mf
