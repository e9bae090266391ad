#ifndef mfSingularGraph_h
#define mfSingularGraph_h
// The singular graph of a frame field: what a user reads off a frame field (MATH.md s6).
//
// The builder works on a SingularNetwork: singular edges between points, each with its loop
// element and the frame it was classified in, from any discretisation. Two make one:
// voxelSingularNetwork() from the dual edges of a voxel field (below) and tetSingularNetwork()
// (mfTetSingularities.h) from the singular edges of a per-tet field on a tet mesh.
//
// extractSingularities (mfSingularities.h) finds the singular dual edges, each classified by its
// own 4-voxel loop. Those edges are a staircase on the voxel-corner lattice: a singular line that
// runs diagonally through the grid jogs at every voxel, and a jog edge's own axis is far from the
// line's direction. Classifying each edge against its own axis therefore makes the type depend on
// the angle between the line and the voxel faces. This file builds the graph a hex mesher sees:
//
//  * nodes: corners where the number of singular edges is not 2 -- junctions (degree >= 3),
//    boundary ends (degree 1 at a corner touching a voxel outside the domain or the grid) and
//    interior ends (degree 1 inside the domain: a correct field has none; reported as defects);
//  * curves: maximal chains of singular edges between nodes (closed loops allowed), whatever the
//    per-edge types -- a singular curve's holonomy is conserved along it, so two pieces meeting at
//    a degree-2 corner are one curve;
//  * geometry: the staircase smoothed at sub-voxel accuracy. Taubin's lambda|mu smoothing (a
//    low-pass filter that does not shrink: it removes the staircase's one-voxel periods and keeps
//    the curve's shape), with the nodes fixed and every point kept inside the 8 voxels around its
//    original corner, i.e. inside the voxels the raw curve touches (SingularNetwork::smoothingBox;
//    a tet mesh bounds its points by a ball instead, SingularNetwork::smoothingRadius). The
//    geometric length is that polyline's length; the raw (staircase) length is kept too. A diagonal
//    staircase is 3 / sqrt(3) times longer than its line; the smoothed length converges to the
//    line's;
//  * ONE type per curve: every quarter-turn edge is classified against the smoothed curve's
//    tangent instead of its own axis (w = R_a k, the rotation axis of G_loop, dotted with the
//    tangent in the frame's coordinates), and the curve takes the length-weighted majority of its
//    edges: valence 3 or 5 for quarter turns (sign of the mean alignment), half turn, or other
//    (120-degree loops, and quarter turns whose axis stays far from the curve).
#include "mfSingularities.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace mf {

enum class SingularNodeType : int
{
  Junction = 0,    ///< degree >= 3
  BoundaryEnd = 1, ///< degree 1 (or 2 of a curve that stops there) on the domain boundary
  InteriorEnd = 2  ///< degree 1 inside the domain: a defect of the field
};
constexpr int SingularNodeTypeCount = 3;

struct SingularNode
{
  int point = -1; ///< index into SingularNetwork::points (a voxel corner or a mesh vertex; of
                  ///< a contracted junction core: its first point)
  Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< a contracted core: the mean corner
  SingularNodeType type = SingularNodeType::Junction;
  int degree = 0; ///< curve ends at the node
};

struct SingularGraphCurve
{
  std::vector<int> edges;                ///< indices into SingularNetwork::edges, in order
  std::vector<int> points;               ///< raw points (SingularNetwork::points), in order
  std::vector<Eigen::Vector3d> smoothed; ///< the same number of points, smoothed (world)
  std::array<int, 2> nodes{{-1, -1}};    ///< first and last node (-1 -1 for a closed loop)
  bool closed = false;
  SingularityType type = SingularityType::Regular; ///< Valence3, Valence5, HalfTurn or Other
  double alignment = 0; ///< length-weighted mean of w.t over its quarter-turn edges, in [-1, 1]
  double length = 0;    ///< geometric length (of the smoothed polyline, ends at its nodes)
  double rawLength = 0; ///< staircase length (sum of its edges)
};

