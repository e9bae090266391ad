#ifndef mfFrameLevels_h
#define mfFrameLevels_h
// The coarse-to-fine hierarchy of the frame optimiser (mfFrameOptimizer.h): restriction of the
// input to coarser grids, the per-level solver data (links, kinds, boundary constraints) and the
// prolongation of a coarse field to the next finer level. The transports are not cached as
// Wigner matrices: the hot loops apply D(R) on the fly from the input's quaternions (32 bytes per
// pair, already in memory, instead of 192 bytes of cached phases; measured in benchPipeline). The
// MBO iteration itself lives in mfMBOStep.h; FrameLevel's members are plain data so that
// its hot loops read them directly.
#include "mfFrameOptimizer.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace mf {
/// One level coarser: dims / 2 (all must be even), mask = any child inside, A = mean over the
/// inside children, transports composed along the fine grid (sqrt(T_2I+2) T_2I+1 sqrt(T_2I) for
/// the coarse centres 2I+1/2 -> 2I+5/2 in fine units, averaged over the 4 fine rows that surround
/// the coarse centre line; rows with a missing fine voxel are skipped, and a coarse edge with no
/// usable row gets no coupling: its transport is set to NaN and pairValid to 0). The surface is
/// shared.
FrameFieldInput restrictFrameFieldInput(const FrameFieldInput& fine);

/// The largest rotation angle (radians, in [0, pi]) of the transport around one grid square
/// a -> b -> c -> d -> a with all four pairs coupled: H = R_da R_cd R_bc R_ab. 0 for flat metrics.
double maxLoopHolonomy(const FrameFieldInput& input);

/// Whether the optimiser applies a (unit) transport quaternion as the identity, without a D(R) v:
/// |vec q|^2 <= tolerance2 (FrameOptimizerOptions::identityTolerance squared); 0: exactly.
inline bool isIdentityTransport(const Eigen::Quaterniond& q, double tolerance2)
{
  if (tolerance2 > 0)
    return q.vec().squaredNorm() <= tolerance2;
  return q.x() == 0 && q.y() == 0 && q.z() == 0;
}

/// The index of each constrained voxel's record (its aligned projector or fixed frame) without
/// an int per voxel: a bit per voxel and a count per 64 voxels (0.19 bytes per voxel instead of
/// 4), plus the record index of each constrained voxel (about 5 % of a depth-6 cube).
class ConstraintIndex
{
public:
  /// n voxels, none constrained.
  void reset(long long n);
  /// Marks voxel v (ascending over the calls) as constrained with record `record`.
  void add(long long v, int record);
  /// The record of constrained voxel v.
  int operator[](long long v) const
  {
    const std::size_t w = static_cast<std::size_t>(v >> 6);
    const std::uint64_t below = this->Bits[w] & ((std::uint64_t(1) << (v & 63)) - 1);
    return this->Record[this->Before[w] + static_cast<std::size_t>(__builtin_popcountll(below))];
  }

private:
  std::vector<std::uint64_t> Bits;
  std::vector<std::uint32_t> Before; // constrained voxels in the words before
  std::vector<int> Record;
  std::size_t Filled = 0; // words whose Before is set
};

/// The constraint of a frame with metric A and boundary normals bn: Interior without a normal;
/// Aligned with one axis along m = A^-1 n (normalised) for one normal; Fixed, [e1, e2, e1 x e2]
/// with (e1, e2) = orthonormalPair(m1, m2), for two or more (the sources give two only on sharp
/// features, mfBoundarySurface.h).
struct BoundaryConstraint
{
  VoxelKind kind = VoxelKind::Interior;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< m1 (Aligned, Fixed)
  Eigen::Quaterniond fixed = Eigen::Quaterniond::Identity(); ///< the frame (Fixed)
};
BoundaryConstraint boundaryConstraint(const Eigen::Matrix3d& A, const BoundaryNormals& bn);

