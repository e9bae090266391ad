#ifndef mfConnection_h
#define mfConnection_h
// The connection of the metric (MATH.md section 2): the 3x3 matrix W(x) such that parallel
// frames R satisfy dR R^T = [W^T dx]_x (row k of W is the coefficient of dx_k). W solves the
// 9x9 linear system A_x vec(W) = vec(curl A), where vec stacks columns and column i of curl A is
// the curl of column i of A. This file holds the system, the per-tet curl of the piecewise-linear
// metric, and the discretisations of the connection on a tet mesh (mf::Connection).
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace mf {
using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;

/// [v]_x, the matrix with [v]_x u = v x u.
Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& v);

/// The axial vector of the antisymmetric part of m: axialVector([v]_x) = v.
Eigen::Vector3d axialVector(const Eigen::Matrix3d& m);

/// A_x = [[0, -[A^3]_x, [A^2]_x], [[A^3]_x, 0, -[A^1]_x], [-[A^2]_x, [A^1]_x, 0]] (A^i = column i).
/// Its determinant is -2 det(A)^3, so it is invertible whenever A is.
Matrix9d connectionSystemMatrix(const Eigen::Matrix3d& A);

/// vec: the 9-vector stacking the columns of m; unvec is its inverse.
Vector9d vec(const Eigen::Matrix3d& m);
Eigen::Matrix3d unvec(const Vector9d& v);

/// W solving A_x vec(W) = vec(curlA), by a fixed-size 9x9 LU with partial pivoting.
/// A must be invertible (an SPD metric square root always is); no check here, this is the inner
/// loop of the transport.
Eigen::Matrix3d solveConnection(const Eigen::Matrix3d& A, const Eigen::Matrix3d& curlA);

/// The same W in closed form, equal to the LU up to round-off (tested) and much cheaper (a
/// thesis-scheme query takes about 55 ns instead of 410 ns with the LU): in the basis of the
/// columns of A the system becomes D = tr(G) I - G with D = A^T curlA / det(A) and W = A G^T, hence
/// W = A (tr(D)/2 I - D^T). mf::Connection uses this throughout; solveConnection stays the
/// reference that spells out MATH.md's system.
Eigen::Matrix3d solveConnectionClosedForm(const Eigen::Matrix3d& A, const Eigen::Matrix3d& curlA);

/// curl A from the partial derivatives dA[m] = dA/dx_m: column i of the result is the curl of
/// column i of A, i.e. sum_m [e_m]_x dA[m].
Eigen::Matrix3d curlFromDerivatives(const std::array<Eigen::Matrix3d, 3>& dA);

/// The (constant) curl of the linear interpolant of the vertex values A_i over a tet with
/// barycentric gradients g_i (columns of gradLambda): sum_i [g_i]_x A_i.
Eigen::Matrix3d tetCurl(const Eigen::Matrix<double, 3, 4>& gradLambda,
                        const std::array<Eigen::Matrix3d, 4>& vertexA);

/// The four discretisations of the connection on a tet mesh (MATH.md 2, 3; the comparison is
/// docs/discretisation.md).
///   Thesis:            W(x) = solve(A(x), curl_T), A(x) the linear interpolant, curl_T its
///   constant
///                      curl in the tet. W varies inside the tet; first order pointwise.
///   Recovered:         curl_v = volume-weighted mean of curl_T over the tets around vertex v,
///                      W_v = solve(A_v, curl_v), W(x) = linear interpolant of the W_v. Second
///                      order at interior vertices (the curl average is a symmetric gradient
///                      recovery); first order next to the boundary, where a vertex's star is
///                      one-sided.
///   Centroid:          the thesis scheme evaluated at the tet centroid: A frozen at its centroid
///                      value (the mean of the vertex values) and curl_T kept, so
///                      W_T = solve(A(centroid), curl_T) is one constant per tet. Its CLI name was
///                      "constant" (still accepted): it is not a constant metric, its W is the
///                      distributed curl of the linear one.
///   PiecewiseConstant: the metric really is constant per tet (Fang et al. 2023; Regge-like):
///                      A_T from a cell array MetricSqrt, else the mean of the vertex values. W = 0
///                      inside every tet and the connection is the rotation at each crossed face
///                      (mfPiecewiseConstant.h); MeshTransporter composes those instead of
///                      integrating W.
enum class ConnectionScheme
{
  Thesis,
  Recovered,
  Centroid,
  PiecewiseConstant,
  /// The old name of Centroid, kept for source compatibility.
  ConstantMetric = Centroid
};

