#ifndef mfMBOStep_h
#define mfMBOStep_h
// One level of MBO (MATH.md section 5, SH-FACTS sections 3-4), the iteration that the voxel grid
// (mfFrameOptimizer.cxx) and the octree leaves (mfOctreeOptimizer.cxx) share. Each step is a
// backward-Euler heat step (M + tau L) y = M x, solved by Jacobi-preconditioned CG warm-started
// at x with the constrained unknowns restricted to their affine spaces, followed by the
// projection of every unknown onto its set: the octahedral variety (warm-started Newton) inside,
// the closed-form aligned projection on the boundary, the fixed frame on sharp features. The
// level stops when the energy or the field changes by at most relativeTolerance (or the energy
// falls below 1e-14 per edge), or after maxIterations steps.
//
// The discretisation is the caller's, a system S with
//   long long size()                   unknowns;
//   bool active(v)                     false: skipped, its work vectors kept zero;
//   double mass(v), degree(v)          M and the diagonal of L (sum of the link weights);
//   VoxelKind kind(v), aligned(v)      the projection set (aligned(v): its AlignedProjector);
//   fixedValue(y, R)                   what a fixed unknown holds after a step: its heat-step value
//                                      y or D(R) x_ref (equal but for the sign of zeros, as
//                                      y = x + alpha 0; each optimiser keeps its own bits);
//   long long edges()                  links counted once (the energy floor);
//   sweep(x, b, e, body)               body(v, links) for v = b..e-1 in order, where links(f)
//                                      calls f(w, D(R_qp) x_q) for every link (q, v) of weight w.
// The work vectors are SH9 or, for compact storage, SH9f (FrameOptimizerOptions::singlePrecision):
// every operation reads them into doubles (load) and rounds its result once when it stores it
// (store), so that the double path is the plain arithmetic.
#include "mfFrameOptimizer.h"
#include "mfParallel.h"
#include "mfSphericalHarmonics.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <type_traits>
#include <vector>

