#include "mfConnection.h"

#include "mfError.h"
#include "mfMetric.h"
#include "mfPiecewiseConstant.h"

#include <Eigen/LU>

#include <sstream>
#include <string>

namespace mf {
Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& v)
{
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), //
    v.z(), 0.0, -v.x(),    //
    -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Vector3d axialVector(const Eigen::Matrix3d& m)
{
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

Vector9d vec(const Eigen::Matrix3d& m)
{
  return Eigen::Map<const Vector9d>(m.data());
}

Eigen::Matrix3d unvec(const Vector9d& v)
{
  return Eigen::Map<const Eigen::Matrix3d>(v.data());
}

Matrix9d connectionSystemMatrix(const Eigen::Matrix3d& A)
{
  // Block row i expresses curl A^i = W^(i+1) x A^(i+2) - W^(i+2) x A^(i+1) (indices mod 3), the
  // torsion-free condition d(R^T A dx) = 0 written column by column; W^j x A^k = -[A^k]_x W^j.
  Matrix9d M = Matrix9d::Zero();
  const Eigen::Matrix3d c0 = crossMatrix(A.col(0));
  const Eigen::Matrix3d c1 = crossMatrix(A.col(1));
  const Eigen::Matrix3d c2 = crossMatrix(A.col(2));
  M.block<3, 3>(0, 3) = -c2;
  M.block<3, 3>(0, 6) = c1;
  M.block<3, 3>(3, 0) = c2;
  M.block<3, 3>(3, 6) = -c0;
  M.block<3, 3>(6, 0) = -c1;
  M.block<3, 3>(6, 3) = c0;
  return M;
}

Eigen::Matrix3d solveConnection(const Eigen::Matrix3d& A, const Eigen::Matrix3d& curlA)
{
  // Partial pivoting suffices: det(A_x) = -2 det(A)^3 is far from zero for an SPD A, and the
  // fixed size lets Eigen unroll the factorisation without heap allocation.
  const Eigen::PartialPivLU<Matrix9d> lu(connectionSystemMatrix(A));
  return unvec(lu.solve(vec(curlA)));
}

Eigen::Matrix3d solveConnectionClosedForm(const Eigen::Matrix3d& A, const Eigen::Matrix3d& curlA)
{
  // Write W^j = sum_l G_jl A^l (W = A G^T). A cross product of two vectors given in the column
  // basis of A is (A u) x (A v) = det(A) A^(-T) (u x v), so block row i of the system,
  // curl A^i = sum_jk eps_ijk W^j x A^k, becomes d^i = sum_jk eps_ijk g_j x e_k with
  // d^i = A^T curl A^i / det(A) and g_j the rows of G. Componentwise
  // D_mi = sum_ja G_ja sum_k eps_ijk eps_mak = delta_mi tr(G) - G_mi, i.e. D = tr(G) I - G, whose
  // trace gives tr(G) = tr(D) / 2.
  const Eigen::Matrix3d D = A.transpose() * curlA / A.determinant();
  Eigen::Matrix3d G = -D;
  G.diagonal().array() += 0.5 * D.trace();
  return A * G.transpose();
}

Eigen::Matrix3d curlFromDerivatives(const std::array<Eigen::Matrix3d, 3>& dA)
{
  // (curl a)_r = d_(r+1) a_(r+2) - d_(r+2) a_(r+1), applied to every column a of A at once.
  Eigen::Matrix3d c;
  c.row(0) = dA[1].row(2) - dA[2].row(1);
  c.row(1) = dA[2].row(0) - dA[0].row(2);
  c.row(2) = dA[0].row(1) - dA[1].row(0);
  return c;
}

Eigen::Matrix3d tetCurl(const Eigen::Matrix<double, 3, 4>& gradLambda,
                        const std::array<Eigen::Matrix3d, 4>& vertexA)
{
  // curl(lambda_i a) = grad(lambda_i) x a for a constant vector a.
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 4; ++i) {
    c += crossMatrix(gradLambda.col(i)) * vertexA[i];
  }
  return c;
}

ConnectionScheme connectionSchemeFromName(const std::string& name)
{
  if (name == "thesis") {
    return ConnectionScheme::Thesis;
  }
  if (name == "recovered") {
    return ConnectionScheme::Recovered;
  }
  if (name == "centroid" || name == "constant") {
    return ConnectionScheme::Centroid;
  }
  if (name == "piecewise-constant" || name == "regge") {
    return ConnectionScheme::PiecewiseConstant;
  }
  throw InputError("unknown connection scheme '" + name +
                   "' (expected thesis, recovered, centroid or piecewise-constant; constant is "
                   "an alias of centroid, regge of piecewise-constant)");
}

const char* connectionSchemeName(ConnectionScheme scheme)
{
  switch (scheme) {
    case ConnectionScheme::Thesis:
      return "thesis";
    case ConnectionScheme::Recovered:
      return "recovered";
    case ConnectionScheme::Centroid:
      return "centroid";
    case ConnectionScheme::PiecewiseConstant:
      return "piecewise-constant";
  }
  return "unknown";
}

