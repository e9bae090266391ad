#include "mfSegmentWalk.h"

#include "mfError.h"
#include "mfLineCrossing.h"
#include "mfOrientationFilter.h"
#include "mfPredicates.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace mf {
namespace {
constexpr std::uint8_t kFull = 15;
constexpr signed char kUnknown = 2;

int popcount4(std::uint8_t m)
{
  return (m & 1) + ((m >> 1) & 1) + ((m >> 2) & 1) + ((m >> 3) & 1);
}

int lowestBit(std::uint8_t m)
{
  return (m & 1) ? 0 : (m & 2) ? 1 : (m & 4) ? 2 : 3;
}

// Sign of the permutation (a, b, i, j) of (0, 1, 2, 3).
constexpr int permutationParity(int a, int b, int i, int j)
{
  const int v[4] = {a, b, i, j};
  int inversions = 0;
  for (int x = 0; x < 4; ++x) {
    for (int y = x + 1; y < 4; ++y) {
      inversions += v[x] > v[y] ? 1 : 0;
    }
  }
  return inversions % 2 == 0 ? 1 : -1;
}

// The walk's orientation tests: exact signs with the inline filter of mfOrientationFilter.h.
inline int orientSign(const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c,
                      const Eigen::Vector3d& d)
{
  return orient3dSignFiltered(a, b, c, d);
}

} // namespace

int WalkPiece::supportDimension() const
{
  return inside ? popcount4(support) - 1 : -1;
}

namespace {
// One walk: the segment, the output, and the exact decisions. See the header for the method.
using StartCache = SegmentWalker::StartCache;

class Walk
{
public:
  Walk(const TetMesh& mesh,
       const Eigen::Vector3d& q,
       const Eigen::Vector3d& p,
       std::vector<WalkPiece>& out,
       std::vector<int>& stamp,
       int& stampValue,
       std::uint64_t& visited,
       StartCache& start)
    : mesh_(mesh), q_(q), p_(p), d_(p - q), dd_(d_.squaredNorm()), out_(out), stamp_(stamp),
      stampValue_(stampValue), visited_(visited), start_(start)
  {
  }

  int run(int hint);

private:
  // The support of the piece being walked: a simplex (mask) of `tet`, plus the side of p of each
  // face of `tet` as far as known (kUnknown otherwise).
  struct Support
  {
    int tet;
    std::uint8_t mask;
    signed char ps[4];
  };

  struct Reentry
  {
    bool found = false;
    bool atEnd = false; // the segment only reaches the domain at p
    int tet = -1;
    std::uint8_t simplex = 0;
    double t = 1.0;
    ExactParameter parameter;
  };

  const Eigen::Vector3d& point(int tet, int local) const { return mesh_.vertex(tet, local); }

  // Side of p of face k of tet: > 0 strictly outside.
  int pSign(int tet, int k) const
  {
    const int* fv = TetMesh::faceVertices[k];
    return orientSign(point(tet, fv[0]), point(tet, fv[1]), point(tet, fv[2]), p_);
  }

  // TetMesh::pointSimplex with the filtered predicate.
  std::uint8_t pointSimplex(int tet, const Eigen::Vector3d& x) const
  {
    std::uint8_t mask = 0;
    for (int k = 0; k < 4; ++k) {
      const int* fv = TetMesh::faceVertices[k];
      const int s = orientSign(point(tet, fv[0]), point(tet, fv[1]), point(tet, fv[2]), x);
      if (s > 0) {
        return 0;
      }
      if (s < 0) {
        mask = static_cast<std::uint8_t>(mask | (1u << k));
      }
    }
    return mask;
  }

  int knownPSign(Support& s, int k) const
  {
    if (s.ps[k] == kUnknown) {
      s.ps[k] = static_cast<signed char>(pSign(s.tet, k));
    }
    return s.ps[k];
  }

  // +1 if the segment crosses the plane of face i before that of face j (both crossed outward),
  // -1 after, 0 at the same point.
  int earlier(int tet, int i, int j) const
  {
    int a = -1, b = -1;
    for (int k = 0; k < 4; ++k) {
      if (k != i && k != j) {
        (a < 0 ? a : b) = k;
      }
    }
    // t_i - t_j = -parity(a, b, i, j) * orient3d(a, b, q, p) * (positive factor): see the header.
    return permutationParity(a, b, i, j) * orientSign(point(tet, a), point(tet, b), q_, p_);
  }

