#ifndef mfMetricCurvature_h
#define mfMetricCurvature_h
// The curvature of a metric as the frames feel it: the holonomy of small loops. Transporting a
// frame around a closed loop turns it by a rotation; for a small planar loop of area a with unit
// normal n that rotation vector is a * Omega(n) + O(a^(3/2)), Omega the curvature 2-form of the
// connection. A flat metric (g = J^T J of a map) has no holonomy and lets the frame field be
// smooth; where the holonomy is large the optimiser has to pay twist or place singular curves
// (docs/frames-layers2d.md: each singular line absorbs a quarter turn of it). So this map shows,
// before optimising, where a metric will force singular curves.
//
// Per tet, three small squares around the centroid, one per coordinate plane (side half the
// inradius: the centroid is at least half the inradius from every face, so each square lies
// inside the tet), are traversed counter-clockwise seen from +e_k with the transport of
// mfTransport (fixed eight trapezoid sub-steps per side: the loops are small, and a fixed rule
// keeps the cost predictable). Column k of the result is the loop's rotation vector divided by
// its area, in radians per unit area: for the 2D analogue (A = diag(h(z), 1, h(z))) its y
// component in column 1 is K h^2, the Gaussian curvature times the area factor, and integrating it
// over a region gives the region's total curvature (Gauss-Bonnet; the check is in the tests).
#include "mfConnection.h"
#include "mfParallel.h"
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <vector>

namespace mf {
/// Per tet: column k = holonomy rotation vector per unit area of a small loop in the plane normal
/// to e_k. The connection must be built on the same mesh. Use the Recovered scheme: its W is
/// continuous, so all of its curvature is inside the tets (the Gauss-Bonnet test holds to 5 %);
/// the per-tet schemes (Thesis, Centroid) put part of it in the jumps of W across faces,
/// which loops inside one tet cannot see.
std::vector<Eigen::Matrix3d> tetCurvature(const TetMesh& mesh,
                                          const Connection& connection,
                                          const ParallelFor& parallelFor = threadParallelFor());

/// The scalar curvature magnitude of a tetCurvature() entry: its Frobenius norm (radians per unit
/// area, independent of the orientation of the coordinate axes).
inline double curvatureMagnitude(const Eigen::Matrix3d& curvature)
{
  return curvature.norm();
}

/// The rotation vector (axis times angle in [0, pi]) of a rotation matrix.
Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R);
} // namespace mf

#endif
