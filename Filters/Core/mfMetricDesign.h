#ifndef mfMetricDesign_h
#define mfMetricDesign_h
// Metric design: the metric at every vertex of a tet mesh from a few constraints (sizes or
// tensors at some vertices, on boundary regions, or in the interior), so that a user need not
// give the metric everywhere.
//
// Interpolation is log-Euclidean: L = log g, a symmetric matrix, is interpolated component by
// component and A = g^(1/2) = exp(L / 2). Every result is therefore SPD, whatever the weights.
//
//   Harmonic: L minimises sum over edges w_ij |L_i - L_j|^2 with the constraints as Dirichlet
//     data. w_ij are the P1 stiffness weights (cotangent weights, -K_ij) with the negative ones
//     (obtuse dihedral angles) set to 0: the matrix is then an M-matrix, so every free value is a
//     convex combination of constraint values. Because the largest eigenvalue is convex on
//     symmetric matrices and the smallest concave, the log-eigenvalues obey the maximum principle
//     exactly: they stay within the range of the constraints' log-eigenvalues. On meshes without
//     obtuse dihedral angles (structured Kuhn lattices) the weights are the exact P1 stiffness,
//     which reproduces fields linear in the coordinates.
//   LowCurvature: L minimises sum_i |(K L)_i|^2 / m_i (the squared discrete Laplacian, m_i the
//     lumped vertex volume; natural boundary conditions). The curvature of a metric is second
//     order in log g (for g = e^(2u) I, Ric = -grad^2 u - (lap u) I + du du - |du|^2 I), so
//     penalising second derivatives of L rather than first ones spreads curvature out instead of
//     concentrating it at the constraints; a harmonic interpolant of isolated point constraints
//     in 3D is a spike at each point (Green's function ~ 1/r), the squared-Laplacian one is not
//     (~ r). No maximum principle: values may overshoot the constraints (still SPD).
//
// Interior size: with interiorSize > 0 every vertex is also pulled towards A = I / interiorSize
// with the screening term sum_i m_i / l^2 |L_i - L_interior|^2 (l = transitionLength; m_i / l^4
// in the LowCurvature mode, to match the units of its energy): far from
// the constraints (more than a few l) the size is the interior size, near them it blends into
// the constraints over about l. This is "boundary size 0.02, interior size 0.1".
//
// Grading: with grading G > 0 the designed metric is then made finer where it grows faster than
// G per unit length (the size may grow from h to at most h + G d over a distance d): for each
// edge u -> v the metric g_u propagated to v is (1 + G l_u(e))^-2 g_u, l_u(e) = sqrt(e^T g_u e)
// the edge's length in g_u (for g_u = I / h^2 this is exactly the size h + G |e|), and g_v is
// replaced by its intersection with that (the largest ellipsoid inside both unit balls, by
// simultaneous reduction). Constrained vertices keep their values.
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mf {
/// A = g^(1/2) prescribed at one mesh vertex.
struct MetricConstraint
{
  int vertex = -1;
  Eigen::Matrix3d metricSqrt = Eigen::Matrix3d::Identity();
};

enum class MetricDesignMode
{
  Harmonic,
  LowCurvature
};

/// Parses "harmonic", "low-curvature" (the CLI spelling); throws InputError.
MetricDesignMode metricDesignModeFromName(const std::string& name);
/// The CLI spelling of a mode.
const char* metricDesignModeName(MetricDesignMode mode);

struct MetricDesignOptions
{
  MetricDesignMode mode = MetricDesignMode::Harmonic;
  /// > 0: the size far from the constraints (screening, see above); 0: off.
  double interiorSize = 0.0;
  /// The screening length l; 0 means a tenth of the mesh's bounding-box diagonal.
  double transitionLength = 0.0;
  /// > 0: the largest growth of the size per unit length; 0: off.
  double grading = 0.0;
};

struct MetricDesignResult
{
  std::vector<Eigen::Matrix3d> metricSqrt; ///< A at every mesh point
  int constrainedVertices = 0;             ///< distinct vertices with a constraint
  int unusedVertices = 0;                  ///< points no tet uses (given the constraints' mean)
  int gradedVertices = 0;                  ///< free vertices the grading made finer
  double transitionLength = 0.0;           ///< the screening length used (0 without one)
};

/// A for hexes of edge length `size` that are `ratio` times longer along `direction` (ratio 1:
/// isotropic, I / size). Throws InputError unless size and ratio are finite and > 0 and the
/// direction is finite and nonzero.
Eigen::Matrix3d stretchedMetricSqrt(double size, const Eigen::Vector3d& direction, double ratio);

/// The mesh vertex nearest to x among the four of the tet containing x, or among all vertices
/// when x is outside the domain (ties: the smaller id).
int nearestVertex(const TetMesh& mesh, const Eigen::Vector3d& x);

/// The vertices of the boundary faces, ascending.
std::vector<int> boundaryVertices(const TetMesh& mesh);

/// Designs A at every vertex. Several constraints on one vertex are averaged (log-Euclidean).
/// Throws InputError for a constraint with a bad vertex id or a matrix that is not SPD, for no
/// constraint and no interior size, for options that are not finite or negative, and for a
/// connected part of the mesh that has no constraint while there is no interior size (its values
/// would be undetermined; the message names one of its vertices).
MetricDesignResult designMetric(const TetMesh& mesh,
                                const std::vector<MetricConstraint>& constraints,
                                const MetricDesignOptions& options);

/// log and exp of symmetric matrices by eigen-decomposition (log needs SPD input).
Eigen::Matrix3d logSymmetricPositiveDefinite(const Eigen::Matrix3d& g);
Eigen::Matrix3d expSymmetric(const Eigen::Matrix3d& l);

/// The intersection of two metrics: the SPD matrix whose unit ball is the largest ellipsoid
/// inside both unit balls, P^-T diag(max(1, mu_i)) P^-1 with g2 P = g1 P diag(mu), P^T g1 P = I.
Eigen::Matrix3d intersectMetrics(const Eigen::Matrix3d& g1, const Eigen::Matrix3d& g2);
} // namespace mf

#endif
