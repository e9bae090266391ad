#include "mfFrameOptimizer.h"

#include "mfError.h"
#include "mfFrameLevels.h"
#include "mfLaplacianSpectrum.h"
#include "mfMBOStep.h"
#include "mfMetric.h"
#include "mfTransportedNeighbours.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace mf {
namespace {
// The voxel grid as an MBO system (mfMBOStep.h): mass 1, the 6-neighbour links of the level
// with D(R_qp) x_q from mfTransportedNeighbours.h (rebuilt on the fly from the input's quaternions,
// 32 bytes per pair instead of 192 bytes of cached Euler phases, four transports at a time).
struct VoxelSystem
{
  const FrameLevel& L;

  long long size() const { return this->L.size(); }
  bool active(long long v) const { return this->L.inside(v); }
  double mass(long long) const { return 1; }
  double degree(long long v) const { return this->L.degree(v); }
  VoxelKind kind(long long v) const { return this->L.kind[static_cast<std::size_t>(v)]; }
  const AlignedProjector& aligned(long long v) const
  {
    return this->L.constraints.aligned[static_cast<std::size_t>(this->L.cIndex[v])];
  }
  SH9 fixedValue(const SH9& y, const Eigen::Quaterniond&) const { return y; }
  long long edges() const { return this->L.linkCount; }
  template<class V, class Body>
  void sweep(const std::vector<V>& x, long long b, long long e, const Body& body) const
  {
    forEachWithNeighbours(this->L, x, b, e, [&](long long v, const TransportedNeighbours<V>& n) {
      body(v, [&](const auto& f) { n.forEach(this->L, v, f); });
    });
  }
};

// Returns the pages of freed blocks to the system: glibc keeps blocks below its (adaptive, up to
// 32 MiB) mmap threshold in the heap after free(), so the coarser levels' vectors would otherwise
// stay resident under the finest level's peak.
void returnFreedMemory()
{
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

void checkFiniteOption(double v, const char* name, bool positive)
{
  if (!std::isfinite(v) || (positive ? !(v > 0) : !(v >= 0))) {
    std::ostringstream msg;
    msg << "frame optimiser: " << name << " must be finite and " << (positive ? "> 0" : ">= 0")
        << ", got " << v;
    throw InputError(msg.str());
  }
}

// ---- the steps of optimizeFrameField ---------------------------------------------------------
// The starting field of the first level solved: the given rotations, random ones or the
// identity, then the boundary constraints.
void initialField(const FrameLevel& L,
                  const FrameOptimizerOptions& opt,
                  std::vector<Eigen::Quaterniond>& rot,
                  std::vector<SH9>& x)
{
  const bool given = !opt.initialRotation.empty();
  SplitMix rng(opt.seed);
  for (long long v = 0; v < L.size(); ++v) {
    if (!L.inside(v))
      continue;
    if (given) {
      const Eigen::Quaterniond& q = opt.initialRotation[static_cast<std::size_t>(v)];
      if (!q.coeffs().allFinite() || !(q.norm() > 0))
        throw InputError("frame optimiser: initialRotation at voxel " + std::to_string(v) +
                         " is zero or not finite");
      rot[v] = canonicalQuaternion(q.normalized());
    } else if (opt.initialField == InitialField::Random)
      rot[v] = randomRotation(rng);
    x[v] = frameSH(rot[v]);
    applyConstraint(L, v, rot[v], x[v]);
  }
}

// Links and boundary constraints of a level about to be solved (normals from the surface, or
// from the mask without one).
void setupLevel(FrameLevel& L, const ParallelFor& pf)
{
  setupLinks(L);
  setupConstraints(
    L,
    L.in->surface.empty()
      ? maskBoundaryNormals(L.grid(), L.in->mask)
      : surfaceBoundaryNormals(L.grid(), L.in->mask, L.in->surface, L.in->boundary, pf));
}

// Frees v's memory (v = {} would not: it assigns an empty initializer list and keeps the
// capacity).
template<class T>
void release(std::vector<T>& v)
{
  std::vector<T>().swap(v);
}

// A level's starting field or rotations (double) into the workspace's precision.
template<class T>
void takeField(std::vector<T>& to, std::vector<T>&& from)
{
  to = std::move(from);
}
template<class T, class D>
void takeField(std::vector<T>& to, std::vector<D>&& from)
{
  to.resize(from.size());
  for (std::size_t v = 0; v < from.size(); ++v)
    store(to[v], from[v]);
  release(from);
}
// The workspace's rotations in double (for the prolongation and the result).
std::vector<Eigen::Quaterniond> doubleRotations(std::vector<Eigen::Quaterniond>&& rot)
{
  return std::move(rot);
}
std::vector<Eigen::Quaterniond> doubleRotations(std::vector<Eigen::Quaternionf>&& rot)
{
  std::vector<Eigen::Quaterniond> out(rot.size());
  for (std::size_t v = 0; v < rot.size(); ++v)
    out[v] = load(rot[v]);
  release(rot);
  return out;
}

// The finest level's field, kinds and energies into the result (identity / zero where masked).

template<class V>
void finishResult(const FrameLevel& F,
                  MBOWork<V>& w,
                  const ParallelFor& pf,
                  FrameFieldResult& result)
{
  BlockLoop blocks(pf, F.size());
  release(w.r); // the heat step's vectors are done: free them before the result allocates
  release(w.p);
  release(w.q);
  result.localEnergy.assign(static_cast<std::size_t>(F.size()), 0.0);
  result.finalEnergy = mboEnergy(VoxelSystem{F}, w.x, blocks, &result.localEnergy);
  result.kind = F.kind;
  result.rotation = doubleRotations(std::move(w.rot));
  if constexpr (std::is_same_v<V, SH9>) {
    result.sh = std::move(w.x);
  } else {
    result.sh.resize(w.x.size());
    for (std::size_t v = 0; v < w.x.size(); ++v)
      result.sh[v] = load(w.x[v]);
    release(w.x);
  }
  for (long long v = 0; v < F.size(); ++v) {
    if (!F.inside(v)) {
      result.rotation[v] = Eigen::Quaterniond::Identity();
      result.sh[v].setZero();
    }
  }
}
// The levels first..finest (coarse to fine) with work vectors of type V, into result.
template<class V>
void solveLevels(FrameHierarchy& hierarchy,
                 int first,
                 double lambdaCoarsest,
                 const FrameOptimizerOptions& opt,
                 const ParallelFor& pf,
                 FrameFieldResult& result)
{
  auto& levels = hierarchy.levels;
  const int finest = static_cast<int>(levels.size()) - 1;
  const bool given = !opt.initialRotation.empty();
  // Progress: each level's share in proportion to its voxels (the work of one of its steps).
  double totalWork = 0, doneWork = 0;
  for (int l = first; l <= finest; ++l)
    totalWork += static_cast<double>(levels[l]->size());

  MBOWork<V> w;
  for (int l = first; l <= finest; ++l) {
    const auto levelStart = std::chrono::steady_clock::now();
    FrameLevel& L = *levels[l];
    const long long n = L.size();
    BlockLoop blocks(pf, n);
    L.identityTolerance2 = opt.identityTolerance * opt.identityTolerance;
    // The coarser level's work vectors go before this level allocates (only its rotations are
    // read by the prolongation), and the levels never solved only gave lambda_1.
    release(w.x);
    release(w.r);
    release(w.p);
    release(w.q);
    if (l == first) {
      for (int c = 0; c < first; ++c)
        levels[c].reset();
    }
    setupLevel(L, pf);
    std::vector<Eigen::Quaterniond> rot(static_cast<std::size_t>(n),
                                        Eigen::Quaterniond::Identity());
    std::vector<SH9> x(static_cast<std::size_t>(n), SH9::Zero());
    if (l == first) {
      initialField(L, opt, rot, x);
    } else {
      prolongate(*levels[l - 1], doubleRotations(std::move(w.rot)), L, rot, x, blocks);
      levels[l - 1].reset(); // a solved level is not read again
    }
    takeField(w.rot, std::move(rot));
    takeField(w.x, std::move(x));
    returnFreedMemory();
    w.r.assign(w.x.size(), V::Zero());
    w.p.assign(w.x.size(), V::Zero());
    w.q.assign(w.x.size(), V::Zero());

    MBOSchedule schedule;
    schedule.palmer = l == first && !given;
    schedule.lambda1 = lambdaCoarsest / std::pow(4.0, l);
    schedule.progressFrom = doneWork / totalWork;
    doneWork += static_cast<double>(n);
    schedule.progressTo = l == finest ? 1.0 : doneWork / totalWork;
    FrameFieldLevelReport rep;
    rep.dims = L.grid().dims;
    rep.lambda1 = schedule.lambda1;
    runMBOLevel(
      VoxelSystem{L}, w, opt, schedule, blocks, rep, result.energyHistory, result.aborted);
    rep.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - levelStart).count();
    result.totalIterations += rep.iterations;
    result.levels.push_back(rep);
  }
  finishResult(*levels[finest], w, pf, result);
}
} // namespace