/// The scheme of every entry point (CLI, filters, ParaView, Python) unless told otherwise: the
/// recovered W gives clean fields on unstructured meshes, where the thesis scheme's per-tet curl
/// scatters (docs/frames-layers2d.md).
constexpr ConnectionScheme kDefaultConnectionScheme = ConnectionScheme::Recovered;

/// Parses the CLI spelling: "thesis", "recovered", "centroid", "piecewise-constant", and the
/// aliases "constant" (= centroid, its old name, so that scripts and stored results keep working)
/// and "regge" (= piecewise-constant); throws InputError.
ConnectionScheme connectionSchemeFromName(const std::string& name);
/// The CLI spelling of a scheme (never an alias).
const char* connectionSchemeName(ConnectionScheme scheme);

/// W on a tet mesh, built once from the mesh and the vertex metric square roots, then queried
/// (thread-safely, const) at points. Everything independent of the query point is precomputed:
/// per-tet barycentric maps and curls, per-tet centroid W, per-vertex recovered W. The object
/// copies what it needs, so the mesh may be destroyed after construction.
class Connection
{
public:
  /// vertexA[v] is A = g^(1/2) at mesh point v (one per mesh point). Each is checked to be finite,
  /// symmetric and positive definite (InputError naming the point otherwise) and symmetrised.
  /// tetA (optional, one per tet, checked the same way) is the per-tet metric of the
  /// PiecewiseConstant scheme; without it that scheme uses the mean of the tet's vertex values.
  /// The other schemes ignore it.
  Connection(const TetMesh& mesh,
             std::vector<Eigen::Matrix3d> vertexA,
             ConnectionScheme scheme,
             std::vector<Eigen::Matrix3d> tetA = {});

  ConnectionScheme scheme() const { return this->Scheme; }
  int numberOfTets() const { return static_cast<int>(this->Tets.size()); }
  int numberOfPoints() const { return static_cast<int>(this->VertexA.size()); }

  /// W at x, a point in the closure of `tet` (not checked: points outside are extrapolated
  /// linearly, which the callers' exact walk never asks for). Zero for PiecewiseConstant, whose
  /// connection lives on the faces (tetMetricSqrt()).
  Eigen::Matrix3d W(int tet, const Eigen::Vector3d& x) const
  {
    return this->WBarycentric(tet, this->barycentric(tet, x));
  }
  /// W at the point with barycentric coordinates lambda (summing to 1) in `tet`.
  Eigen::Matrix3d WBarycentric(int tet, const Eigen::Vector4d& lambda) const;

  /// Barycentric coordinates of x in `tet` (vertex order of the normalised mesh).
  Eigen::Vector4d barycentric(int tet, const Eigen::Vector3d& x) const;

  /// The metric the scheme uses at x: the linear interpolant (Thesis, Recovered), the tet's
  /// centroid value (Centroid) or the tet's value (PiecewiseConstant).
  Eigen::Matrix3d metricSqrt(int tet, const Eigen::Vector3d& x) const;

  /// Per tet: the constant curl of the piecewise-linear A.
  const std::vector<Eigen::Matrix3d>& tetCurls() const { return this->TetCurl; }
  /// Per tet: W at the centroid under this object's scheme (for Thesis and Centroid both
  /// solve(A(centroid), curl_T); for Recovered the mean of the four vertex W; zero for
  /// PiecewiseConstant).
  const std::vector<Eigen::Matrix3d>& centroidW() const { return this->CentroidW; }
  /// Per point: the vertex-recovered W (computed for every scheme; zero at points no tet uses).
  const std::vector<Eigen::Matrix3d>& recoveredVertexW() const { return this->VertexW; }
  /// Per tet: the constant metric square root of the PiecewiseConstant scheme (empty otherwise).
  const std::vector<Eigen::Matrix3d>& tetMetricSqrt() const { return this->TetA; }

private:
  struct TetData
  {
    std::array<int, 4> v;
    Eigen::Vector3d origin;   // vertex 0
    Eigen::Matrix3d toLambda; // rows: gradients of lambda_1..3, so lambda_k = row_k . (x - origin)
  };

  ConnectionScheme Scheme;
  std::vector<TetData> Tets;
  std::vector<Eigen::Matrix3d> VertexA;
  std::vector<Eigen::Matrix3d> TetCurl;
  std::vector<Eigen::Matrix3d> CentroidW;
  std::vector<Eigen::Matrix3d> VertexW;
  std::vector<Eigen::Matrix3d> TetA;
};
} // namespace mf

#endif