  void initSupport(Support& s, int tet, std::uint8_t mask) const
  {
    s.tet = tet;
    s.mask = mask;
    s.ps[0] = s.ps[1] = s.ps[2] = s.ps[3] = kUnknown;
  }

  bool continuation(int tet, std::uint8_t simplex, Support& s) const;
  bool tryStarTet(int tet, std::uint8_t simplex, int r, Support& s) const;
  // Exit of the current support: returns false if the segment ends inside it (t = 1), else the
  // simplex (a mask of s.tet) through which it leaves.
  bool exitOf(Support& s, std::uint8_t& exitSimplex) const;
  double canonicalT(int tet, std::uint8_t simplex) const;
  void emit(const Support& s, double tIn, double tOut);
  void emitOutside(double tIn, double tOut);
  ExactParameter breakpointParameter(int tet, std::uint8_t simplex) const;
  // `fromTet`/`fromSimplex`: the breakpoint's simplex (fromTet = -1 when q is outside); the tets
  // around it are excluded (see reenter()).
  void reenter(const ExactParameter& after,
               double tAfter,
               int fromTet,
               std::uint8_t fromSimplex,
               Reentry& r);
  struct Candidate
  {
    int tet = -1;
    int loFace = -1, hiFace = -1; // -1: the bound is t = 0 (lo) or t = 1 (hi)
    int role[4] = {0, 0, 0, 0};
    bool loAtOne = false; // the segment reaches this tet only at p
  };
  bool evaluateCandidate(int tet, const ExactParameter& after, Candidate& c) const;
  // sign(t_i - t_j) for faces i, j of one tet whose planes the line crosses, given the signs of
  // alpha - beta (+1 entering, -1 leaving).
  int compareInTet(int tet, int i, int j, int di, int dj) const
  {
    if (i == j) {
      return 0;
    }
    return -earlier(tet, i, j) * di * dj;
  }
  ExactParameter faceParameter(int tet, int k) const
  {
    const int* fv = TetMesh::faceVertices[k];
    return planeParameter(point(tet, fv[0]), point(tet, fv[1]), point(tet, fv[2]), q_, p_);
  }

