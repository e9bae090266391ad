#include "mfPiecewiseConstant.h"

#include "mfPredicates.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>

namespace mf {
namespace {
/// The square root with positive eigenvalues of a 2x2 matrix with positive real eigenvalues
/// (C = G_b^-1 G_a is similar to a symmetric positive definite matrix): with s = sqrt(det C),
/// (C + s I)^2 = (tr C + 2 s) C by Cayley-Hamilton.
Eigen::Matrix2d sqrt2x2(const Eigen::Matrix2d& C)
{
  const double s = std::sqrt(C.determinant());
  const double t = std::sqrt(C.trace() + 2.0 * s);
  return (C + s * Eigen::Matrix2d::Identity()) / t;
}

/// The g-unit normal vector g^-1 n / |.|_g of the plane with Euclidean normal n (A = g^(1/2)).
Eigen::Vector3d unitNormal(const Eigen::Matrix3d& Ainv, const Eigen::Vector3d& n)
{
  const Eigen::Vector3d h = Ainv * n; // |h|^2 = n^T g^-1 n
  return Ainv * h / h.norm();
}

/// The rotation nearest to m in the Frobenius norm (m = U S V^T -> U diag(1, 1, det) V^T).
Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& m)
{
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

bool lexLess(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

int indexIn(const std::vector<int>& v, int x)
{
  const auto it = std::find(v.begin(), v.end(), x);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}
} // namespace

Eigen::Matrix3d faceRotation(const Eigen::Matrix3d& Aa,
                             const Eigen::Matrix3d& Ab,
                             const Eigen::Vector3d& x0,
                             const Eigen::Vector3d& x1,
                             const Eigen::Vector3d& x2,
                             const Eigen::Vector3d& intoB)
{
  Eigen::Matrix<double, 3, 2> T;
  T.col(0) = x1 - x0;
  T.col(1) = x2 - x0;
  Eigen::Vector3d n = T.col(0).cross(T.col(1));
  if (n.dot(intoB) < 0.0) {
    n = -n;
  }
  const Eigen::Matrix3d AaInv = Aa.inverse();
  const Eigen::Matrix3d AbInv = Ab.inverse();
  // Gram matrices of the face basis: G = (A T)^T (A T).
  const Eigen::Matrix<double, 3, 2> AaT = Aa * T, AbT = Ab * T;
  const Eigen::Matrix2d Ga = AaT.transpose() * AaT;
  const Eigen::Matrix2d Gb = AbT.transpose() * AbT;
  const Eigen::Matrix2d U = sqrt2x2(Gb.inverse() * Ga);
  // P [T, nu_a] = [T U, nu_b]; R = Ab P Aa^-1 = [Ab T U, Ab nu_b] [Aa T, Aa nu_a]^-1.
  Eigen::Matrix3d from, to;
  from.leftCols<2>() = AaT;
  from.col(2) = Aa * unitNormal(AaInv, n);
  to.leftCols<2>() = AbT * U;
  to.col(2) = Ab * unitNormal(AbInv, n);
  return to * from.inverse();
}

std::vector<Eigen::Matrix3d> tetMeanMetricSqrt(const TetMesh& mesh,
                                               const std::vector<Eigen::Matrix3d>& vertexA)
{
  std::vector<Eigen::Matrix3d> tetA(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const std::array<int, 4>& v = mesh.tets[t];
    tetA[t] = 0.25 * (vertexA[v[0]] + vertexA[v[1]] + vertexA[v[2]] + vertexA[v[3]]);
  }
  return tetA;
}

std::vector<Eigen::Matrix3d> tetEdgeLengthMetricSqrt(const TetMesh& mesh,
                                                     const std::vector<Eigen::Matrix3d>& vertexA,
                                                     int* fallbacks)
{
  std::vector<Eigen::Matrix3d> tetA = tetMeanMetricSqrt(mesh, vertexA);
  int failed = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const std::array<int, 4>& v = mesh.tets[t];
    auto length2 = [&](int i, int j) {
      const Eigen::Vector3d e = mesh.points[v[j]] - mesh.points[v[i]];
      const Eigen::Matrix3d& a = vertexA[v[i]];
      const Eigen::Matrix3d& b = vertexA[v[j]];
      return 0.5 * ((a * e).squaredNorm() + (b * e).squaredNorm());
    };
    // Gram matrix of the edges from vertex 0: (e_i, e_j) = (l_0i^2 + l_0j^2 - l_ij^2) / 2.
    Eigen::Matrix3d E, gram;
    for (int i = 0; i < 3; ++i) {
      E.col(i) = mesh.points[v[i + 1]] - mesh.points[v[0]];
      gram(i, i) = length2(0, i + 1);
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) {
        gram(i, j) = gram(j, i) = 0.5 * (gram(i, i) + gram(j, j) - length2(i + 1, j + 1));
      }
    }
    const Eigen::Matrix3d Einv = E.inverse();
    const Eigen::Matrix3d g = Einv.transpose() * gram * Einv;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (g + g.transpose()));
    if (es.eigenvalues().minCoeff() > 1e-12 * es.eigenvalues().maxCoeff()) {
      tetA[t] = es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() *
                es.eigenvectors().transpose();
    } else {
      ++failed;
    }
  }
  if (fallbacks) {
    *fallbacks = failed;
  }
  return tetA;
}

std::vector<Eigen::Matrix3d> vertexMeanMetricSqrt(const TetMesh& mesh,
                                                  const std::vector<Eigen::Matrix3d>& tetA)
{
  std::vector<Eigen::Matrix3d> sum(mesh.points.size(), Eigen::Matrix3d::Zero());
  std::vector<double> weight(mesh.points.size(), 0.0);
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    const double vol = mesh.volume(t);
    for (int v : mesh.tets[t]) {
      sum[v] += vol * tetA[t];
      weight[v] += vol;
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v) {
    if (weight[v] > 0.0) {
      sum[v] /= weight[v];
    }
  }
  return sum;
}