/// The records of a level's constrained frames (voxels or octree leaves): an aligned projector
/// per aligned one, the frame per fixed one, each found by the index add() returned.
struct ConstraintRecords
{
  std::vector<AlignedProjector> aligned;
  std::vector<Eigen::Quaterniond> fixed;

  void clear();
  /// Stores the record of c (Aligned or Fixed) and returns its index.
  int add(const BoundaryConstraint& c);
  /// The frame after constraint `kind` (Aligned or Fixed) with record `index`: the aligned
  /// projection of x, or the fixed frame.
  void apply(VoxelKind kind, int index, Eigen::Quaterniond& rot, SH9& x) const;
};

/// One level of the solver.
struct FrameLevel
{
  const FrameFieldInput* in = nullptr; // the finest input, or owned (coarse levels)
  FrameFieldInput owned;
  std::vector<std::uint8_t> links; // neighbour bits (mfVoxelGrid.h)
  std::vector<VoxelKind> kind;
  std::array<double, 3> weight{{1, 1, 1}};
  double identityTolerance2 = 0; // isIdentityTransport()
  // Constraints: cIndex[v] is the record of a constrained voxel v.
  ConstraintIndex cIndex;
  ConstraintRecords constraints;
  long long linkCount = 0;
  long long boundaryCount = 0;

  const VoxelGrid& grid() const { return this->in->grid; }
  long long size() const { return this->in->grid.voxelCount(); }
  bool inside(long long v) const { return this->in->mask[static_cast<std::size_t>(v)] != 0; }
  /// The sum of the weights of v's links (from the link bits, not stored: 8 bytes per voxel),
  /// added in the order of a sweep over the links (-z, -y, -x, +x, +y, +z).
  double degree(long long v) const
  {
    const std::uint8_t l = this->links[static_cast<std::size_t>(v)];
    double d = 0;
    for (int a = 2; a >= 0; --a)
      if (minusLink(l, a))
        d += this->weight[a];
    for (int a = 0; a < 3; ++a)
      if (plusLink(l, a))
        d += this->weight[a];
    return d;
  }
  /// Every voxel's degree (for the spectrum of the coarsest level).
  std::vector<double> degrees() const;
};

/// The levels, coarse first (the last one reads the finest input), and how many of the finest
/// ones resolve the connection (coarser ones only give lambda_1; see FrameOptimizerOptions).
struct FrameHierarchy
{
  std::vector<std::unique_ptr<FrameLevel>> levels;
  int resolvedDepth = 0;
};

/// Coarsens `input` while options.coarsestSize and options.maxCoarseHolonomy allow. Built even
/// without coarse to fine: the coarsest level gives lambda_1 cheaply.
FrameHierarchy buildFrameHierarchy(const FrameFieldInput& input,
                                   const FrameOptimizerOptions& options);

/// Links (both voxels inside, transport finite) and weights. Sequential: cheap next to one MBO
/// step.
void setupLinks(FrameLevel& level);

/// Kinds and boundary constraints from the voxels' normals (one per voxel of the level).
void setupConstraints(FrameLevel& level, const std::vector<BoundaryNormals>& normals);

/// The frame of voxel v after the constraints: aligned projection or the fixed frame (interior
/// voxels unchanged).
void applyConstraint(const FrameLevel& level, long long v, Eigen::Quaterniond& rot, SH9& x);

/// The move from a parent cell's centre to a child's by the half-steps H[a] along the three axes:
/// they do not commute, so their product is averaged over the 6 axis orders (any fixed order
/// breaks the symmetries of the input between axes).
Eigen::Quaterniond halfStepMove(const Eigen::Quaterniond (&H)[3]);

/// The starting field of `fine` from the solved field of the next coarser level: each fine voxel
/// takes its parent's frame, moved by the half-steps of the fine transports from the parent
/// centre to its own, then the constraints.
void prolongate(const FrameLevel& coarse,
                const std::vector<Eigen::Quaterniond>& coarseRot,
                const FrameLevel& fine,
                std::vector<Eigen::Quaterniond>& rot,
                std::vector<SH9>& x,
                const BlockLoop& blocks);
} // namespace mf

#endif