  const TetMesh& mesh_;
  const Eigen::Vector3d& q_;
  const Eigen::Vector3d& p_;
  const Eigen::Vector3d d_;
  const double dd_;
  std::vector<WalkPiece>& out_;
  std::vector<int>& stamp_;
  int& stampValue_;
  std::uint64_t& visited_;
  StartCache& start_;
  std::vector<int> scratchTets_;
};

bool Walk::tryStarTet(int tet, std::uint8_t simplex, int r, Support& s) const
{
  const std::uint8_t rm = mesh_.translateMask(tet, simplex, r);
  initSupport(s, r, rm);
  std::uint8_t tau = rm;
  for (int k = 0; k < 4; ++k) {
    if (rm & (1u << k)) {
      continue;
    }
    // Face k of r contains the breakpoint: the continuation is on p's side of it.
    const int sk = pSign(r, k);
    s.ps[k] = static_cast<signed char>(sk);
    if (sk > 0) {
      return false;
    }
    if (sk < 0) {
      tau = static_cast<std::uint8_t>(tau | (1u << k));
    }
  }
  s.mask = tau;
  return true;
}

bool Walk::continuation(int tet, std::uint8_t simplex, Support& s) const
{
  const int n = popcount4(simplex);
  if (n == 4) {
    initSupport(s, tet, kFull);
    return true;
  }
  if (n == 3) {
    const int m = lowestBit(static_cast<std::uint8_t>(~simplex & kFull));
    const int sm = pSign(tet, m);
    if (sm <= 0) {
      // Into the tet (sm < 0) or along the face itself (p in its plane).
      initSupport(s, tet, sm < 0 ? kFull : simplex);
      s.ps[m] = static_cast<signed char>(sm);
      return true;
    }
    const int nb = mesh_.neighbors[tet][m];
    if (nb < 0) {
      return false;
    }
    initSupport(s, nb, kFull);
    s.ps[mesh_.neighborLocal[tet][m]] = -1;
    return true;
  }
  // An edge or a vertex: try the tets of its star (ascending ids; the answer is geometric).
  int v[2] = {-1, -1};
  int c = 0;
  for (int k = 0; k < 4 && c < 2; ++k) {
    if (simplex & (1u << k)) {
      v[c++] = mesh_.tets[tet][k];
    }
  }
  const int* a = mesh_.vertexTets.data() + mesh_.vertexTetOffsets[v[0]];
  const int* aEnd = mesh_.vertexTets.data() + mesh_.vertexTetOffsets[v[0] + 1];
  if (n == 1) {
    // Walk around the vertex: from a star tet that the segment does not enter, cross a face
    // through the vertex with p strictly outside (the continuation lies beyond it). Usually a few
    // steps instead of the whole star; bounded, and backed by the full scan since such a walk can
    // cycle in badly shaped stars. Which tet it reaches never changes the result.
    const int starSize = static_cast<int>(aEnd - a);
    int cur = tet;
    for (int step = 0; step < starSize && cur >= 0; ++step) {
      if (tryStarTet(tet, simplex, cur, s)) {
        return true;
      }
      int next = -1;
      for (int k = 0; k < 4 && next < 0; ++k) {
        if (s.ps[k] != kUnknown && s.ps[k] > 0) {
          next = mesh_.neighbors[cur][k];
        }
      }
      cur = next;
    }
    for (; a != aEnd; ++a) {
      if (tryStarTet(tet, simplex, *a, s)) {
        return true;
      }
    }
    return false;
  }
  const int* b = mesh_.vertexTets.data() + mesh_.vertexTetOffsets[v[1]];
  const int* bEnd = mesh_.vertexTets.data() + mesh_.vertexTetOffsets[v[1] + 1];
  while (a != aEnd && b != bEnd) {
    if (*a < *b) {
      ++a;
    } else if (*b < *a) {
      ++b;
    } else {
      if (tryStarTet(tet, simplex, *a, s)) {
        return true;
      }
      ++a;
      ++b;
    }
  }
  return false;
}

bool Walk::exitOf(Support& s, std::uint8_t& exitSimplex) const
{
  // Candidate exit faces: faces bounding the support (opposite its vertices) with p strictly
  // outside. The others are either planes containing the support (p on them by construction) or
  // planes that the segment does not leave before t = 1.
  int o[4];
  int no = 0;
  for (int k = 0; k < 4; ++k) {
    if ((s.mask & (1u << k)) && knownPSign(s, k) > 0) {
      o[no++] = k;
    }
  }
  if (no == 0) {
    return false;
  }
  std::uint8_t first = static_cast<std::uint8_t>(1u << o[0]);
  int winner = o[0];
  for (int x = 1; x < no; ++x) {
    const int c = earlier(s.tet, winner, o[x]);
    if (c < 0) {
      winner = o[x];
      first = static_cast<std::uint8_t>(1u << o[x]);
    } else if (c == 0) {
      first = static_cast<std::uint8_t>(first | (1u << o[x]));
    }
  }
  exitSimplex = static_cast<std::uint8_t>(s.mask & ~first);
  return true;
}

double Walk::canonicalT(int tet, std::uint8_t simplex) const
{
  // Computed from the simplex alone, its vertices in ascending point id, so that the value does
  // not depend on which tet or which vertex order inside a cell the walk happened to use.
  int id[3];
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    if (simplex & (1u << k)) {
      id[n++] = mesh_.tets[tet][k];
    }
  }
  if (n >= 2 && id[1] < id[0]) {
    std::swap(id[0], id[1]);
  }
  if (n == 3) {
    if (id[2] < id[1]) {
      std::swap(id[1], id[2]);
    }
    if (id[1] < id[0]) {
      std::swap(id[0], id[1]);
    }
  }
  const Eigen::Vector3d& v0 = mesh_.points[id[0]];
  if (n == 1) {
    return (v0 - q_).dot(d_) / dd_;
  }
  if (n == 2) {
    const Eigen::Vector3d e = mesh_.points[id[1]] - v0;
    const Eigen::Vector3d m = d_.cross(e);
    return (v0 - q_).cross(e).dot(m) / m.squaredNorm();
  }
  const Eigen::Vector3d nrm = (mesh_.points[id[1]] - v0).cross(mesh_.points[id[2]] - v0);
  return nrm.dot(v0 - q_) / nrm.dot(d_);
}

void Walk::emit(const Support& s, double tIn, double tOut)
{
  WalkPiece piece;
  piece.inside = true;
  piece.tIn = tIn;
  piece.tOut = tOut;
  if (s.mask == kFull) {
    piece.tet = s.tet;
    piece.support = kFull;
  } else {
    piece.tet = mesh_.preferredTet(s.tet, s.mask);
    piece.support = mesh_.translateMask(s.tet, s.mask, piece.tet);
  }
  out_.push_back(piece);
}