namespace mf {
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
/// The rotations likewise: double with SH9 work vectors, float with SH9f (renormalised on load,
/// so that every rotation the optimiser computes with is unit to double precision).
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

/// The level's field x (projected; during the heat step's CG the iterate y, which starts at x
/// and is projected back into x, so that one vector holds both: the projection recomputes the
/// old x = D(R) x_ref from the rotation for the change it reports), CG's residual r, direction p
/// and q = (M + tau L) p, and the rotations (the projections' warm starts and the result):
/// 4 x 72 + 32 bytes per unknown, single precision 4 x 36 + 16.
template<class V>
struct MBOWork
{
  std::vector<V> x, r, p, q;
  std::vector<StoredRotation<V>> rot;
};

/// How a level's steps are scheduled and counted in the overall progress.
struct MBOSchedule
{
  bool palmer = false; ///< tauMult / (lambda1 s^tauExp), else refineTau / s^tauExp
  double lambda1 = 0;
  /// The level's share of the progress reported through FrameOptimizerOptions::progress.
  double progressFrom = 0, progressTo = 1;
};

/// The share of a level's steps done after `steps` of them, as its stopping tests predict it,
/// given the last step's relative field change and the last relative energy change (0 where not
/// known yet): each decays like tau_s ~ s^-tauExp once the schedule dominates (measured on cubeM
/// and the ball at depths 4-5: exponents 2.8-3.1 for the field change, for tauExp = 3), so a
/// change c after s steps predicts s (c / tol)^(1 / tauExp) steps in all and the share
/// (tol / c)^(1 / tauExp), whichever test is nearer. At least steps / maxIterations; at most 1.
double mboLevelFraction(int steps,
                        double fieldChange,
                        double energyChange,
                        const FrameOptimizerOptions& options);

/// CPU seconds of the process since `start`.
inline double cpuSecondsSince(std::clock_t start)
{
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

namespace mbo {
// Restricts the tangent space of a constrained unknown: aligned frames move in span(b0, b1),
// fixed ones not at all.
template<class S>
inline void constrain(const S& sys, long long v, SH9& u)
{
  switch (sys.kind(v)) {
    case VoxelKind::Interior:
      return;
    case VoxelKind::Aligned: {
      const AlignedProjector& P = sys.aligned(v);
      u = P.basis(0) * P.basis(0).dot(u) + P.basis(1) * P.basis(1).dot(u);
      return;
    }
    default:
      u.setZero();
  }
}

// Start of a step: warm start y = x of (M + tau L) y = M x, residual r = -tau P L x,
// p = z = r / (m + tau deg) (Jacobi). The same pass gives the energy of x (direct sum of squared
// differences, robust near 0), returned; *rz = r . z.
template<class S, class V>
double startStep(const S& sys, MBOWork<V>& w, double tau, const BlockLoop& blocks, double* rz)
{
  const auto a0 = blocks.sum<2>([&](long long b, long long e, double* acc) {
    sys.sweep(w.x, b, e, [&](long long v, const auto& links) {
      if (!sys.active(v)) {
        w.r[v].setZero();
        w.p[v].setZero();
        return;
      }
      const auto& xv = load(w.x[v]);
      SH9 lx = sys.degree(v) * xv;
      double ev = 0;
      links([&](double wt, const SH9& t) {
        lx -= wt * t;
        ev += wt * (t - xv).squaredNorm();
      });
      acc[0] += 0.5 * ev;
      SH9 r = -tau * lx;
      constrain(sys, v, r);
      store(w.r[v], r);
      const double d = sys.mass(v) + tau * sys.degree(v);
      store(w.p[v], r / d);
      acc[1] += r.squaredNorm() / d;
    });
  });
  *rz = a0[1];
  return a0[0];
}

struct StepStats
{
  int cgIterations = 0;
  long long cold = 0, settled = 0;
  double change2 = 0, norm2 = 0; // ||x_new - x||^2, ||x||^2
  double projectionSeconds = 0, projectionCpuSeconds = 0;
};

// PCG on the constrained space from startStep's r, p.
template<class S, class V>
int solveHeatStep(const S& sys,
                  MBOWork<V>& w,
                  double tau,
                  double rz,
                  const FrameOptimizerOptions& opt,
                  const BlockLoop& blocks)
{
  int iterations = 0;
  const double stop = opt.cgTolerance * opt.cgTolerance * rz;
  for (int it = 0; it < opt.cgMaxIterations && rz > stop && rz > 0; ++it) {
    const auto a1 = blocks.sum<1>([&](long long b, long long e, double* acc) {
      sys.sweep(w.p, b, e, [&](long long v, const auto& links) {
        if (!sys.active(v)) {
          w.q[v].setZero();
          return;
        }
        const auto& pv = load(w.p[v]);
        SH9 lp = sys.degree(v) * pv;
        links([&](double wt, const SH9& t) { lp -= wt * t; });
        SH9 q = sys.mass(v) * pv + tau * lp;
        constrain(sys, v, q);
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
        if (!sys.active(v))
          continue;
        store(w.r[v], load(w.r[v]) - alpha * load(w.q[v]));
        acc[0] += load(w.r[v]).squaredNorm() / (sys.mass(v) + tau * sys.degree(v));
      }
    });
    ++iterations;
    const double beta = a2[0] / rz;
    rz = a2[0];
    const bool last = rz <= stop;
    blocks.run([&](long long b, long long e) {
      for (long long v = b; v < e; ++v) {
        if (!sys.active(v))
          continue;
        store(w.x[v], load(w.x[v]) + alpha * load(w.p[v])); // the iterate y (see MBOWork)
        if (!last) {
          store(w.p[v], load(w.r[v]) / (sys.mass(v) + tau * sys.degree(v)) + beta * load(w.p[v]));
        }
      }
    });
    if (last)
      break;
  }
  return iterations;
}

// The projection of every unknown onto its set, x <- P(y); the change it made.
template<class S, class V>
StepStats project(const S& sys,
                  MBOWork<V>& w,
                  const FrameOptimizerOptions& opt,
                  const BlockLoop& blocks)
{
  StepStats st;
  const auto projectionStart = std::chrono::steady_clock::now();
  const std::clock_t projectionCpu = std::clock();
  // |y - x|^2 <= (t |y|)^2 / 20: the start R already meets the acceptance test |g| <= t |y|.
  const double settled2 = opt.projection.acceptGradient * opt.projection.acceptGradient / 20;
  const double skip2 = opt.projectionSkip * opt.projectionSkip / 20;
  const auto a3 = blocks.sum<4>([&](long long b, long long e, double* acc) {
    for (long long v = b; v < e; ++v) {
      if (!sys.active(v))
        continue;
      // w.x[v] is y here; fixed unknowns were not moved by the heat step (constrain()).
      const SH9 y = load(w.x[v]);
      SH9 nx, old;
      switch (sys.kind(v)) {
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
          const AlignedProjection p = sys.aligned(v).project(y);
          store(w.rot[v], p.rotation);
          nx = p.sh;
          break;
        }
        default:
          old = nx = sys.fixedValue(y, load(w.rot[v]));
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
  st.projectionCpuSeconds = cpuSecondsSince(projectionCpu);
  return st;
}
} // namespace mbo

/// The energy sum over links of w ||D(R_qp) x_q - x_p||^2 of the field x (each link once), and
/// with `local` each unknown's half of its links' energy (0 where inactive; sized by the caller).
template<class S, class V>
double mboEnergy(const S& sys,
                 const std::vector<V>& x,
                 const BlockLoop& blocks,
                 std::vector<double>* local)
{
  const auto s = blocks.sum<1>([&](long long b, long long e, double* acc) {
    sys.sweep(x, b, e, [&](long long v, const auto& links) {
      if (!sys.active(v)) {
        if (local)
          (*local)[v] = 0;
        return;
      }
      double ev = 0;
      const auto& xv = load(x[v]);
      links([&](double w, const SH9& t) { ev += w * (t - xv).squaredNorm(); });
      if (local)
        (*local)[v] = 0.5 * ev;
      acc[0] += 0.5 * ev;
    });
  });
  return s[0];
}

/// MBO steps on one level from the field in w (x and rot, projected; r, p, q sized) until the
/// stopping tests, maxIterations or an abort (`aborted`, set when the progress callback says so
/// and read: an aborted run stops at the start of the next step), appending the energy after
/// every step to energyHistory. Fills rep's counts, energies and times (not lambda1 and seconds).
template<class S, class V>
void runMBOLevel(const S& sys,
                 MBOWork<V>& w,
                 const FrameOptimizerOptions& opt,
                 const MBOSchedule& schedule,
                 const BlockLoop& blocks,
                 MBOLevelReport& rep,
                 std::vector<double>& energyHistory,
                 bool& aborted)
{
  const double energyFloor = 1e-14 * static_cast<double>(std::max<long long>(sys.edges(), 1));
  auto report = [&](double fraction) {
    const double p = fraction >= 1 ? schedule.progressTo
                                   : schedule.progressFrom +
                                       (schedule.progressTo - schedule.progressFrom) * fraction;
    if (opt.progress && !opt.progress(std::min(p, 1.0)))
      aborted = true; // the energy of the current field is still recorded
  };
  double prevEnergy = 0, prevChange = 0, energyChange = 0, fraction = 0;
  for (int it = 1;; ++it) {
    // Coarsest level: Palmer's schedule in the level's own lambda_1. Refinement levels start
    // from the prolongated field: refineTau / it^tauExp in fine grid units.
    const double tau =
      schedule.palmer
        ? opt.tauMult / (schedule.lambda1 * std::pow(static_cast<double>(it), opt.tauExp))
        : opt.refineTau / std::pow(static_cast<double>(it), opt.tauExp);
    // E of the field after step it - 1 (the same pass starts the heat step's CG).
    double rz = 0;
    const auto heatStart = std::chrono::steady_clock::now();
    const std::clock_t heatCpu = std::clock();
    const double E = mbo::startStep(sys, w, tau, blocks, &rz);
    if (it == 1) {
      rep.initialEnergy = E;
    } else {
      energyHistory.push_back(E);
      rep.converged = std::abs(E - prevEnergy) <= opt.relativeTolerance * prevEnergy ||
                      prevChange <= opt.relativeTolerance || E <= energyFloor;
      energyChange = prevEnergy > 0 ? std::abs(E - prevEnergy) / prevEnergy : 0;
    }
    rep.finalEnergy = E;
    if (rep.converged || it > opt.maxIterations || aborted) {
      rep.heatSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - heatStart).count();
      rep.heatCpuSeconds += cpuSecondsSince(heatCpu);
      break;
    }
    rep.cgIterations += mbo::solveHeatStep(sys, w, tau, rz, opt, blocks);
    rep.heatSeconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - heatStart).count();
    rep.heatCpuSeconds += cpuSecondsSince(heatCpu);
    const mbo::StepStats st = mbo::project(sys, w, opt, blocks);
    ++rep.iterations;
    rep.coldProjections += st.cold;
    rep.settledProjections += st.settled;
    rep.projectionSeconds += st.projectionSeconds;
    rep.projectionCpuSeconds += st.projectionCpuSeconds;
    prevEnergy = E;
    prevChange = st.norm2 > 0 ? std::sqrt(st.change2 / st.norm2) : 0;
    fraction = std::max(fraction, mboLevelFraction(it, prevChange, energyChange, opt));
    report(fraction);
  }
  if (!aborted && fraction < 1)
    report(1); // stopped before the prediction: the rest of the level's share at once
}
} // namespace mf

#endif
