#include "mfFrameOptimizer.h"

#include "mfError.h"
#include "mfFrameLevels.h"
#include "mfLaplacianSpectrum.h"
#include "mfMetric.h"
#include "mfTransportedNeighbours.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace mf {
namespace {
// ---- the MBO iteration on one level (the hot loops) -------------------------------------------
// The work vectors are stored as SH9 (double) or, with FrameOptimizerOptions::singlePrecision,
// as SH9f; every operation reads them into doubles (load) and rounds its result once when it
// stores it (store), so that the double path is the plain arithmetic.
using SH9f = Eigen::Matrix<float, 9, 1>;
inline const SH9& load(const SH9& v)
{
  return v;
}
inline SH9 load(const SH9f& v)
{
  return v.cast<double>();
}
inline void store(SH9& to, const SH9& v)
{
  to = v;
}
inline void store(SH9f& to, const SH9& v)
{
  to = v.cast<float>();
}
// The rotations likewise: double with SH9 work vectors, float with SH9f (renormalised on load, so
// that every rotation the optimiser computes with is unit to double precision).
template<class V>
using StoredRotation =
  std::conditional_t<std::is_same_v<V, SH9>, Eigen::Quaterniond, Eigen::Quaternionf>;
inline const Eigen::Quaterniond& load(const Eigen::Quaterniond& q)
{
  return q;
}
inline Eigen::Quaterniond load(const Eigen::Quaternionf& q)
{
  return q.cast<double>().normalized();
}
inline void store(Eigen::Quaterniond& to, const Eigen::Quaterniond& q)
{
  to = q;
}
inline void store(Eigen::Quaternionf& to, const Eigen::Quaterniond& q)
{
  to = q.cast<float>();
}

// Restricts the tangent space of a constrained voxel: aligned frames move in span(b0, b1), fixed
// ones not at all.
inline void constrain(const FrameLevel& L, long long v, SH9& u)
{
  switch (L.kind[static_cast<std::size_t>(v)]) {
    case VoxelKind::Interior:
      return;
    case VoxelKind::Aligned: {
      const AlignedProjector& P = L.aligned[static_cast<std::size_t>(L.cIndex[v])];
      u = P.basis(0) * P.basis(0).dot(u) + P.basis(1) * P.basis(1).dot(u);
      return;
    }
    default:
      u.setZero();
  }
}

// (L x)_v = degree_v x_v - sum_links w D(R_qp) x_q, the transported neighbours of
// mfTransportedNeighbours.h: D(R) is rebuilt on the fly from the input's quaternions (32 bytes per
// pair instead of 192 bytes of cached Euler phases), four transports at a time.
template<class V>
inline SH9 laplacian(const FrameLevel& L,
                     const TransportedNeighbours<V>& n,
                     const SH9& xv,
                     long long v)
{
  SH9 out = L.degree(v) * xv;
  n.forEach(L, v, [&](double w, const SH9& t) { out -= w * t; });
  return out;
}

// The level's field x (projected; during the heat step's CG the iterate y, which starts at x and
// is projected back into x, so that one vector holds both: the projection recomputes the old
// x = D(R) x_ref from the voxel's rotation for the change it reports), CG's residual r, direction
// p and q = (I + tau L) p, and the rotations (the projections' warm starts and the result):
// 4 x 72 + 32 bytes per voxel, single precision 4 x 36 + 16.
template<class V>
struct Workspace
{
  std::vector<V> x, r, p, q;
  std::vector<StoredRotation<V>> rot;
};

// Energy of x (direct sum of squared differences) and optionally the local energies.
template<class V>
double levelEnergy(const FrameLevel& L,
                   const std::vector<V>& x,
                   const BlockLoop& blocks,
                   std::vector<double>* local)
{
  const auto s = blocks.sum<1>([&](long long b, long long e, double* acc) {
    forEachWithNeighbours(L, x, b, e, [&](long long v, const TransportedNeighbours<V>& n) {
      if (!L.inside(v)) {
        if (local)
          (*local)[v] = 0;
        return;
      }
      double ev = 0;
      const auto& xv = load(x[v]);
      n.forEach(L, v, [&](double w, const SH9& t) { ev += w * (t - xv).squaredNorm(); });
      if (local)
        (*local)[v] = 0.5 * ev;
      acc[0] += 0.5 * ev;
    });
  });
  return s[0];
}

struct StepStats
{
  int cgIterations = 0;
  long long cold = 0, settled = 0;
  double change2 = 0, norm2 = 0; // ||x_new - x||^2, ||x||^2
  double projectionSeconds = 0, projectionCpuSeconds = 0;
};

double cpuSince(std::clock_t start)
{
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// Start of an MBO iteration: warm start y = x of the heat step (I + tau L) y = x, residual
// r = -tau P L x, p = z = r / (1 + tau deg) (Jacobi). The same pass gives the energy of x (direct
// sum of squared differences, robust near 0), returned; *rz = r . z.
template<class V>
double startStep(const FrameLevel& L,
                 Workspace<V>& w,
                 double tau,
                 const BlockLoop& blocks,
                 double* rz)
{
  const auto a0 = blocks.sum<2>([&](long long b, long long e, double* acc) {
    forEachWithNeighbours(L, w.x, b, e, [&](long long v, const TransportedNeighbours<V>& n) {
      if (!L.inside(v)) {
        w.r[v].setZero();
        w.p[v].setZero();
        return;
      }
      const auto& xv = load(w.x[v]);
      SH9 lx = L.degree(v) * xv;
      double ev = 0;
      n.forEach(L, v, [&](double wt, const SH9& t) {
        lx -= wt * t;
        ev += wt * (t - xv).squaredNorm();
      });
      acc[0] += 0.5 * ev;
      SH9 r = -tau * lx;
      constrain(L, v, r);
      store(w.r[v], r);
      const double d = 1 + tau * L.degree(v);
      store(w.p[v], r / d);
      acc[1] += r.squaredNorm() / d;
    });
  });
  *rz = a0[1];
  return a0[0];
}

// Rest of the iteration: PCG on the constrained space, then projection of every voxel.
template<class V>
StepStats finishStep(const FrameLevel& L,
                     Workspace<V>& w,
                     double tau,
                     double rz,
                     const FrameOptimizerOptions& opt,
                     const BlockLoop& blocks)
{
  StepStats st;
  const double stop = opt.cgTolerance * opt.cgTolerance * rz;
  for (int it = 0; it < opt.cgMaxIterations && rz > stop && rz > 0; ++it) {
    const auto a1 = blocks.sum<1>([&](long long b, long long e, double* acc) {
      forEachWithNeighbours(L, w.p, b, e, [&](long long v, const TransportedNeighbours<V>& n) {
        if (!L.inside(v)) {
          w.q[v].setZero();
          return;
        }
        const auto& pv = load(w.p[v]);
        SH9 q = pv + tau * laplacian(L, n, pv, v);
        constrain(L, v, q);
        store(w.q[v], q);
        acc[0] += pv.dot(q);
      });
    });
    if (!(a1[0] > 0))
      break; // p = 0 up to round-off
    const double alpha = rz / a1[0];
    // r -= alpha q and its new preconditioned norm; x += alpha p waits for the direction pass,
    // which reads p anyway (two passes over r, q and x, p, r instead of x, p, r, q and r, p).
    const auto a2 = blocks.sum<1>([&](long long b, long long e, double* acc) {
      for (long long v = b; v < e; ++v) {
        if (!L.inside(v))
          continue;
        store(w.r[v], load(w.r[v]) - alpha * load(w.q[v]));
        acc[0] += load(w.r[v]).squaredNorm() / (1 + tau * L.degree(v));
      }
    });
    ++st.cgIterations;
    const double beta = a2[0] / rz;
    rz = a2[0];
    const bool last = rz <= stop;
    blocks.run([&](long long b, long long e) {
      for (long long v = b; v < e; ++v) {
        if (!L.inside(v))
          continue;
        store(w.x[v], load(w.x[v]) + alpha * load(w.p[v])); // the iterate y (see Workspace)
        if (!last)
          store(w.p[v], load(w.r[v]) / (1 + tau * L.degree(v)) + beta * load(w.p[v]));
      }
    });
    if (last)
      break;
  }
  // Projection onto the octahedral variety (warm-started) or onto the boundary constraint.
  const auto projectionStart = std::chrono::steady_clock::now();
  const std::clock_t projectionCpu = std::clock();
  // |y - x|^2 <= (t |y|)^2 / 20: the start R already meets the acceptance test |g| <= t |y|.
  const double settled2 = opt.projection.acceptGradient * opt.projection.acceptGradient / 20;
  const double skip2 = opt.projectionSkip * opt.projectionSkip / 20;
  const auto a3 = blocks.sum<4>([&](long long b, long long e, double* acc) {
    for (long long v = b; v < e; ++v) {
      if (!L.inside(v))
        continue;
      // w.x[v] is y here; fixed voxels were not moved by the heat step (constrain()).
      const SH9 y = load(w.x[v]);
      SH9 nx, old;
      switch (L.kind[v]) {
        case VoxelKind::Interior: {
          const auto& r0 = load(w.rot[v]);
          old = frameSH(r0);
          const double d2 = (y - old).squaredNorm(), y2 = y.squaredNorm();
          if (d2 <= settled2 * y2)
            acc[3] += 1;
          if (skip2 > 0 && d2 <= skip2 * y2) {
            nx = old;
            break;
          }
          const OctahedralProjection p = projectOctahedralWarm(y, r0, opt.projection);
          store(w.rot[v], p.rotation);
          nx = p.sh;
          if (!p.warmAccepted)
            acc[2] += 1;
          break;
        }
        case VoxelKind::Aligned: {
          old = frameSH(load(w.rot[v]));
          const AlignedProjection p = L.aligned[L.cIndex[v]].project(y);
          store(w.rot[v], p.rotation);
          nx = p.sh;
          break;
        }
        default:
          old = nx = y;
      }
      acc[0] += (nx - old).squaredNorm();
      acc[1] += old.squaredNorm();
      store(w.x[v], nx);
    }
  });
  st.change2 = a3[0];
  st.norm2 = a3[1];
  st.cold = static_cast<long long>(a3[2]);
  st.settled = static_cast<long long>(a3[3]);
  st.projectionSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - projectionStart).count();
  st.projectionCpuSeconds = cpuSince(projectionCpu);
  return st;
}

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

// How one level's iterations are scheduled and counted in the overall progress.
struct LevelSchedule
{
  bool palmer = false; ///< Palmer's tauMult / (lambda_1 s^tauExp), else refineTau / s^tauExp
  double lambda1 = 0;
  double doneWork = 0, totalWork = 1; ///< voxels of the levels before this one, of all levels
};

// MBO iterations on one level until convergence, maxIterations or an abort (result.aborted),
// appending to result.energyHistory. The report's dims, iteration counts and energies.
template<class V>
FrameFieldLevelReport iterateLevel(const FrameLevel& L,
                                   Workspace<V>& w,
                                   const FrameOptimizerOptions& opt,
                                   const LevelSchedule& schedule,
                                   const BlockLoop& blocks,
                                   FrameFieldResult& result)
{
  const long long n = L.size();
  FrameFieldLevelReport rep;
  rep.dims = L.grid().dims;
  rep.lambda1 = schedule.lambda1;
  const double energyFloor = 1e-14 * static_cast<double>(std::max<long long>(L.linkCount, 1));
  double prevEnergy = 0, prevChange = 0;
  for (int it = 1;; ++it) {
    // Coarsest level: Palmer's schedule in the level's own lambda_1. Refinement levels start
    // from the prolongated (2x2x2-blocky) field: refineTau / it^tauExp in fine grid units.
    const double tau =
      schedule.palmer ? opt.tauMult / (rep.lambda1 * std::pow(static_cast<double>(it), opt.tauExp))
                      : opt.refineTau / std::pow(static_cast<double>(it), opt.tauExp);
    // E of the field after iteration it - 1 (the same pass starts the heat step's CG).
    double rz = 0;
    const auto heatStart = std::chrono::steady_clock::now();
    const std::clock_t heatCpu = std::clock();
    const double E = startStep(L, w, tau, blocks, &rz);
    rep.heatSeconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - heatStart).count();
    rep.heatCpuSeconds += cpuSince(heatCpu);
    if (it == 1) {
      rep.initialEnergy = E;
    } else {
      result.energyHistory.push_back(E);
      rep.converged = std::abs(E - prevEnergy) <= opt.relativeTolerance * prevEnergy ||
                      prevChange <= opt.relativeTolerance || E <= energyFloor;
    }
    rep.finalEnergy = E;
    if (rep.converged || it > opt.maxIterations || result.aborted)
      break;
    const auto stepStart = std::chrono::steady_clock::now();
    const std::clock_t stepCpu = std::clock();
    const StepStats st = finishStep(L, w, tau, rz, opt, blocks);
    rep.heatSeconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stepStart).count() -
      st.projectionSeconds;
    rep.heatCpuSeconds += cpuSince(stepCpu) - st.projectionCpuSeconds;
    ++rep.iterations;
    rep.cgIterations += st.cgIterations;
    rep.coldProjections += st.cold;
    rep.settledProjections += st.settled;
    rep.projectionSeconds += st.projectionSeconds;
    rep.projectionCpuSeconds += st.projectionCpuSeconds;
    prevEnergy = E;
    prevChange = st.norm2 > 0 ? std::sqrt(st.change2 / st.norm2) : 0;
    const double progress =
      (schedule.doneWork + static_cast<double>(n) * it / opt.maxIterations) / schedule.totalWork;
    if (opt.progress && !opt.progress(std::min(progress, 1.0)))
      result.aborted = true; // the energy of the current field is still recorded
  }
  return rep;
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
                  Workspace<V>& w,
                  const ParallelFor& pf,
                  FrameFieldResult& result)
{
  BlockLoop blocks(pf, F.size());
  release(w.r); // the heat step's vectors are done: free them before the result allocates
  release(w.p);
  release(w.q);
  result.localEnergy.assign(static_cast<std::size_t>(F.size()), 0.0);
  result.finalEnergy = levelEnergy(F, w.x, blocks, &result.localEnergy);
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
  LevelSchedule schedule;
  schedule.totalWork = 0;
  for (int l = first; l <= finest; ++l)
    schedule.totalWork += static_cast<double>(levels[l]->size());

  Workspace<V> w;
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

    schedule.palmer = l == first && !given;
    schedule.lambda1 = lambdaCoarsest / std::pow(4.0, l);
    FrameFieldLevelReport rep = iterateLevel(L, w, opt, schedule, blocks, result);
    rep.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - levelStart).count();
    result.totalIterations += rep.iterations;
    result.levels.push_back(rep);
    schedule.doneWork += static_cast<double>(n);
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