void Walk::emitOutside(double tIn, double tOut)
{
  if (!out_.empty() && !out_.back().inside) {
    out_.back().tOut = tOut;
    return;
  }
  WalkPiece piece;
  piece.tIn = tIn;
  piece.tOut = tOut;
  out_.push_back(piece);
}

ExactParameter Walk::breakpointParameter(int tet, std::uint8_t simplex) const
{
  // A face of tet through the breakpoint that the line crosses (p off its plane) pins t exactly.
  for (int k = 0; k < 4; ++k) {
    if (!(simplex & (1u << k)) && pSign(tet, k) != 0) {
      const int* fv = TetMesh::faceVertices[k];
      return planeParameter(point(tet, fv[0]), point(tet, fv[1]), point(tet, fv[2]), q_, p_);
    }
  }
  // Unreachable: p in every plane through the breakpoint would put the segment inside it.
  return ExactParameter();
}

// Segment interval [lo, hi] of the closed tet, exactly; false if empty or not after `after`.
// Within one tet the crossing parameters are ordered by orient3d alone (the identity of
// earlier(), with the signs of alpha - beta known from the end points' sides); only the
// comparison with `after`, a plane of another tet, needs expansions.
bool Walk::evaluateCandidate(int tet, const ExactParameter& after, Candidate& c) const
{
  int qs[4], ps[4];
  for (int k = 0; k < 4; ++k) {
    const int* fv = TetMesh::faceVertices[k];
    qs[k] = orientSign(point(tet, fv[0]), point(tet, fv[1]), point(tet, fv[2]), q_);
    ps[k] = orientSign(point(tet, fv[0]), point(tet, fv[1]), point(tet, fv[2]), p_);
    if (qs[k] > 0 && ps[k] > 0) {
      return false; // the whole segment is outside this face
    }
  }
  c.tet = tet;
  c.loFace = c.hiFace = -1;
  for (int k = 0; k < 4; ++k) {
    // role: +1 entering (a lower bound, alpha - beta > 0), -1 leaving (an upper bound,
    // alpha - beta < 0), 2 the line lies in the face's plane, 0 no constraint.
    c.role[k] = qs[k] > 0 ? 1 : ps[k] > 0 ? -1 : (qs[k] == 0 && ps[k] == 0) ? 2 : 0;
    if (c.role[k] == 1 && (c.loFace < 0 || compareInTet(tet, k, c.loFace, 1, 1) > 0)) {
      c.loFace = k;
    }
    if (c.role[k] == -1 && (c.hiFace < 0 || compareInTet(tet, k, c.hiFace, -1, -1) < 0)) {
      c.hiFace = k;
    }
  }
  if (c.loFace >= 0 && c.hiFace >= 0 && compareInTet(tet, c.loFace, c.hiFace, 1, -1) > 0) {
    return false;
  }
  c.loAtOne = c.loFace >= 0 && ps[c.loFace] == 0; // t - 1 = beta / (alpha - beta)
  if (c.hiFace < 0) {
    return true; // hi = 1 > after
  }
  const int* fv = TetMesh::faceVertices[c.hiFace];
  const ExactParameter hi =
    planeParameter(point(tet, fv[0]), point(tet, fv[1]), point(tet, fv[2]), q_, p_);
  return compareParameters(hi, after) > 0;
}

