#ifndef mfFrameOptimizer_h
#define mfFrameOptimizer_h
// Frame-field optimisation on the voxel grid (MATH.md section 5, SH-FACTS sections 4-6): MBO as in
// Palmer, Bommes and Solomon 2020, read on a voxel grid (mass M = I, stiffness L = the 6-neighbour
// connection Laplacian whose off-diagonal blocks are -D(R_qp)).
//
//  * A frame is a rotation R (frame axes = columns, symmetry R ~ R G on the right); its 9-vector is
//    x = D(R) x_ref. The energy is E = sum over grid edges (q, p) of w_a ||D(R_qp) x_q - x_p||^2,
//    with R(p) = R_qp R(q) for parallel frames; w_a = (h_min / h_a)^2 per axis a (all 1 for cubic
//    voxels, i.e. every depth-d grid over a cube; the weights keep the energy a discretised
//    Dirichlet energy on stretched grids).
//  * One iteration = one backward-Euler heat step (I + tau L) y = x, solved by Jacobi-
//    preconditioned CG warm-started at x (a few iterations; boundary voxels restricted to the
//    affine space of frames aligned with their normal), followed by the projection of every voxel
//    onto the octahedral variety: warm-started Newton from the voxel's previous rotation in the
//    interior, the closed-form aligned projection on the boundary. The backward-Euler step is
//    unconditionally stable for any tau (I + tau L is SPD with eigenvalues >= 1), which is why it
//    is used rather than an explicit step (stable only for tau < 2 / lambda_max = 1/12).
//  * Step schedule. Coarsest level: Palmer's `MBO.m`, tau_s = tauMult / (lambda_1 s^tauExp),
//    s = 1, 2, ... the step number and lambda_1 the smallest nonzero eigenvalue of the level's
//    scalar grid Laplacian (defaults 50 and 3: Palmer's "modified MBO"; tau_1 is a domain-scale
//    step). Every finer level starts from the prolongated coarse field and restarts with
//    tau_s = refineTau / s^tauExp in its own grid units (default 4: a diffusion length of one
//    coarse cell, the scale of the prolongation's 2x2x2 blocks). Continuing Palmer's schedule
//    across levels instead leaves tau far below h^2 on the fine levels, which then never smooth
//    the blocks out (measured: twice the energy of a single-level solve); restarting Palmer's
//    schedule on every level reaches the single-level energy but costs as much as a single-level
//    solve. Measured on the thesis layers (k = 10, depth 5): coarse to fine ends 2 % above the
//    single-level energy at a quarter of the time.
//  * Coarse to fine: the grid is coarsened by 2 per axis while every dimension is even and at
//    least 2 * coarsestSize (and the coarse loop holonomy is at most maxCoarseHolonomy);
//    transports are restricted by composing the fine ones (restrictFrameFieldInput,
//    mfFrameLevels.h). The coarsest level starts from the identity frame (or a seeded random
//    field).
//  * Boundary alignment in the metric (MATH.md section 5): on a boundary voxel one frame axis is
//    parallel to m = A^(-1) n (so that g F_i is parallel to the normal n). The boundary voxels
//    are those whose box the surface crosses, n the normal of the triangle nearest to the voxel
//    centre (mfBoundarySurface.h, BoundaryVoxelOptions for the alternatives). Only a voxel on a
//    classified sharp feature (mfFeatureEdges.h: convex or concave edge, corner) gets a fully fixed
//    frame [e1, e2, e1 x e2], (e1, e2) the two faces' m orthonormalised symmetrically; without a
//    surface, the mask's edges and corners do.
//
// VTK-free; threads through the ParallelFor hook (std::thread by default). Deterministic: every
// reduction sums fixed blocks in a fixed order, so results do not depend on the thread count.
#include "mfBoundarySurface.h"
#include "mfParallel.h"
#include "mfSphericalHarmonics.h"
#include "mfVoxelGrid.h"
#include "mfVoxelLayout.h" // kDefaultCoarsestSize

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace mf {
/// How a voxel is treated by the optimiser.
enum class VoxelKind : unsigned char
{
  Masked = 0,   ///< outside the domain: skipped, identity frame in the output
  Interior = 1, ///< free frame
  Aligned = 2,  ///< boundary: one axis along A^-1 n, free rotation about it
  Fixed = 3     ///< on a sharp feature edge or corner: the frame is determined
};

// ---------------------------------------------------------------------------------------------
// Input and options

/// Everything the optimiser needs at the finest resolution (the layout of the coefficients image
/// of vtkMFRotationCoefficients, decoded).
struct FrameFieldInput
{
  VoxelGrid grid;
  /// 1 where the voxel centre lies in the domain.
  std::vector<unsigned char> mask;
  /// transport[a][v]: unit quaternion of R_qp from voxel q = v to its +a neighbour p = v + e_a
  /// (R(p) = R_qp R(q)); the reverse transport is its conjugate. Read only where both voxels are
  /// inside. Either sign of the quaternion.
  std::array<std::vector<Eigen::Quaterniond>, 3> transport;
  /// pairValid[a][v] = 0: voxels v and v + e_a are not coupled (the segment between the two
  /// centres leaves a non-convex domain; vtkMFRotationCoefficients' `PairValid`). Empty: every
  /// pair of inside voxels is coupled.
  std::array<std::vector<unsigned char>, 3> pairValid;
  /// A = g^(1/2) at the voxel centres (read where inside; SPD).
  std::vector<Eigen::Matrix3d> metricSqrt;
  /// Boundary normals source: a surface (normals at every level from the surface inside each
  /// voxel, fixed frames on its sharp features), or,
  /// when it is empty, maskBoundaryNormals() at every level.
  BoundarySurface surface;
  /// With a surface: which voxels are boundary voxels, and their normal off the features.
  BoundaryVoxelOptions boundary;

  /// The transports and A may be read in place from the caller's arrays instead (the VTK filter
  /// views the coefficients image it holds anyway, which saves a second copy of 168 bytes per
  /// voxel): with transportView[a] set, transport[a] is empty and T_a[v] is (w, x, y, z) at
  /// transportView[a] + 4 v; with metricView set, metricSqrt is empty and A at voxel v is row-major
  /// at metricView + 9 v. The arrays must outlive the optimisation.
  std::array<const double*, 3> transportView{{nullptr, nullptr, nullptr}};
  const double* metricView = nullptr;
  /// Likewise PairValid as the image holds it (3 bytes per voxel, axis a of voxel v at
  /// pairValidView[3 v + a]); pairValid is then empty.
  const unsigned char* pairValidView = nullptr;

  /// T_a[v], from transport or transportView.
  Eigen::Quaterniond transportAt(int a, long long v) const
  {
    if (const double* t = this->transportView[a]) {
      t += 4 * v;
      return Eigen::Quaterniond(t[0], t[1], t[2], t[3]);
    }
    return this->transport[a][static_cast<std::size_t>(v)];
  }
  /// A at voxel v, from metricSqrt or metricView.
  Eigen::Matrix3d metricAt(long long v) const;
  /// Whether voxels v and v + e_a (both inside, v not on the last layer) are coupled.
  bool coupled(int a, long long v) const
  {
    if (this->pairValidView)
      return this->pairValidView[3 * v + a] != 0;
    return this->pairValid[a].empty() || this->pairValid[a][static_cast<std::size_t>(v)] != 0;
  }
  /// Throws mf::InputError naming the first inconsistent size, non-finite or non-unit quaternion
  /// (|1 - |q|| > 1e-6), non-finite or non-SPD metric, or an empty domain (no voxel inside).
  void validate() const;
};

enum class InitialField
{
  Identity, ///< R = I (projected onto the boundary constraints): deterministic and symmetric
  Random    ///< uniformly random rotations from `seed` (Palmer's RandOctahedralField)
};

struct FrameOptimizerOptions
{
  /// Diffusion steps (MBO iterations) per level, at most.
  int maxIterations = 300;
  /// Step schedule of the coarsest level tau_s = tauMult / (lambda_1 s^tauExp); Palmer's
  /// modified MBO: 50, 3. Finer levels: refineTau / s^tauExp (grid units, h = 1).
  double tauMult = 50;
  double tauExp = 3;
  double refineTau = 4;
  /// Early stop of a level: relative energy change |E_s - E_(s-1)| <= tol E_(s-1), or relative
  /// field change ||x_s - x_(s-1)|| <= tol ||x_(s-1)||, or E_s below 1e-14 per edge (the field
  /// is parallel). Palmer's MBO.m uses 1e-5; measured on the thesis layers (k = 10, depth 5,
  /// tet-mesh coefficients) 1e-4 ends within 0.1 % of the 1e-5 energy with the same singular
  /// edges after half the fine-level iterations (the decaying schedule leaves a slow tail).
  double relativeTolerance = 1e-4;
  /// CG of each heat step: at most cgMaxIterations, stop when the preconditioned residual norm
  /// has dropped by cgTolerance relative to the warm start's. MBO projects right after, so the
  /// heat step need not be accurate: 1e-2 gave the same final energy (0.4 % lower) and the same
  /// singular edges as 1e-3 with a third fewer CG iterations (same measurement).
  int cgMaxIterations = 20;
  double cgTolerance = 1e-2;
  /// Coarse to fine: coarsen while all dims are even and >= 2 * coarsestSize and the coarse
  /// grid's largest loop holonomy (maxLoopHolonomy) is at most maxCoarseHolonomy radians. The
  /// default (pi) never stops coarsening for this reason: grids whose loops turn frames by tens
  /// of degrees (the thesis layers at k = 10 below depth 5) discretise the problem coarsely, but
  /// the refinement levels repair it (see the schedule note above); pi / 8 keeps only coarse
  /// levels on which the octahedral matching is unambiguous.
  bool coarseToFine = true;
  int coarsestSize = kDefaultCoarsestSize;
  double maxCoarseHolonomy = 3.14159265358979323846;
  InitialField initialField = InitialField::Identity;
  unsigned long long seed = 1;
  /// A given starting field on the finest grid (one rotation per voxel; empty = none). When set,
  /// only the finest level runs, from this field (projected onto the boundary constraints), with
  /// the refinement schedule refineTau / s^tauExp: a warm restart, or a probe of the local
  /// minimum near a chosen singularity structure.
  std::vector<Eigen::Quaterniond> initialRotation;
  /// Warm-started projection (SH-FACTS s4 via projectOctahedralWarm).
  WarmStartOptions projection;
  /// An interior voxel whose heat-step value y is within projectionSkip |y| / sqrt(20) of its
  /// frame x = D(R) x_ref keeps R without a projection: the gradient g_k = (y - x) . (L_k x) of
  /// <y, D(R) x_ref> at R is then at most projectionSkip |y| (|L_k x|^2 = 20/3 for each of the
  /// three generators) and its Hessian stays negative definite, so with projectionSkip <=
  /// projection.acceptGradient R passes the very test by which the warm projection accepts its
  /// own results. 0: every voxel is projected. The voxels that met the test are counted either
  /// way (FrameFieldLevelReport::settledProjections, at projection.acceptGradient).
  double projectionSkip = 0;
  /// Transports with |vec q| <= identityTolerance are applied as the identity (no D(R) v, the
  /// hot loops' main cost); 0: only exact identities. The segment walk leaves the metric's exact
  /// identities at |vec q| ~ 1e-17..1e-15 (cubeM, 2D analogue, depth 4: 63 % of the pairs, none
  /// between 1e-14 and 1e-10), and 1e-14 (|D(R) - I| <= 8e-14, the round-off of D(R) v itself)
  /// skips them: frames CPU at depth 6 about halved, same energy and singular graph
  /// (benchPipeline --identity-tolerance). Off by default: the field then differs in the last
  /// bits, which MBO carries into visibly different streamlines on the tiny grids (depths 2, 3)
  /// of the rendered baselines.
  double identityTolerance = 0;
  /// Store the work vectors x, r, p, q (36 instead of 72 bytes each per voxel) and the rotations
  /// (16 instead of 32) in single precision; every operation still computes in double (a stored
  /// rotation is renormalised when read) and rounds once when it stores, but the transports
  /// D(R) v of the neighbours' values, which run in float lanes on the stored floats
  /// (applyWignerBatchFloat, mfWignerBatch.h; the sums over them are double); the result is
  /// double.
  /// Off here, so that the kernel's default is its exact double arithmetic (the kernel tests pin
  /// it to 1e-12); vtkMFFrameField and metricfields turn it on by default: the field differs
  /// beyond its last bits, with the same singular graph and the energy within 0.1 % on the
  /// thesis experiments at depths 4-6 (docs/memory.md).
  bool singlePrecision = false;
  /// Threads: the hook if set, else threadParallelFor(threads).
  ParallelFor parallelFor;
  int threads = 0;
  /// Called after every iteration with the overall progress in [0, 1]: non-decreasing, each
  /// level's share in proportion to its size and, within a level, the share of its steps done as
  /// its stopping tests predict them (mfMBOStep.h); 1 at the end. Return false to abort (the
  /// result is then the current field, marked aborted).
  std::function<bool(double)> progress;

  /// Throws mf::InputError naming the first invalid option.
  void validate() const;
};

/// What one level's MBO did (mfMBOStep.h), on the voxel grid and on the octree alike.
struct MBOLevelReport
{
  int iterations = 0;
  int cgIterations = 0;          ///< summed over the level's steps
  long long coldProjections = 0; ///< warm starts that fell back to the seeded projection
  /// interior projections whose start already met the warm acceptance test (skipped when
  /// FrameOptimizerOptions::projectionSkip allows)
  long long settledProjections = 0;
  double initialEnergy = 0; ///< of the level's starting field
  double finalEnergy = 0;
  bool converged = false;       ///< stopped by the tolerance (not by maxIterations)
  double lambda1 = 0;           ///< smallest nonzero eigenvalue of the scalar grid Laplacian
  double seconds = 0;           ///< wall time of the level (setup and iterations)
  double projectionSeconds = 0; ///< of which in the projections
  double heatSeconds = 0;       ///< of which in the heat steps (energy pass and CG)
  /// CPU seconds of the process (std::clock: all its threads) in the projections and in the heat
  /// steps: what the work costs when the machine is shared, where the wall times also count the
  /// other jobs.
  double projectionCpuSeconds = 0;
  double heatCpuSeconds = 0;
};

struct FrameFieldLevelReport : MBOLevelReport
{
  std::array<int, 3> dims{{0, 0, 0}};
};

struct FrameFieldResult
{
  /// Per voxel of the finest grid (identity where masked).
  std::vector<Eigen::Quaterniond> rotation; ///< unit, w >= 0; any representative R G
  std::vector<SH9> sh;                      ///< D(R) x_ref (zero where masked)
  std::vector<double> localEnergy; ///< half the energy of the voxel's incident edges (sums to E)
  std::vector<VoxelKind> kind;
  /// Energy after every iteration, all levels in order (coarse first).
  std::vector<double> energyHistory;
  std::vector<FrameFieldLevelReport> levels; ///< coarse first; the last one is the finest
  double finalEnergy = 0;
  int totalIterations = 0;
  bool aborted = false;
};

/// Runs MBO (coarse to fine). Throws mf::InputError for invalid input or options.
FrameFieldResult optimizeFrameField(const FrameFieldInput& input,
                                    const FrameOptimizerOptions& options = FrameOptimizerOptions());

/// The energy sum_edges w_a ||D(R_qp) x_q - x_p||^2 of given rotations (x = D(R) x_ref), computed
/// independently of the optimiser (for tests and the filter).
double frameFieldEnergy(const FrameFieldInput& input,
                        const std::vector<Eigen::Quaterniond>& rotation);

/// Bytes the optimiser allocates at its peak for a grid of `voxels` voxels (the finest level's
/// work vectors and rotations, in single precision with `singlePrecision`; measured in
/// benchPipeline), so that
/// callers can refuse too large grids before allocating anything.
double frameOptimizerBytes(long long voxels, bool singlePrecision = false);
} // namespace mf

#endif