PiecewiseConstantTransitions::PiecewiseConstantTransitions(const TetMesh& mesh,
                                                           const std::vector<Eigen::Matrix3d>& tetA)
  : Mesh(&mesh), TetA(&tetA)
{
}

Eigen::Matrix3d PiecewiseConstantTransitions::acrossFace(int a, int k) const
{
  const TetMesh& mesh = *this->Mesh;
  // Computed once per face, from the tet out of which the symbolic direction d points, so that the
  // two directions are exact transposes.
  const bool forward = mesh.faceNormalLexSign(a, k) > 0;
  const int from = forward ? a : mesh.neighbors[a][k];
  const int fromLocal = forward ? k : mesh.neighborLocal[a][k];
  const int to = mesh.neighbors[from][fromLocal];
  const int toLocal = mesh.neighborLocal[from][fromLocal];
  // The face's vertices in lexicographic order of their coordinates, so that the arithmetic does
  // not depend on the vertex order of either cell.
  std::array<Eigen::Vector3d, 3> x;
  for (int i = 0, j = 0; i < 4; ++i) {
    if (i != fromLocal) {
      x[j++] = mesh.vertex(from, i);
    }
  }
  std::sort(x.begin(), x.end(), lexLess);
  const Eigen::Vector3d& apex = mesh.vertex(to, toLocal);
  const Eigen::Vector3d n = (x[1] - x[0]).cross(x[2] - x[0]);
  const Eigen::Vector3d intoB = orient3dSign(x[0], x[1], x[2], apex) > 0 ? n : Eigen::Vector3d(-n);
  const Eigen::Matrix3d R =
    faceRotation((*this->TetA)[from], (*this->TetA)[to], x[0], x[1], x[2], intoB);
  return forward ? R : Eigen::Matrix3d(R.transpose());
}

bool PiecewiseConstantTransitions::transition(int a, int c, Eigen::Matrix3d& R)
{
  if (a == c) {
    R.setIdentity();
    return true;
  }
  const TetMesh& mesh = *this->Mesh;
  std::uint8_t mask = 0;
  int shared = 0;
  for (int k = 0; k < 4; ++k) {
    const std::array<int, 4>& vc = mesh.tets[c];
    if (std::find(vc.begin(), vc.end(), mesh.tets[a][k]) != vc.end()) {
      mask = static_cast<std::uint8_t>(mask | (1u << k));
      ++shared;
    }
  }
  if (shared == 0) {
    return false;
  }
  if (shared == 3) {
    for (int k = 0; k < 4; ++k) {
      if (!(mask & (1u << k)) && mesh.neighbors[a][k] == c) {
        R = this->acrossFace(a, k);
        return true;
      }
    }
    return false;
  }

  // Breadth-first levels in the star of the shared simplex; the sum of the path products and the
  // path count are accumulated level by level (a tet's sum needs only the previous level).
  mesh.incidentTets(a, mask, this->Star);
  const std::size_t n = this->Star.size();
  this->Distance.assign(n, -1);
  this->PathSum.assign(n, Eigen::Matrix3d::Zero());
  this->PathCount.assign(n, 0.0);
  this->Order.clear();
  const int ia = indexIn(this->Star, a);
  const int ic = indexIn(this->Star, c);
  if (ia < 0 || ic < 0) {
    return false;
  }
  this->Distance[ia] = 0;
  this->PathSum[ia].setIdentity();
  this->PathCount[ia] = 1.0;
  this->Order.push_back(ia);
  std::vector<std::pair<int, int>> preds; // (star index of the predecessor, its face to us)
  for (std::size_t head = 0; head < this->Order.size(); ++head) {
    const int i = this->Order[head];
    if (this->Distance[ic] >= 0 && this->Distance[i] >= this->Distance[ic]) {
      break;
    }
    for (int k = 0; k < 4; ++k) {
      const int j = indexIn(this->Star, mesh.neighbors[this->Star[i]][k]);
      if (j >= 0 && this->Distance[j] < 0) {
        this->Distance[j] = this->Distance[i] + 1;
        this->Order.push_back(j);
      }
    }
  }
  if (this->Distance[ic] < 0) {
    return false;
  }
  for (std::size_t head = 1; head < this->Order.size(); ++head) {
    const int j = this->Order[head];
    if (this->Distance[j] > this->Distance[ic]) {
      break;
    }
    const int tj = this->Star[j];
    preds.clear();
    for (int k = 0; k < 4; ++k) {
      const int i = indexIn(this->Star, mesh.neighbors[tj][k]);
      if (i >= 0 && this->Distance[i] == this->Distance[j] - 1) {
        preds.emplace_back(i, mesh.neighborLocal[tj][k]);
      }
    }
    // Summed in the geometric tet order: the result must not depend on cell ids.
    std::sort(
      preds.begin(), preds.end(), [&](const std::pair<int, int>& u, const std::pair<int, int>& v) {
        return mesh.geometricallyPrecedes(this->Star[u.first], this->Star[v.first]);
      });
    for (const auto& p : preds) {
      this->PathSum[j] += this->acrossFace(this->Star[p.first], p.second) * this->PathSum[p.first];
      this->PathCount[j] += this->PathCount[p.first];
    }
  }
  R = this->PathCount[ic] == 1.0 ? this->PathSum[ic]
                                 : nearestRotation(this->PathSum[ic] / this->PathCount[ic]);
  return true;
}
} // namespace mf