Connection::Connection(const TetMesh& mesh,
                       std::vector<Eigen::Matrix3d> vertexA,
                       ConnectionScheme scheme,
                       std::vector<Eigen::Matrix3d> tetA)
  : Scheme(scheme), VertexA(std::move(vertexA))
{
  const int np = mesh.numberOfPoints();
  const int nt = mesh.numberOfTets();
  if (static_cast<int>(this->VertexA.size()) != np) {
    std::ostringstream msg;
    msg << "connection: " << this->VertexA.size() << " metric values for a mesh of " << np
        << " points";
    throw InputError(msg.str());
  }
  for (int v = 0; v < np; ++v) {
    this->VertexA[v] = checkSymmetricPositiveDefinite(this->VertexA[v], v, "MetricSqrt");
  }
  if (scheme == ConnectionScheme::PiecewiseConstant) {
    if (tetA.empty()) {
      this->TetA = tetMeanMetricSqrt(mesh, this->VertexA);
    } else if (static_cast<int>(tetA.size()) != nt) {
      std::ostringstream msg;
      msg << "connection: " << tetA.size() << " cell metric values for a mesh of " << nt << " tets";
      throw InputError(msg.str());
    } else {
      this->TetA = std::move(tetA);
      for (int t = 0; t < nt; ++t) {
        try {
          this->TetA[t] = checkSymmetricPositiveDefinite(this->TetA[t], -1, "MetricSqrt");
        } catch (const InputError& e) {
          throw InputError("cell " + std::to_string(t) + ": " + e.what());
        }
      }
    }
  }

  this->Tets.resize(nt);
  this->TetCurl.resize(nt);
  this->CentroidW.resize(nt);
  std::vector<Eigen::Matrix3d> curlSum(np, Eigen::Matrix3d::Zero());
  std::vector<double> volumeSum(np, 0.0);
  for (int t = 0; t < nt; ++t) {
    TetData& d = this->Tets[t];
    d.v = mesh.tets[t];
    d.origin = mesh.points[d.v[0]];
    const Eigen::Matrix<double, 3, 4> grads = mesh.barycentricGradients(t);
    d.toLambda = grads.rightCols<3>().transpose();
    const std::array<Eigen::Matrix3d, 4> a = {
      this->VertexA[d.v[0]], this->VertexA[d.v[1]], this->VertexA[d.v[2]], this->VertexA[d.v[3]]};
    this->TetCurl[t] = tetCurl(grads, a);
    const double vol = mesh.volume(t);
    for (int k = 0; k < 4; ++k) {
      curlSum[d.v[k]] += vol * this->TetCurl[t];
      volumeSum[d.v[k]] += vol;
    }
  }

  this->VertexW.assign(np, Eigen::Matrix3d::Zero());
  for (int v = 0; v < np; ++v) {
    if (volumeSum[v] > 0.0) {
      this->VertexW[v] = solveConnectionClosedForm(this->VertexA[v], curlSum[v] / volumeSum[v]);
    }
  }

  for (int t = 0; t < nt; ++t) {
    const std::array<int, 4>& v = this->Tets[t].v;
    if (scheme == ConnectionScheme::PiecewiseConstant) {
      this->CentroidW[t].setZero();
    } else if (scheme == ConnectionScheme::Recovered) {
      this->CentroidW[t] = 0.25 * (this->VertexW[v[0]] + this->VertexW[v[1]] + this->VertexW[v[2]] +
                                   this->VertexW[v[3]]);
    } else {
      const Eigen::Matrix3d centroidA = 0.25 * (this->VertexA[v[0]] + this->VertexA[v[1]] +
                                                this->VertexA[v[2]] + this->VertexA[v[3]]);
      this->CentroidW[t] = solveConnectionClosedForm(centroidA, this->TetCurl[t]);
    }
  }
}

Eigen::Vector4d Connection::barycentric(int tet, const Eigen::Vector3d& x) const
{
  const TetData& d = this->Tets[tet];
  const Eigen::Vector3d l = d.toLambda * (x - d.origin);
  return Eigen::Vector4d(1.0 - l.sum(), l[0], l[1], l[2]);
}

Eigen::Matrix3d Connection::WBarycentric(int tet, const Eigen::Vector4d& lambda) const
{
  const std::array<int, 4>& v = this->Tets[tet].v;
  switch (this->Scheme) {
    case ConnectionScheme::Thesis: {
      const Eigen::Matrix3d a = lambda[0] * this->VertexA[v[0]] + lambda[1] * this->VertexA[v[1]] +
                                lambda[2] * this->VertexA[v[2]] + lambda[3] * this->VertexA[v[3]];
      return solveConnectionClosedForm(a, this->TetCurl[tet]);
    }
    case ConnectionScheme::Recovered:
      return lambda[0] * this->VertexW[v[0]] + lambda[1] * this->VertexW[v[1]] +
             lambda[2] * this->VertexW[v[2]] + lambda[3] * this->VertexW[v[3]];
    case ConnectionScheme::Centroid:
    case ConnectionScheme::PiecewiseConstant:
      return this->CentroidW[tet];
  }
  return Eigen::Matrix3d::Zero();
}

Eigen::Matrix3d Connection::metricSqrt(int tet, const Eigen::Vector3d& x) const
{
  const std::array<int, 4>& v = this->Tets[tet].v;
  if (this->Scheme == ConnectionScheme::PiecewiseConstant) {
    return this->TetA[tet];
  }
  if (this->Scheme == ConnectionScheme::Centroid) {
    return 0.25 *
           (this->VertexA[v[0]] + this->VertexA[v[1]] + this->VertexA[v[2]] + this->VertexA[v[3]]);
  }
  const Eigen::Vector4d l = this->barycentric(tet, x);
  return l[0] * this->VertexA[v[0]] + l[1] * this->VertexA[v[1]] + l[2] * this->VertexA[v[2]] +
         l[3] * this->VertexA[v[3]];
}
} // namespace mf