// ---------------------------------------------------------------------------------------------
Eigen::Matrix3d FrameFieldInput::metricAt(long long v) const
{
  if (this->metricView)
    return matrixFromRowMajor9(this->metricView + 9 * v);
  return this->metricSqrt[static_cast<std::size_t>(v)];
}

void FrameFieldInput::validate() const
{
  const VoxelGrid& g = this->grid;
  for (int a = 0; a < 3; ++a) {
    if (g.dims[a] < 1) {
      std::ostringstream msg;
      msg << "frame optimiser: grid dimension " << a << " is " << g.dims[a] << " (must be >= 1)";
      throw InputError(msg.str());
    }
    if (!(g.spacing[a] > 0) || !std::isfinite(g.spacing[a]) || !std::isfinite(g.origin[a])) {
      std::ostringstream msg;
      msg << "frame optimiser: grid spacing " << g.spacing.transpose() << " / origin "
          << g.origin.transpose() << " must be finite with positive spacing";
      throw InputError(msg.str());
    }
  }
  const std::size_t n = static_cast<std::size_t>(g.voxelCount());
  auto sizeError = [&](const char* what, std::size_t got) {
    std::ostringstream msg;
    msg << "frame optimiser: " << what << " has " << got << " entries, the grid " << g.dims[0]
        << " x " << g.dims[1] << " x " << g.dims[2] << " has " << n << " voxels";
    throw InputError(msg.str());
  };
  if (this->mask.size() != n)
    sizeError("the mask", this->mask.size());
  if (this->metricView ? !this->metricSqrt.empty() : this->metricSqrt.size() != n)
    sizeError("MetricSqrt", this->metricSqrt.size());
  const char* names[3] = {"the +x transport", "the +y transport", "the +z transport"};
  const char* valid[3] = {"PairValid (x)", "PairValid (y)", "PairValid (z)"};
  for (int a = 0; a < 3; ++a) {
    if (this->transportView[a] ? !this->transport[a].empty() : this->transport[a].size() != n)
      sizeError(names[a], this->transport[a].size());
    if (!this->pairValid[a].empty() && (this->pairValidView || this->pairValid[a].size() != n))
      sizeError(valid[a], this->pairValid[a].size());
  }
  long long inside = 0;
  for (long long v = 0; v < g.voxelCount(); ++v) {
    if (!this->mask[v])
      continue;
    ++inside;
    const Eigen::Matrix3d A = this->metricAt(v);
    const Eigen::Matrix3d S = 0.5 * (A + A.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S, Eigen::EigenvaluesOnly);
    if (!A.allFinite() ||
        (A - A.transpose()).cwiseAbs().maxCoeff() > 1e-9 * A.cwiseAbs().maxCoeff() ||
        !(eig.eigenvalues()[0] > 0)) {
      std::ostringstream msg;
      msg << "frame optimiser: MetricSqrt at " << voxelName(g, v)
          << " is not a finite symmetric positive definite matrix: [" << A.row(0) << "; "
          << A.row(1) << "; " << A.row(2) << "]";
      throw InputError(msg.str());
    }
    const auto c = voxelIjk(g, v);
    for (int a = 0; a < 3; ++a) {
      if (c[a] + 1 >= g.dims[a] || !this->mask[v + voxelStride(g, a)] || !this->coupled(a, v))
        continue;
      const Eigen::Quaterniond q = this->transportAt(a, v);
      if (!q.coeffs().allFinite() || std::abs(q.norm() - 1) > 1e-6) {
        std::ostringstream msg;
        msg << "frame optimiser: the transport from " << voxelName(g, v) << " along +"
            << "xyz"[a] << " is not a unit quaternion: (" << q.w() << ", " << q.x() << ", " << q.y()
            << ", " << q.z() << ")";
        throw InputError(msg.str());
      }
    }
  }
  if (inside == 0)
    throw InputError("frame optimiser: the domain is empty (every voxel is masked)");
}

