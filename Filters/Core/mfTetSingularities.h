#ifndef mfTetSingularities_h
#define mfTetSingularities_h
// Singular edges of a per-tet frame field on a tet mesh (MATH.md s6, SH-FACTS s7): the field of
// a .fra file (mfFrameFiles.h), as `metricfields export` and other frame-field tools write it,
// optionally with the face matchings of a .perm file.
//
// Frames. A tet's frame F (columns = frame vectors) is F = A^-1 R with A = g^(1/2) symmetric
// positive definite and R a rotation, which is F's left polar decomposition: A = (F F^T)^(-1/2),
// R = A F. A left-handed triple is the same cross as its negative (frame vectors are unsigned),
// so det F < 0 uses -F.
//
// Face matchings. Across the face between tets a and b the frames are matched by an element G_ab
// of the chiral octahedral group, R_b ~ R_a G_ab (G_ba = G_ab^T): given (a .perm: vector i of a
// is sign(p_i) vector |p_i| - 1 of b, i.e. row i of G_ab; faces not listed are the identity), or
// recomputed from the frames as the nearest of the 24 rotations to R_a^T R_b (no transport: the
// .fra does not carry one).
//
// Loops. Around an interior mesh edge u -> v (u < v, point ids) the ring of tets t_0 ... t_(m-1)
// is ordered right-handed about v - u (an exact, combinatorial choice: tets are positively
// oriented, so the even permutations (u, v, p, q) of a tet's local vertices turn from p to q), and
// G_loop = G_(t0 t1) G_(t1 t2) ... G_(t(m-1) t0), the voxel loops' convention, classified with
// classifyLoop() in the frame of t_0 with the normal A_(t0) (v - u). Edges on the boundary have
// no closed ring and are not tested.
//
// Hugging. A singular edge hugs the boundary when it touches it (a point on a boundary face) or
// its midpoint is closer to the boundary surface than the edge's own length: the share of such
// edges tells curves that run along the surface from curves through the interior.
#include "mfFrameFiles.h"
#include "mfSingularGraph.h"
#include "mfSingularities.h"
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace mf {
/// A per-tet frame field split into its rotation and metric parts.
struct TetFrames
{
  std::vector<Eigen::Matrix3d> rotations; ///< R per tet
  std::vector<Eigen::Matrix3d> metric;    ///< A per tet (world direction d -> frame coords A d)
};

/// The polar decomposition of every frame (see above). Throws mf::InputError naming the first
/// tet whose frame is not finite or (numerically) singular, or if the count is not one per tet.
TetFrames decomposeFrames(const TetMesh& mesh, const std::vector<Eigen::Matrix3d>& frames);

/// G per (tet, local face): element[t][k] is G_(t n) for n = mesh.neighbors[t][k], -1 on the
/// boundary.
using TetFaceMatchings = std::vector<std::array<int, 4>>;

/// Nearest of the 24 rotations to R_a^T R_b on every interior face. If maxResidualAngle is not
/// null it receives the largest angle between R_a G_ab and R_b (radians).
TetFaceMatchings matchTetFrames(const TetMesh& mesh,
                                const TetFrames& frames,
                                double* maxResidualAngle = nullptr);

/// The matchings of a .perm file (faces not listed: identity). Throws mf::InputError for a row
/// whose tets are out of range or do not share a face, or a face listed twice differently.
TetFaceMatchings tetMatchingsFromList(const TetMesh& mesh, const std::vector<FaceMatching>& rows);

struct TetSingularEdge
{
  std::array<int, 2> points{{-1, -1}}; ///< mesh point ids u < v
  int tet = -1;                        ///< t_0: the loop's first tet (its frame classifies it)
  int ringSize = 0;                    ///< tets around the edge
  LoopClassification loop;
  double length = 0;
  bool hugsBoundary = false; ///< touches the boundary or lies within its length of it
};

struct TetSingularities
{
  std::vector<TetSingularEdge> edges;                   ///< ordered by (u, v)
  long long loopsTested = 0;                            ///< interior edges
  std::array<int, SingularityTypeCount> edgeCounts{{}}; ///< per SingularityType (Regular: 0)
  double totalLength = 0;
  long long huggingEdges = 0;  ///< singular edges that hug the boundary (see above)
  double meanEdgeLength = 0;   ///< over every edge of the mesh
  double maxResidualAngle = 0; ///< largest angle between R_a G_ab and R_b over interior faces
};

/// Finds the singular edges. Throws mf::InputError if the frames or matchings do not have one
/// entry per tet, or a matching entry is not an element of the group.
TetSingularities extractTetSingularities(const TetMesh& mesh,
                                         const TetFrames& frames,
                                         const TetFaceMatchings& matchings,
                                         double alignmentThreshold = 0.5);

/// The network of the singular edges for buildSingularGraph() (mfSingularGraph.h). Boundary
/// points: mesh points on a boundary face. Smoothing bound: a ball around each point whose radius
/// is the mean length of the mesh edges at the point, the tet-mesh counterpart of the voxel
/// grid's one voxel: the chain of mesh edges around a line zigzags by about that much (the ball
/// inscribed in the tets around the point, about a third of it on TetGen meshes, holds the
/// zigzag back: a line along (1, 1, 1) through cubeS.mesh came out 32 % too long with it, 2.6 %
/// short with this bound). Length unit: meanEdgeLength.
SingularNetwork tetSingularNetwork(const TetMesh& mesh,
                                   const TetFrames& frames,
                                   const TetSingularities& edges);
} // namespace mf

#endif
