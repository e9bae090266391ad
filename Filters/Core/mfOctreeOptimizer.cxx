#include "mfOctreeOptimizer.h"

#include "mfError.h"
#include "mfFrameLevels.h"
#include "mfLaplacianSpectrum.h"
#include "mfMBOStep.h"
#include "mfRotation.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <sstream>

namespace mf {
namespace {
double secondsSince(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// A neighbour of an unknown: the face's transport is R from its lower to its upper leaf.
struct Link
{
  int other = -1; // the neighbour's unknown
  int code = -1;  // 2 face + 1 when this unknown is the upper leaf (the neighbour's value then
                  // moves by D(R), else by D(R)^T)
  double weight = 0;
};

// The solver's view of one cut: the unknowns (the inside leaves only: half the leaves of a
// boundary-refined tree straddle the surface outside), links (CSR), masses, degrees and boundary
// constraints.
struct OctreeSystem
{
  const OctreeLevelInput* in = nullptr;
  long long n = 0;               // unknowns
  std::vector<int> leaf;         // unknown -> leaf
  std::vector<int> unknownOf;    // leaf -> unknown, -1 outside the domain
  std::vector<long long> offset; // links of leaf v: link[offset[v] .. offset[v + 1])
  std::vector<Link> link;
  std::vector<double> massOf, degreeOf;
  std::vector<VoxelKind> kindOf;
  std::vector<int> cIndex; // the record of a constrained unknown
  ConstraintRecords constraints;
  double identityTolerance2 = 0;
  long long faceCount = 0, insideCount = 0, boundaryCount = 0;

  // The MBO system (mfMBOStep.h): the unknowns, their masses and links; every unknown is inside.
  long long size() const { return this->n; }
  bool active(long long) const { return true; }
  double mass(long long v) const { return this->massOf[static_cast<std::size_t>(v)]; }
  double degree(long long v) const { return this->degreeOf[static_cast<std::size_t>(v)]; }
  VoxelKind kind(long long v) const { return this->kindOf[static_cast<std::size_t>(v)]; }
  const AlignedProjector& aligned(long long v) const
  {
    return this->constraints
      .aligned[static_cast<std::size_t>(this->cIndex[static_cast<std::size_t>(v)])];
  }
  SH9 fixedValue(const SH9&, const Eigen::Quaterniond& rot) const { return frameSH(rot); }
  long long edges() const { return this->faceCount; }
  template<class Body>
  void sweep(const std::vector<SH9>& x, long long b, long long e, const Body& body) const
  {
    for (long long v = b; v < e; ++v)
      body(v, [&](const auto& f) { this->forEachTransported(x, v, f); });
  }

  // f(w, D(R_qp) x_q) for the links of v.
  template<class F>
  void forEachTransported(const std::vector<SH9>& x, long long v, const F& f) const
  {
    const std::vector<Eigen::Quaterniond>& T = this->in->coefficients->transport;
    for (long long k = this->offset[v]; k < this->offset[v + 1]; ++k) {
      const Link& l = this->link[static_cast<std::size_t>(k)];
      const Eigen::Quaterniond& t = T[static_cast<std::size_t>(l.code >> 1)];
      const SH9& xq = x[static_cast<std::size_t>(l.other)];
      if (isIdentityTransport(t, this->identityTolerance2))
        f(l.weight, xq);
      else
        f(l.weight, (l.code & 1) ? applyWigner(t, xq) : applyWignerTranspose(t, xq));
    }
  }
};

bool hasInsideLeaf(const OctreeCoefficients& c)
{
  return std::find(c.mask.begin(), c.mask.end(), 1) != c.mask.end();
}

void checkInput(const OctreeLevelInput& in)
{
  if (!in.tree || !in.leaves || !in.coefficients)
    throw InputError("octree optimiser: the tree, its leaves and their coefficients are required");
  BoundaryVoxelOptions blend;
  blend.maxBlend = in.maxNormalBlend;
  blend.validate();
  const OctreeCoefficients& c = *in.coefficients;
  const std::size_t n = in.leaves->nodes.size();
  if (c.mask.size() != n || c.metricSqrt.size() != n || c.transport.size() != c.faces.size() ||
      c.faceValid.size() != c.faces.size()) {
    std::ostringstream msg;
    msg << "octree optimiser: the coefficients (" << c.mask.size() << " leaves, "
        << c.transport.size() << " transports for " << c.faces.size()
        << " faces) do not match the cut's " << n << " leaves";
    throw InputError(msg.str());
  }
  if (!hasInsideLeaf(c))
    throw InputError("octree optimiser: the domain is empty (no leaf centre inside)");
}

// Unknowns, links, masses and the boundary constraints of the inside leaves.
void buildSystem(OctreeSystem& S, const OctreeLevelInput& in, const FrameOptimizerOptions& opt)
{
  S.in = &in;
  const Octree& tree = *in.tree;
  const OctreeLeaves& leaves = *in.leaves;
  const OctreeCoefficients& c = *in.coefficients;
  S.identityTolerance2 = opt.identityTolerance * opt.identityTolerance;
  S.unknownOf.assign(leaves.nodes.size(), -1);
  for (int l = 0; l < static_cast<int>(leaves.nodes.size()); ++l) {
    if (c.mask[l]) {
      S.unknownOf[l] = static_cast<int>(S.leaf.size());
      S.leaf.push_back(l);
    }
  }
  S.n = static_cast<long long>(S.leaf.size());
  const double h = tree.cellSize(leaves.finestLevel).minCoeff();
  auto leafSize = [&](long long v) {
    return tree.cellSize(tree.node(leaves.nodes[static_cast<std::size_t>(S.leaf[v])]).level);
  };
  auto coupled = [&](std::size_t f) {
    return c.faceValid[f] && c.mask[static_cast<std::size_t>(c.faces[f].lower)] &&
           c.mask[static_cast<std::size_t>(c.faces[f].upper)];
  };
  // Per unknown and face direction (2 a + side): the area its coupled neighbours cover.
  std::vector<double> covered(static_cast<std::size_t>(6 * S.n), 0.0);
  S.offset.assign(static_cast<std::size_t>(S.n + 1), 0);
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    if (!coupled(f))
      continue;
    const OctreeFace& face = c.faces[f];
    const int lo = S.unknownOf[face.lower], up = S.unknownOf[face.upper];
    ++S.offset[lo + 1];
    ++S.offset[up + 1];
    covered[static_cast<std::size_t>(6 * lo + 2 * face.axis + 1)] += face.area;
    covered[static_cast<std::size_t>(6 * up + 2 * face.axis)] += face.area;
    ++S.faceCount;
  }
  for (long long v = 0; v < S.n; ++v)
    S.offset[v + 1] += S.offset[v];
  S.link.assign(static_cast<std::size_t>(S.offset[S.n]), Link());
  std::vector<long long> fill(S.offset.begin(), S.offset.end() - 1);
  S.degreeOf.assign(static_cast<std::size_t>(S.n), 0.0);
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    if (!coupled(f))
      continue;
    const OctreeFace& face = c.faces[f];
    const int lo = S.unknownOf[face.lower], up = S.unknownOf[face.upper];
    const double w = face.area / (face.distance * h);
    S.link[fill[lo]++] = {up, static_cast<int>(2 * f), w};
    S.link[fill[up]++] = {lo, static_cast<int>(2 * f + 1), w};
    S.degreeOf[lo] += w;
    S.degreeOf[up] += w;
  }
  S.massOf.assign(static_cast<std::size_t>(S.n), 0.0);
  S.kindOf.assign(static_cast<std::size_t>(S.n), VoxelKind::Interior);
  S.cIndex.assign(static_cast<std::size_t>(S.n), -1);
  const bool useSurface = in.surface && !in.surface->empty();
  for (long long v = 0; v < S.n; ++v) {
    const Eigen::Vector3d hv = leafSize(v);
    S.massOf[v] = hv.prod() / (h * h * h);
    BoundaryNormals bn;
    bool boundary = false;
    for (int a = 0; a < 3; ++a) {
      const double area = hv[(a + 1) % 3] * hv[(a + 2) % 3];
      const bool open = covered[6 * v + 2 * a] < (1 - 1e-9) * area ||
                        covered[6 * v + 2 * a + 1] < (1 - 1e-9) * area;
      boundary = boundary || open;
      if (open)
        bn.n[bn.count++] = Eigen::Vector3d::Unit(a);
    }
    if (!boundary)
      continue;
    ++S.boundaryCount;
    const int l = S.leaf[v];
    if (useSurface) {
      // As for voxels: the features in the leaf's cube, else the blended normal; the nearest
      // triangle's where the surface misses the cube (a leaf whose uncovered face the surface
      // crosses only outside it).
      const Eigen::Vector3d x = tree.centre(leaves.nodes[static_cast<std::size_t>(l)]);
      bn = blendedBoundaryNormals(*in.surface,
                                  Eigen::AlignedBox3d(x - 0.5 * hv, x + 0.5 * hv),
                                  x,
                                  in.maxNormalBlend,
                                  true,
                                  1e-6 * h);
      if (bn.count == 0) {
        std::ostringstream msg;
        msg << "boundary surface: no triangle found near boundary leaf " << l << " at ("
            << x.transpose() << ")";
        throw InputError(msg.str());
      }
    }
    const BoundaryConstraint bc = boundaryConstraint(c.metricSqrt[l], bn);
    S.kindOf[v] = bc.kind;
    S.cIndex[v] = S.constraints.add(bc);
  }
  S.insideCount = S.n;
}

// lambda_1 of the first cut's scalar Laplacian in grid units (mfLaplacianSpectrum.h), on the
// voxels of the box its unknowns span: a thin part's first cut with a leaf inside can be a fine
// level, whose whole grid would not fit the memory estimate.
double uniformLambda1(const OctreeSystem& S)
{
  const OctreeLevelInput& in = *S.in;
  const Octree& tree = *in.tree;
  const OctreeLeaves& leaves = *in.leaves;
  const int level = leaves.finestLevel;
  auto nodeOf = [&](long long v) -> const OctreeNode& {
    const OctreeNode& d = tree.node(leaves.nodes[static_cast<std::size_t>(S.leaf[v])]);
    if (d.level != level)
      throw InputError("octree optimiser: Palmer's schedule needs a uniform cut");
    return d;
  };
  std::array<int, 3> lo{{1 << 30, 1 << 30, 1 << 30}}, hi{{-1, -1, -1}};
  for (long long v = 0; v < S.n; ++v) {
    const OctreeNode& d = nodeOf(v);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], d.ijk[a]);
      hi[a] = std::max(hi[a], d.ijk[a]);
    }
  }
  VoxelGrid g = tree.levelGrid(level);
  for (int a = 0; a < 3; ++a)
    g.dims[a] = S.n > 0 ? hi[a] - lo[a] + 1 : 1;
  std::vector<unsigned char> mask(static_cast<std::size_t>(g.voxelCount()), 0);
  std::vector<std::uint8_t> links(mask.size(), 0);
  std::vector<double> degree(mask.size(), 0.0);
  std::array<double, 3> weight;
  for (int a = 0; a < 3; ++a)
    weight[a] = std::pow(g.spacing.minCoeff() / g.spacing[a], 2);
  for (long long v = 0; v < S.n; ++v) {
    const OctreeNode& d = nodeOf(v);
    const long long gv = voxelIndex(g, d.ijk[0] - lo[0], d.ijk[1] - lo[1], d.ijk[2] - lo[2]);
    mask[gv] = 1;
    for (long long k = S.offset[v]; k < S.offset[v + 1]; ++k) {
      const Link& l = S.link[static_cast<std::size_t>(k)];
      const int a = in.coefficients->faces[static_cast<std::size_t>(l.code >> 1)].axis;
      links[gv] |= std::uint8_t(1u << ((l.code & 1) ? 3 + a : a));
      degree[gv] += weight[a];
    }
  }
  return smallestLaplacianEigenvalue(g, mask, links, weight, degree);
}