struct SingularGraphOptions
{
  /// |mean w.t| below this types a quarter-turn curve Other (its rotation axis is not along it).
  double alignmentThreshold = 0.5;
  /// Taubin lambda|mu pairs (0: the raw staircase).
  int smoothingIterations = 20;
  /// Junction cores: a curve of type Other between two junctions whose raw length is at most this
  /// many SingularNetwork::lengthUnit (a voxel: its largest spacing) is contracted, and its
  /// junctions become one. On a grid a junction where curves of different axes meet can be resolved
  /// as two degree-3 corners joined by one dual edge whose loop carries the product of two quarter
  /// turns (a 120-degree turn): that edge is the junction itself, not a curve. 0 keeps every such
  /// link.
  double junctionCoreLength = 2;
};

struct SingularGraph
{
  std::vector<SingularNode> nodes;
  std::vector<SingularGraphCurve> curves; ///< open curves from nodes in order, then closed loops
  std::array<int, SingularityTypeCount> curveCounts{{}}; ///< per type (Regular, Misaligned: 0)
  std::array<double, SingularityTypeCount> curveLengths{{}};
  std::array<int, SingularNodeTypeCount> nodeCounts{{}};
  double totalLength = 0;
  double totalRawLength = 0;
};

/// A singular edge as the graph builder sees it.
struct SingularNetworkEdge
{
  /// Indices into SingularNetwork::points; the loop around the edge turns right-handed about
  /// points[1] - points[0].
  std::array<int, 2> points{{-1, -1}};
  int element = 0;                                 ///< G_loop (mfSingularities.h)
  SingularityType type = SingularityType::Regular; ///< its own loop's type (the raw output)
  double length = 0;
  /// The tangent used where the smoothed curve has none (points[0] -> points[1], unit).
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  /// w = R_a k: the +90-degree axis of a quarter-turn G_loop in the local coordinates of the
  /// loop's first frame a (zero for the other angles).
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  /// A world direction d is toLocal * d in those coordinates (A_a for frames F = A^-1 R).
  Eigen::Matrix3d toLocal = Eigen::Matrix3d::Identity();
};

struct SingularNetwork
{
  std::vector<Eigen::Vector3d> points;   ///< world positions
  std::vector<unsigned char> onBoundary; ///< per point: a degree-1 node here is a boundary end
  /// Per point: the smoothed point stays within +-smoothingBox of it (componentwise) ...
  std::vector<Eigen::Vector3d> smoothingBox;
  /// ... and within this distance of it (empty: no such bound).
  std::vector<double> smoothingRadius;
  std::vector<SingularNetworkEdge> edges;
  double lengthUnit = 1; ///< the unit of SingularGraphOptions::junctionCoreLength
};

/// Builds the graph of a network. Throws mf::InputError on inconsistent sizes, an edge point
/// out of range, or options out of range.
SingularGraph buildSingularGraph(const SingularNetwork& network,
                                 const SingularGraphOptions& options = SingularGraphOptions());

/// The network of extractSingularities's dual edges. grid, rotations, mask and
/// extraction.localDirection must be the ones the edges were extracted with (rotations: the voxel
/// frames' R; mask: empty = every voxel inside; localDirection must be linear in the direction).
/// Boundary points: corners touching a voxel outside the grid or the mask; smoothing box: one
/// voxel; length unit: the largest spacing. Throws mf::InputError on inconsistent sizes.
SingularNetwork voxelSingularNetwork(const SingularityGraph& edges,
                                     const VoxelGrid& grid,
                                     const std::vector<Eigen::Quaterniond>& rotations,
                                     const std::vector<unsigned char>& mask,
                                     const SingularityOptions& extraction);

/// buildSingularGraph(voxelSingularNetwork(edges, grid, rotations, mask, extraction), options).
SingularGraph buildSingularGraph(const SingularityGraph& edges,
                                 const VoxelGrid& grid,
                                 const std::vector<Eigen::Quaterniond>& rotations,
                                 const std::vector<unsigned char>& mask,
                                 const SingularityOptions& extraction,
                                 const SingularGraphOptions& options = SingularGraphOptions());

} // namespace mf

#endif