void FrameOptimizerOptions::validate() const
{
  if (this->maxIterations < 1) {
    throw InputError("frame optimiser: maxIterations must be >= 1, got " +
                     std::to_string(this->maxIterations));
  }
  checkFiniteOption(this->tauMult, "tauMult", true);
  checkFiniteOption(this->tauExp, "tauExp", false);
  checkFiniteOption(this->refineTau, "refineTau", true);
  if (!(this->maxCoarseHolonomy >= 0)) {
    throw InputError("frame optimiser: maxCoarseHolonomy must be >= 0");
  }
  checkFiniteOption(this->relativeTolerance, "relativeTolerance", false);
  checkFiniteOption(this->cgTolerance, "cgTolerance", false);
  checkFiniteOption(this->projectionSkip, "projectionSkip", false);
  checkFiniteOption(this->identityTolerance, "identityTolerance", false);
  if (this->cgMaxIterations < 1) {
    throw InputError("frame optimiser: cgMaxIterations must be >= 1, got " +
                     std::to_string(this->cgMaxIterations));
  }
  if (this->coarsestSize < 1) {
    throw InputError("frame optimiser: coarsestSize must be >= 1, got " +
                     std::to_string(this->coarsestSize));
  }
}

double frameOptimizerBytes(long long voxels, bool singlePrecision)
{
  // Per voxel of the finest level (coarser levels are freed before it allocates, so they do not
  // add to the peak): the work vectors x, r, p, q (4 x 72, or 4 x 36) and the rotations (32, or
  // 16), the link and kind bytes and the constraint index (ConstraintIndex: 0.2 bytes, and 4 per
  // boundary voxel): 3, an aligned projector (272 bytes) for the boundary voxels (at most ~10 %
  // of a depth >= 4 grid: 27). The result (rotations, x, the local energies) follows after r, p, q
  // are freed. Transports, A and PairValid are read from the input in place.
  const double perVoxel = singlePrecision ? 4 * 36 + 16 + 3 + 27 : 4 * 72 + 32 + 3 + 27;
  return static_cast<double>(voxels) * perVoxel + (1 << 20);
}

