#ifndef mfOctreeOptimizer_h
#define mfOctreeOptimizer_h
// Frame-field optimisation on the leaves of an octree (docs/adaptive.md): the MBO of the voxel
// grid (mfFrameOptimizer.h, MATH.md section 5, SH-FACTS section 6) with the finite-volume
// connection Laplacian of the leaves.
//
//  * Energy E = sum over faces f = (q, p) of w_f ||D(R_qp) x_q - x_p||^2 with w_f = area_f /
//    (distance_f h) (the two-point flux of the face, mfOctree.h: contact area over the normal
//    distance of the centres), and mass m_v = volume_v / h^3, in units of h = the smallest edge of
//    the cut's finest cubes. On a uniform tree of cubes this is the voxel optimiser's energy
//    and system exactly (w = 1, m = 1).
//  * One iteration: one backward-Euler heat step (M + tau L) y = M x by Jacobi-preconditioned CG
//    warm-started at x, boundary leaves restricted to their aligned affine space, then the
//    projection of every leaf (warm-started Newton inside, the closed form on the boundary).
//  * Boundary leaves: those whose faces are not covered by inside neighbours (the box boundary, a
//    masked neighbour or a pair whose segment leaves the domain); their normals come from the
//    surface by the voxels' rule (blendedBoundaryNormals, mfBoundarySurface.h: the features in
//    the leaf's cube, else the area-weighted mean within maxNormalBlend of the nearest triangle's
//    normal; that normal where the surface misses the cube) or, without a surface, from the
//    uncovered face directions; the constraint is the voxel grid's (boundaryConstraint,
//    mfFrameLevels.h).
//  * Coarse to fine over the cuts of the tree: the first cut with a leaf inside the domain (from
//    the coarsest uniform one; a thin part can lie between a coarse cut's centres) is uniform on
//    its inside leaves and runs Palmer's schedule tau_s = tauMult / (lambda_1 s^tauExp)
//    (lambda_1 of its scalar grid Laplacian, mfLaplacianSpectrum.h); every finer cut starts from
//    the coarser field (each leaf takes the frame of the coarse leaf that contains it, or of a
//    coarse inside neighbour where that one is outside the domain) and runs refineTau / s^tauExp.
//    Each cut has its own coefficients (mfOctreeCoefficients.h: the exact walk between its own
//    centres).
#include "mfBoundarySurface.h"
#include "mfConnection.h"
#include "mfFrameOptimizer.h"
#include "mfOctree.h"
#include "mfOctreeCoefficients.h"

#include <Eigen/Geometry>

#include <vector>

namespace mf {
/// One cut to solve (all must outlive the call). surface: null or empty = normals from the
/// uncovered faces.
struct OctreeLevelInput
{
  const Octree* tree = nullptr;
  const OctreeLeaves* leaves = nullptr;
  const OctreeCoefficients* coefficients = nullptr;
  const BoundarySurface* surface = nullptr;
  /// Off the features: BoundaryVoxelOptions::maxBlend, in [0, 90] degrees.
  double maxNormalBlend = BoundaryVoxelOptions().maxBlend;
};

/// One cut's MBO (MBOLevelReport: lambda1 on the first solved cut only, seconds = the cut's
/// solve).
struct OctreeLevelReport : MBOLevelReport
{
  int cutLevel = 0;
  long long leaves = 0;
  long long insideLeaves = 0;
  long long boundaryLeaves = 0;
  long long faces = 0;
  double coefficientSeconds = 0; ///< wall time of the cut's coefficients
};

/// A frame field on the leaves of a cut.
struct OctreeFrameField
{
  std::vector<Eigen::Quaterniond> rotation; ///< per leaf, unit, w >= 0 (identity where masked)
  std::vector<SH9> sh;                      ///< D(R) x_ref (zero where masked)
  std::vector<VoxelKind> kind;
  std::vector<double> localEnergy; ///< half the energy of the leaf's faces (sums to E)
  std::vector<double> energyHistory;
  double finalEnergy = 0;
  bool aborted = false;
};

/// MBO on one cut from `start` (one rotation per leaf; empty: identity), Palmer's schedule when
/// `palmer` (the cut must then be uniform), else refineTau / s^tauExp. Fills *report if given.
/// Throws mf::InputError for inconsistent input or invalid options.
OctreeFrameField optimizeOctreeLevel(const OctreeLevelInput& input,
                                     const FrameOptimizerOptions& options,
                                     const std::vector<Eigen::Quaterniond>& start,
                                     bool palmer,
                                     OctreeLevelReport* report = nullptr);

/// E = sum_f w_f ||D(R_qp) x_q - x_p||^2 of given leaf rotations (for tests).
double octreeFrameFieldEnergy(const OctreeLevelInput& input,
                              const std::vector<Eigen::Quaterniond>& rotation);

/// The start of the cut `leaves` from the solved field of the next coarser cut (coarseRot, one per
/// leaf of coarseLeaves): a leaf kept from it keeps its frame; a child of a coarse leaf takes its
/// parent's frame moved by the half-steps of the transports to its siblings (`coefficients` of
/// this cut; the parent's centre lies midway between two siblings), averaged over the axis orders
/// as the voxel prolongation does (mfFrameLevels.h). A sibling pair without a valid transport
/// contributes no step.
std::vector<Eigen::Quaterniond> prolongateOctreeCut(
  const Octree& tree,
  const OctreeLeaves& leaves,
  const OctreeCoefficients& coefficients,
  const OctreeLeaves& coarseLeaves,
  const std::vector<Eigen::Quaterniond>& coarseRot);

/// The whole adaptive solve: the cuts coarsestLevel .. tree.maxLevel(), coefficients and MBO on
/// each, coarse to fine (coarsestLevel is lowered to the tree's coarsest leaf level, so that the
/// first cut is uniform; cuts without a leaf inside are skipped until the first that has one,
/// and levels lists the solved ones). maxNormalBlend: OctreeLevelInput::maxNormalBlend.
struct OctreeSolve
{
  OctreeLeaves leaves;                   ///< the finest cut (the tree's leaves)
  OctreeCoefficients coefficients;       ///< of the finest cut
  OctreeFrameField field;                ///< on the finest cut
  std::vector<OctreeLevelReport> levels; ///< coarse first
};
OctreeSolve solveOctreeFrameField(const TetMesh& mesh,
                                  const Connection& connection,
                                  const Octree& tree,
                                  const BoundarySurface* surface,
                                  const RotationCoefficientOptions& coefficientOptions,
                                  const FrameOptimizerOptions& options,
                                  int coarsestLevel = 3,
                                  double maxNormalBlend = BoundaryVoxelOptions().maxBlend);
} // namespace mf

#endif