void applyLeafConstraint(const OctreeSystem& S, long long v, Eigen::Quaterniond& rot, SH9& x)
{
  const VoxelKind k = S.kind(v);
  if (k == VoxelKind::Aligned || k == VoxelKind::Fixed)
    S.constraints.apply(k, S.cIndex[static_cast<std::size_t>(v)], rot, x);
}

} // namespace

OctreeFrameField optimizeOctreeLevel(const OctreeLevelInput& in,
                                     const FrameOptimizerOptions& opt,
                                     const std::vector<Eigen::Quaterniond>& start,
                                     bool palmer,
                                     OctreeLevelReport* report)
{
  const auto t0 = std::chrono::steady_clock::now();
  checkInput(in);
  opt.validate();
  OctreeSystem S;
  buildSystem(S, in, opt);
  if (!start.empty() && start.size() != in.leaves->nodes.size()) {
    throw InputError("octree optimiser: " + std::to_string(start.size()) + " start rotations for " +
                     std::to_string(in.leaves->nodes.size()) + " leaves");
  }
  const ParallelFor pf = opt.parallelFor ? opt.parallelFor : threadParallelFor(opt.threads);
  BlockLoop blocks(pf, S.n);
  OctreeLevelReport rep;
  rep.cutLevel = in.leaves->cutLevel;
  rep.leaves = in.leaves->size();
  rep.insideLeaves = S.insideCount;
  rep.boundaryLeaves = S.boundaryCount;
  rep.faces = S.faceCount;
  if (palmer)
    rep.lambda1 = uniformLambda1(S);

  MBOWork<SH9> w;
  w.rot.assign(static_cast<std::size_t>(S.n), Eigen::Quaterniond::Identity());
  w.x.assign(static_cast<std::size_t>(S.n), SH9::Zero());
  for (long long v = 0; v < S.n; ++v) {
    if (!start.empty()) {
      const Eigen::Quaterniond& q = start[static_cast<std::size_t>(S.leaf[v])];
      if (!q.coeffs().allFinite() || !(q.norm() > 0))
        throw InputError("octree optimiser: the start rotation of leaf " +
                         std::to_string(S.leaf[v]) + " is zero or not finite");
      w.rot[v] = canonicalQuaternion(q.normalized());
    }
    w.x[v] = frameSH(w.rot[v]);
    applyLeafConstraint(S, v, w.rot[v], w.x[v]);
  }
  w.r.assign(w.x.size(), SH9::Zero());
  w.p.assign(w.x.size(), SH9::Zero());
  w.q.assign(w.x.size(), SH9::Zero());

  OctreeFrameField out;
  MBOSchedule schedule;
  schedule.palmer = palmer;
  schedule.lambda1 = rep.lambda1;
  runMBOLevel(S, w, opt, schedule, blocks, rep, out.energyHistory, out.aborted);
  // The unknowns back to the leaves (identity and zero outside the domain). The CG vectors are
  // freed first (swap: `= {}` would keep their capacity) for the output arrays.
  std::vector<SH9>().swap(w.r);
  std::vector<SH9>().swap(w.p);
  std::vector<SH9>().swap(w.q);
  out.finalEnergy = rep.finalEnergy;
  std::vector<double> local(static_cast<std::size_t>(S.n));
  mboEnergy(S, w.x, blocks, &local);
  const std::size_t leaves = in.leaves->nodes.size();
  out.localEnergy.assign(leaves, 0.0);
  out.kind.assign(leaves, VoxelKind::Masked);
  out.rotation.assign(leaves, Eigen::Quaterniond::Identity());
  out.sh.assign(leaves, SH9::Zero());
  for (long long v = 0; v < S.n; ++v) {
    const std::size_t l = static_cast<std::size_t>(S.leaf[v]);
    out.localEnergy[l] = local[static_cast<std::size_t>(v)];
    out.kind[l] = S.kind(v);
    out.rotation[l] = w.rot[v];
    out.sh[l] = w.x[v];
  }
  rep.seconds = secondsSince(t0);
  if (report)
    *report = rep;
  return out;
}

