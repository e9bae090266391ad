#ifndef mfPredicates_h
#define mfPredicates_h
// Exact orientation predicates (Shewchuk's adaptive orient3d as exported by TetGen 1.5).
// Every combinatorial decision in MetricFields goes through these functions.
#include <Eigen/Core>

namespace mf {
/// Sign convention of MetricFields (the usual right-handed one, opposite to Shewchuk's):
/// orient3d(a, b, c, d) > 0 iff d lies on the side of the plane (a, b, c) into which the normal
/// (b - a) x (c - a) points, i.e. iff (a, b, c, d) is a positively oriented VTK tetrahedron.
/// The result is exact in sign (adaptive arithmetic); its magnitude is 6 * signed volume, rounded.
double orient3d(const Eigen::Vector3d& a,
                const Eigen::Vector3d& b,
                const Eigen::Vector3d& c,
                const Eigen::Vector3d& d);

/// Exact sign of orient3d: -1, 0 or +1.
int orient3dSign(const Eigen::Vector3d& a,
                 const Eigen::Vector3d& b,
                 const Eigen::Vector3d& c,
                 const Eigen::Vector3d& d);

/// Initialises the predicates (thread-safe, idempotent). Called automatically by orient3d; exposed
/// so that benchmarks can keep the one-time cost out of their timings.
void initializePredicates();
} // namespace mf

#endif