double frameFieldEnergy(const FrameFieldInput& input,
                        const std::vector<Eigen::Quaterniond>& rotation)
{
  const VoxelGrid& g = input.grid;
  const double hmin = g.spacing.minCoeff();
  double E = 0;
  for (long long v = 0; v < g.voxelCount(); ++v) {
    if (!input.mask[v])
      continue;
    const auto c = voxelIjk(g, v);
    const SH9 xv = frameSH(rotation[v]);
    for (int a = 0; a < 3; ++a) {
      if (c[a] + 1 >= g.dims[a])
        continue;
      const long long u = v + voxelStride(g, a);
      const Eigen::Quaterniond t = input.transportAt(a, v);
      if (!input.mask[u] || !input.coupled(a, v) || !t.coeffs().allFinite())
        continue;
      const double w = (hmin / g.spacing[a]) * (hmin / g.spacing[a]);
      // q = v, p = u: ||D(R_qp) x_q - x_p||^2.
      E += w * (applyWigner(t, xv) - frameSH(rotation[u])).squaredNorm();
    }
  }
  return E;
}

// ---------------------------------------------------------------------------------------------
FrameFieldResult optimizeFrameField(const FrameFieldInput& input, const FrameOptimizerOptions& opt)
{
  input.validate();
  opt.validate();
  const bool given = !opt.initialRotation.empty();
  if (given && opt.initialRotation.size() != static_cast<std::size_t>(input.grid.voxelCount())) {
    throw InputError("frame optimiser: initialRotation has " +
                     std::to_string(opt.initialRotation.size()) + " entries, the grid has " +
                     std::to_string(input.grid.voxelCount()) + " voxels");
  }
  const ParallelFor pf = opt.parallelFor ? opt.parallelFor : threadParallelFor(opt.threads);

  FrameHierarchy hierarchy = buildFrameHierarchy(input, opt);
  auto& levels = hierarchy.levels;
  const int finest = static_cast<int>(levels.size()) - 1;
  const int first = given ? finest : finest - hierarchy.resolvedDepth;

  // lambda_1 on the coarsest level, scaled by 1/4 per refinement (the spacing halves).
  FrameLevel& coarsest = *levels[0];
  setupLinks(coarsest);
  const double lambdaCoarsest = smallestLaplacianEigenvalue(
    coarsest.grid(), coarsest.in->mask, coarsest.links, coarsest.weight, coarsest.degrees());

  FrameFieldResult result;
  if (opt.singlePrecision)
    solveLevels<SH9f>(hierarchy, first, lambdaCoarsest, opt, pf, result);
  else
    solveLevels<SH9>(hierarchy, first, lambdaCoarsest, opt, pf, result);
  return result;
}
} // namespace mf