double octreeFrameFieldEnergy(const OctreeLevelInput& in,
                              const std::vector<Eigen::Quaterniond>& rotation)
{
  checkInput(in);
  const OctreeCoefficients& c = *in.coefficients;
  const double h = in.tree->cellSize(in.leaves->finestLevel).minCoeff();
  double E = 0;
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    const OctreeFace& face = c.faces[f];
    if (!c.faceValid[f] || !c.mask[face.lower] || !c.mask[face.upper])
      continue;
    const double w = face.area / (face.distance * h);
    E += w * (applyWigner(c.transport[f], frameSH(rotation[face.lower])) -
              frameSH(rotation[face.upper]))
               .squaredNorm();
  }
  return E;
}

std::vector<Eigen::Quaterniond> prolongateOctreeCut(
  const Octree& tree,
  const OctreeLeaves& leaves,
  const OctreeCoefficients& coeffs,
  const OctreeLeaves& coarseLeaves,
  const std::vector<Eigen::Quaterniond>& coarseRot)
{
  const int cut = leaves.cutLevel;
  const std::size_t n = leaves.nodes.size();
  std::vector<std::array<int, 3>> sibling(n, {{-1, -1, -1}});
  for (std::size_t f = 0; f < coeffs.faces.size(); ++f) {
    const OctreeFace& face = coeffs.faces[f];
    const OctreeNode& a = tree.node(leaves.nodes[static_cast<std::size_t>(face.lower)]);
    const OctreeNode& b = tree.node(leaves.nodes[static_cast<std::size_t>(face.upper)]);
    if (a.level == cut && b.level == cut && a.parent == b.parent && coeffs.faceValid[f]) {
      sibling[static_cast<std::size_t>(face.lower)][face.axis] = static_cast<int>(f);
      sibling[static_cast<std::size_t>(face.upper)][face.axis] = static_cast<int>(f);
    }
  }
  std::vector<Eigen::Quaterniond> start(n);
  for (std::size_t l = 0; l < n; ++l) {
    const int node = leaves.nodes[l];
    const OctreeNode& d = tree.node(node);
    if (d.level != cut) {
      start[l] = coarseRot[static_cast<std::size_t>(coarseLeaves.leafOfNode[node])];
      continue;
    }
    Eigen::Quaterniond H[3];
    for (int a = 0; a < 3; ++a) {
      H[a] = Eigen::Quaterniond::Identity();
      if (sibling[l][a] >= 0) {
        const Eigen::Quaterniond h =
          quaternionSqrt(coeffs.transport[static_cast<std::size_t>(sibling[l][a])]);
        H[a] = (d.ijk[a] & 1) ? h : h.conjugate();
      }
    }
    const Eigen::Quaterniond R =
      halfStepMove(H) * coarseRot[static_cast<std::size_t>(coarseLeaves.leafOfNode[d.parent])];
    start[l] = canonicalQuaternion(R.normalized());
  }
  return start;
}