void Walk::reenter(const ExactParameter& after,
                   double tAfter,
                   int fromTet,
                   std::uint8_t fromSimplex,
                   Reentry& r)
{
  r = Reentry();
  const TetMesh::LocatorGrid& g = mesh_.grid;
  if (g.cellOffsets.empty()) {
    return;
  }
  // Floating-point bookkeeping only chooses which tets to test; the margin makes it
  // conservative (every tet whose closure meets the segment after tAfter is tested before any
  // later part of the segment is looked at).
  const double diag = (g.upper - g.lower).norm();
  const double margin =
    1e-9 * diag + 1e-14 * std::max(q_.cwiseAbs().maxCoeff(), p_.cwiseAbs().maxCoeff());
  double ta = std::max(0.0, tAfter), tb = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double lo = g.lower[a] - margin, hi = g.upper[a] + margin;
    if (d_[a] == 0.0) {
      if (q_[a] < lo || q_[a] > hi) {
        return;
      }
      continue;
    }
    double t0 = (lo - q_[a]) / d_[a], t1 = (hi - q_[a]) / d_[a];
    if (t0 > t1) {
      std::swap(t0, t1);
    }
    ta = std::max(ta, t0 - 1e-12);
    tb = std::min(tb, t1 + 1e-12);
  }
  if (!(ta <= tb)) {
    return;
  }
  const double length = std::sqrt(dd_);
  double cell = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (g.inverseCellSize[a] > 0.0) {
      cell = std::min(cell, 1.0 / g.inverseCellSize[a]);
    }
  }
  const double span = (tb - ta) * length;
  const long nb =
    std::max(1L, std::min(1L << 22, static_cast<long>(std::ceil(span / (0.5 * cell)))));

  if (++stampValue_ == std::numeric_limits<int>::max()) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stampValue_ = 1;
  }
  // The tets around the breakpoint contain it, and none contains the segment just after it
  // (continuation() tried them all), so by convexity none meets the segment after tAfter: skip
  // them. This also avoids their exact ties with `after`, the expensive comparisons here.
  if (fromTet >= 0) {
    mesh_.incidentTets(fromTet, fromSimplex, scratchTets_);
    for (int t : scratchTets_) {
      stamp_[t] = stampValue_;
    }
  }
  bool have = false;
  double bestT = 1.0;
  Candidate best, candidate;
  ExactParameter bestLo;
  for (long i = 0; i < nb; ++i) {
    const double t0 = ta + (tb - ta) * static_cast<double>(i) / static_cast<double>(nb);
    const double t1 = ta + (tb - ta) * static_cast<double>(i + 1) / static_cast<double>(nb);
    // Stop once this stretch starts after the best re-entry found (with slack for the
    // floating-point estimate of its t).
    if (have && t0 > bestT + 1e-6) {
      break;
    }
    const Eigen::Vector3d x0 = q_ + t0 * d_, x1 = q_ + t1 * d_;
    int range[6];
    for (int a = 0; a < 3; ++a) {
      range[a] = g.cellCoordinate(std::min(x0[a], x1[a]) - margin, a);
      range[a + 3] = g.cellCoordinate(std::max(x0[a], x1[a]) + margin, a);
    }
    for (int ck = range[2]; ck <= range[5]; ++ck) {
      for (int cj = range[1]; cj <= range[4]; ++cj) {
        for (int ci = range[0]; ci <= range[3]; ++ci) {
          const int c = g.cellIndex(ci, cj, ck);
          for (int x = g.cellOffsets[c]; x < g.cellOffsets[c + 1]; ++x) {
            const int tet = g.cellTets[x];
            if (stamp_[tet] == stampValue_) {
              continue;
            }
            stamp_[tet] = stampValue_;
            // lo = 0 would put q in this tet with the segment inside it just after `after`,
            // which contradicts being outside there: such a tet cannot qualify.
            if (!evaluateCandidate(tet, after, candidate) || candidate.loFace < 0) {
              continue;
            }
            ExactParameter lo = faceParameter(tet, candidate.loFace);
            if (have && compareParameters(lo, bestLo) >= 0) {
              continue;
            }
            have = true;
            best = candidate;
            bestLo = lo;
            // The re-entry point lies on the faces crossed at t = lo and on those whose plane
            // contains the line; its simplex is spanned by the other vertices.
            std::uint8_t simplex = 0;
            for (int k = 0; k < 4; ++k) {
              const int role = candidate.role[k];
              const bool onFace =
                role == 2 ||
                ((role == 1 || role == -1) && compareInTet(tet, k, candidate.loFace, role, 1) == 0);
              if (!onFace) {
                simplex = static_cast<std::uint8_t>(simplex | (1u << k));
              }
            }
            r.simplex = simplex;
            bestT = candidate.loAtOne ? 1.0 : canonicalT(tet, simplex);
          }
        }
      }
    }
  }
  if (!have) {
    return;
  }
  r.found = true;
  r.tet = best.tet;
  r.parameter = bestLo;
  r.atEnd = best.loAtOne;
  r.t = r.atEnd ? 1.0 : std::min(1.0, std::max(tAfter, bestT));
}

