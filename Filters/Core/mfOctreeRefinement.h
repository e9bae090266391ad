#ifndef mfOctreeRefinement_h
#define mfOctreeRefinement_h
// Where the octree is refined (docs/adaptive.md): criteria a user chooses and combines (a node is
// split when any chosen criterion asks for it), followed by the 2:1 balance.
//
//  * base: every node below minimumLevel (the coarse uniform interior);
//  * boundary: nodes whose cube may meet the boundary surface (distance from the centre to the
//    nearest triangle at most the half diagonal plus boundaryBand cube sizes), to boundaryLevel;
//  * metric: nodes where |grad A| h / |A| (central differences of A over the cube, Frobenius
//    norms, A at the centre) exceeds metricThreshold, to metricLevel;
//  * holonomy: nodes where the loop holonomy around one of the cube's faces (the transports along
//    its four edges, the same exact walk as the coefficients) turns by more than
//    holonomyThreshold radians, to holonomyLevel: the curvature the octahedral matching of a loop
//    of that size has to absorb (it resolves less than 45 degrees);
//  * singular curves: nodes within singularBand cube sizes (plus the half diagonal) of a point of
//    the singular curves of a coarser solve, to singularLevel (coarse solve, refine, solve again).
#include "mfBoundarySurface.h"
#include "mfConnection.h"
#include "mfOctree.h"
#include "mfParallel.h"
#include "mfTetMesh.h"
#include "mfTransport.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace mf {
class MeshTransporterPool;

struct OctreeRefinementOptions
{
  int minimumLevel = 1;
  /// -1: off. The levels are capped at the tree's maxLevel.
  int boundaryLevel = -1;
  double boundaryBand = 0;
  int metricLevel = -1;
  double metricThreshold = 0.1;
  int holonomyLevel = -1;
  double holonomyThreshold = 0.1; ///< radians
  int singularLevel = -1;
  double singularBand = 1;
  /// Points on the singular curves (world coordinates), e.g. the smoothed polylines resampled at
  /// the finest cube size.
  std::vector<Eigen::Vector3d> singularPoints;

  /// Throws mf::InputError naming the first invalid option.
  void validate() const;
};

/// What refineOctree needs: the boundary surface for the boundary criterion, the mesh and its
/// connection for the metric and holonomy criteria (either may be null when its criterion is
/// off), the transport settings of the holonomy criterion.
struct OctreeRefinementInput
{
  const BoundarySurface* surface = nullptr;
  const TetMesh* mesh = nullptr;
  const Connection* connection = nullptr;
  TransportSettings transport;
};

/// |grad A| h / |A| over the cube of node n (0 where A cannot be evaluated: centre outside).
double metricVariation(const Octree& tree,
                       int node,
                       const TetMesh& mesh,
                       const Connection& connection);

/// The largest rotation angle (radians) of the loop holonomy around the six faces of node n's
/// cube: for each face the transports along its four edges in turn (R(p) = R_qp R(q)), composed.
/// A face with an edge that leaves the domain is skipped; 0 when none is usable.
double cubeFaceHolonomy(const Octree& tree, int node, MeshTransporter& transporter);

/// The chosen criteria on one tree, node by node: what refineOctree splits by, and what the leaf
/// estimate (mfOctreeEstimate.h) counts with. Thread-safe: firing() may run concurrently.
class OctreeCriteria
{
public:
  enum Criterion : unsigned
  {
    Base = 1u,
    Boundary = 2u,
    Metric = 4u,
    Holonomy = 8u,
    Singular = 16u
  };
  /// Validates the options; throws mf::InputError when a chosen criterion lacks its input. Keeps
  /// references to the tree, the options and the input.
  OctreeCriteria(const Octree& tree,
                 const OctreeRefinementOptions& options,
                 const OctreeRefinementInput& input);
  ~OctreeCriteria();
  OctreeCriteria(const OctreeCriteria&) = delete;
  OctreeCriteria& operator=(const OctreeCriteria&) = delete;

  /// The criteria that ask for node n to be split (bits of Criterion; 0: none). With all = false
  /// only the first that does (in the order of the enum), which is enough to decide a split.
  unsigned firing(int n, bool all) const;

private:
  struct Buckets;
  const Octree& Tree;
  const OctreeRefinementOptions& Options;
  const OctreeRefinementInput& Input;
  std::unique_ptr<MeshTransporterPool> Transporters;
  std::unique_ptr<Buckets> SingularPoints;
};

/// Refines `tree` by the chosen criteria, then balances it. Throws mf::InputError when a chosen
/// criterion lacks its input.
void refineOctree(Octree& tree,
                  const OctreeRefinementOptions& options,
                  const OctreeRefinementInput& input,
                  const ParallelFor& parallelFor = {});
} // namespace mf

#endif