OctreeSolve solveOctreeFrameField(const TetMesh& mesh,
                                  const Connection& connection,
                                  const Octree& tree,
                                  const BoundarySurface* surface,
                                  const RotationCoefficientOptions& coefficientOptions,
                                  const FrameOptimizerOptions& options,
                                  int coarsestLevel,
                                  double maxNormalBlend)
{
  options.validate();
  int minLeafLevel = tree.maxLevel();
  for (int n = 0; n < tree.nodeCount(); ++n)
    if (tree.isLeaf(n))
      minLeafLevel = std::min(minLeafLevel, tree.node(n).level);
  const int first = std::max(0, std::min(coarsestLevel, minLeafLevel));
  const int startCut = options.coarseToFine ? first : tree.maxLevel();
  OctreeSolve solve;
  std::vector<Eigen::Quaterniond> coarseRot;
  OctreeLeaves coarseLeaves;
  std::vector<unsigned char> coarseMask;
  std::vector<OctreeFace> coarseFaces;
  // Progress: each cut's share in proportion to its leaves (octreeLeaves: the nodes at the cut's
  // level and the leaves above it).
  std::vector<double> cutLeaves(static_cast<std::size_t>(tree.maxLevel() + 1), 0.0);
  for (int n = 0; n < tree.nodeCount(); ++n) {
    const int level = tree.node(n).level;
    for (int cut = std::max(startCut, level); cut <= tree.maxLevel(); ++cut) {
      if (cut == level || tree.isLeaf(n))
        cutLeaves[static_cast<std::size_t>(cut)] += 1;
    }
  }
  double totalLeaves = 0, doneLeaves = 0;
  for (int cut = startCut; cut <= tree.maxLevel(); ++cut)
    totalLeaves += cutLeaves[static_cast<std::size_t>(cut)];
  for (int cut = startCut; cut <= tree.maxLevel(); ++cut) {
    const auto t0 = std::chrono::steady_clock::now();
    OctreeLeaves leaves = octreeLeaves(tree, cut);
    OctreeCoefficients coeffs =
      computeOctreeCoefficients(mesh, connection, tree, leaves, coefficientOptions);
    const double coefficientSeconds = secondsSince(t0);
    // A thin part can lie between the centres of a coarse cut's cubes (the root is the cube
    // around the mesh): the solve starts at the first cut with a leaf inside. Its inside leaves
    // are all of its level (a coarser one would have been inside an earlier cut), as Palmer's
    // schedule needs.
    if (coarseRot.empty() && cut < tree.maxLevel() && !hasInsideLeaf(coeffs)) {
      totalLeaves -= cutLeaves[static_cast<std::size_t>(cut)]; // before any progress report
      continue;
    }
    // The start: each leaf from the frame of the coarse leaf containing it (prolongateOctreeCut);
    // coarse leaves outside the domain first take one of an inside face neighbour (repeated
    // sweeps).
    std::vector<Eigen::Quaterniond> start;
    if (!coarseRot.empty()) {
      std::vector<unsigned char> known = coarseMask;
      for (bool changed = true; changed;) {
        changed = false;
        for (const OctreeFace& f : coarseFaces) {
          for (int side = 0; side < 2; ++side) {
            const int from = side ? f.upper : f.lower, to = side ? f.lower : f.upper;
            if (known[from] && !known[to]) {
              coarseRot[to] = coarseRot[from];
              known[to] = 1;
              changed = true;
            }
          }
        }
      }
      start = prolongateOctreeCut(tree, leaves, coeffs, coarseLeaves, coarseRot);
    }
    OctreeLevelInput in;
    in.tree = &tree;
    in.leaves = &leaves;
    in.coefficients = &coeffs;
    in.surface = surface;
    in.maxNormalBlend = maxNormalBlend;
    FrameOptimizerOptions cutOptions = options;
    const double from = doneLeaves / totalLeaves;
    doneLeaves += cutLeaves[static_cast<std::size_t>(cut)];
    const double to = cut == tree.maxLevel() ? 1.0 : doneLeaves / totalLeaves;
    if (options.progress) {
      cutOptions.progress = [&options, from, to](double f) {
        return options.progress(f >= 1 ? to : from + (to - from) * f);
      };
    }
    OctreeLevelReport rep;
    OctreeFrameField field = optimizeOctreeLevel(in, cutOptions, start, coarseRot.empty(), &rep);
    rep.coefficientSeconds = coefficientSeconds;
    solve.levels.push_back(rep);
    for (double e : field.energyHistory)
      solve.field.energyHistory.push_back(e);
    if (field.aborted || cut == tree.maxLevel()) {
      field.energyHistory = solve.field.energyHistory;
      solve.field = std::move(field);
      solve.leaves = std::move(leaves);
      solve.coefficients = std::move(coeffs);
      break;
    }
    coarseRot = std::move(field.rotation);
    coarseMask = coeffs.mask;
    coarseFaces = std::move(coeffs.faces);
    coarseLeaves = std::move(leaves);
  }
  return solve;
}
} // namespace mf