int Walk::run(int hint)
{
  out_.clear();
  const int nt = mesh_.numberOfTets();
  int tet = -1;
  std::uint8_t simplex = 0;
  if (start_.valid && start_.q == q_) {
    // Walks from the same point (the +x, +y, +z neighbours of a voxel): reuse its location.
    tet = start_.tet;
    simplex = start_.simplex;
  } else {
    if (hint >= 0 && hint < nt) {
      simplex = pointSimplex(hint, q_);
      if (simplex != 0) {
        tet = hint;
      }
    }
    if (tet < 0) {
      tet = mesh_.locate(q_, &simplex);
    }
    start_.valid = true;
    start_.q = q_;
    start_.tet = tet;
    start_.simplex = simplex;
  }
  if (dd_ == 0.0) {
    // A point: one piece, in the preferred tet containing it.
    WalkPiece piece;
    piece.tIn = 0.0;
    piece.tOut = 1.0;
    if (tet >= 0) {
      piece.inside = true;
      piece.tet = mesh_.preferredTet(tet, simplex);
      piece.support = mesh_.translateMask(tet, simplex, piece.tet);
      ++visited_;
    }
    out_.push_back(piece);
    return tet;
  }

  double t = 0.0;
  bool haveAfter = false;
  ExactParameter after;
  Support s;
  // A straight segment meets each simplex of a conforming mesh in one interval, so the pieces are
  // bounded by the number of tets, faces and edges; more means the mesh is not conforming (e.g.
  // hanging vertices, which create() cannot detect) and the walk would cycle.
  const std::size_t maxPieces = 16 * static_cast<std::size_t>(nt) + 64;
  while (true) {
    if (tet >= 0 && continuation(tet, simplex, s)) {
      while (true) {
        ++visited_;
        if (out_.size() > maxPieces) {
          std::ostringstream msg;
          msg << "segment walk (" << q_.transpose() << ") -> (" << p_.transpose()
              << ") does not terminate near cell " << s.tet
              << ": the mesh is not conforming (faces that do not match, hanging vertices)";
          throw InputError(msg.str());
        }
        std::uint8_t exitSimplex = 0;
        if (!exitOf(s, exitSimplex)) {
          emit(s, t, 1.0);
          return s.tet;
        }
        double te = canonicalT(s.tet, exitSimplex);
        te = std::min(1.0, std::max(t, te)); // the exact order is known: keep t monotone
        if (!(te == te)) {
          te = t;
        }
        emit(s, t, te);
        t = te;
        if (s.mask == kFull && popcount4(exitSimplex) == 3) {
          // Through the relative interior of a face: straight into the neighbour's interior.
          const int m = lowestBit(static_cast<std::uint8_t>(~exitSimplex & kFull));
          const int nb = mesh_.neighbors[s.tet][m];
          if (nb >= 0) {
            const int mn = mesh_.neighborLocal[s.tet][m];
            initSupport(s, nb, kFull);
            s.ps[mn] = -1;
            continue;
          }
        }
        tet = s.tet;
        simplex = exitSimplex;
        haveAfter = false;
        break;
      }
      continue;
    }
    // The segment is outside the domain from t on: find where it comes back, exactly.
    if (!haveAfter) {
      after = tet >= 0 ? breakpointParameter(tet, simplex) : ExactParameter();
    }
    Reentry r;
    reenter(after, t, tet, simplex, r);
    if (!r.found) {
      emitOutside(t, 1.0);
      return -1;
    }
    if (r.atEnd) {
      emitOutside(t, 1.0);
      return r.tet;
    }
    emitOutside(t, r.t);
    t = r.t;
    tet = r.tet;
    simplex = r.simplex;
    after = r.parameter;
    haveAfter = true;
  }
}
} // namespace

SegmentWalker::SegmentWalker(const TetMesh& mesh) : mesh_(&mesh), stamp_(mesh.tets.size(), 0)
{
  initializePredicates();
}

int SegmentWalker::walk(const Eigen::Vector3d& q,
                        const Eigen::Vector3d& p,
                        std::vector<WalkPiece>& pieces,
                        int startHint)
{
  if (!q.allFinite() || !p.allFinite()) {
    std::ostringstream msg;
    msg << "segment walk: non-finite end point (" << q.transpose() << ") -> (" << p.transpose()
        << ")";
    throw InputError(msg.str());
  }
  Walk w(*mesh_, q, p, pieces, stamp_, stampValue_, visited_, start_);
  return w.run(startHint);
}

std::vector<WalkPiece> walkSegment(const TetMesh& mesh,
                                   const Eigen::Vector3d& q,
                                   const Eigen::Vector3d& p)
{
  SegmentWalker walker(mesh);
  std::vector<WalkPiece> pieces;
  walker.walk(q, p, pieces);
  return pieces;
}

void tetsContainingPiece(const TetMesh& mesh, const WalkPiece& piece, std::vector<int>& tets)
{
  tets.clear();
  if (!piece.inside || piece.tet < 0) {
    return;
  }
  mesh.incidentTets(piece.tet, piece.support, tets);
}
} // namespace mf
