#ifndef mfSegmentWalk_h
#define mfSegmentWalk_h
// Exact walk of a straight segment q -> p through a tet mesh (MATH.md section 4).
//
// Output: ordered pieces (tet, tIn, tOut) with tIn of the first = 0, tOut of the last = 1 and
// tOut of each = tIn of the next (the same double): no gap, no overlap. Each piece is a maximal
// open interval of t on which the segment stays in the relative interior of one simplex of the
// mesh (its "support": a tet, a face, or an edge; never a vertex, which has no length), so
//   - the piece lies in the closure of its tet,
//   - every tet whose interior the open segment crosses is the tet of a piece with support 15,
//   - pieces outside a non-convex domain (or with an end point outside the domain) have
//     tet = -1, inside = false; consecutive outside stretches are merged.
// A piece on a face or edge shared by several tets reports the preferred tet of the tie-break rule
// in mfTetMesh.h (symbolic translation by eps * (1, delta, delta^2), then a geometric order); all
// tets containing it are available from tetsContainingPiece(). Nothing depends on cell ids or on
// the order of vertices inside a cell: the same segment on a renumbered mesh gives the same pieces
// with the same t values, bit for bit (t is computed from the crossed simplex alone, its vertices
// in ascending point id).
//
// How it decides (every decision is an exact orient3d sign; floating point computes t only):
//   - Location: the hint tet if its closure contains q, else the grid locator of the mesh.
//   - At a breakpoint x lying in the relative interior of a simplex s, the next piece's support in
//     a tet T containing s is decided by the side of p of each face of T through s: the segment
//     leaves x into T iff p is not strictly outside any of them, and it runs in the face planes
//     that contain p. The tets tried are T's neighbour (s a face), the edge's or the vertex's star.
//   - Leaving the support (tet, face or edge) of a piece: the candidate exit faces are those with p
//     strictly outside; the first crossing among them is found by comparing the crossing
//     parameters of two faces i, j, which share the edge (a, b): t_i < t_j iff
//     parity(a, b, i, j) * orient3d(v_a, v_b, q, p) > 0 (a Pluecker-coordinate identity); equal
//     parameters mean the segment leaves through their common edge or vertex.
//   - Re-entering a non-convex domain: candidate tets along the segment from the grid, their
//     intervals compared exactly (mfLineCrossing.h; this path only).
// Assumptions: a conforming mesh (TetMesh::create rejects non-manifold and overlapping faces), and
// coordinates whose products do not underflow (|x| within about 1e-60 .. 1e60).
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace mf {
struct WalkPiece
{
  int tet = -1; ///< the tet of the piece (preferred tet for a face/edge piece), -1 outside
  double tIn = 0.0;
  double tOut = 0.0;
  bool inside = false;
  /// The support simplex as a local mask of `tet` (15: the tet's interior, three bits: a face,
  /// two bits: an edge); 0 outside the domain.
  std::uint8_t support = 0;

  /// 3 (tet interior), 2 (face), 1 (edge); -1 outside.
  int supportDimension() const;
};

/// Walks segments through one mesh. Holds scratch memory, so use one walker per thread; walk()
/// does not allocate once `pieces` has grown to its working size (it is cleared, not shrunk).
class SegmentWalker
{
public:
  explicit SegmentWalker(const TetMesh& mesh);

  /// Walks q -> p and replaces `pieces` by the pieces of the segment. startHint: a tet whose
  /// closure probably contains q (typically the return value of the previous walk when q is the
  /// previous p, or the tet of the first piece of a walk from the same q); checked exactly, and
  /// the grid is used when it is -1 or wrong. The result never depends on the hint.
  /// Returns a tet whose closure contains p, or -1 if p is outside the domain.
  /// Throws mf::InputError if q or p has a non-finite coordinate.
  int walk(const Eigen::Vector3d& q,
           const Eigen::Vector3d& p,
           std::vector<WalkPiece>& pieces,
           int startHint = -1);

  /// Tets processed since construction or resetStatistics() (one per piece inside the domain).
  std::uint64_t tetsVisited() const { return visited_; }
  void resetStatistics() { visited_ = 0; }

  const TetMesh& mesh() const { return *mesh_; }

private:
public:
  /// The location of the last start point (reused when the next walk starts at the same point).
  struct StartCache
  {
    bool valid = false;
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    int tet = -1;
    std::uint8_t simplex = 0;
  };

private:
  const TetMesh* mesh_;
  StartCache start_;
  std::vector<int> stamp_; // per-tet marks for the re-entry search
  int stampValue_ = 0;
  std::uint64_t visited_ = 0;
};

/// Convenience for one segment (allocates a walker and the result).
std::vector<WalkPiece> walkSegment(const TetMesh& mesh,
                                   const Eigen::Vector3d& q,
                                   const Eigen::Vector3d& p);

/// All tets whose closure contains the whole (open) piece, i.e. those incident to its support
/// simplex, ascending ids: one for a tet-interior piece, one or two for a face, the edge's star
/// for an edge (the set the transport averages W over, MATH.md section 3). Empty outside.
void tetsContainingPiece(const TetMesh& mesh, const WalkPiece& piece, std::vector<int>& tets);
} // namespace mf

#endif
