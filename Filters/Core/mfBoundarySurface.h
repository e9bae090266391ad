#ifndef mfBoundarySurface_h
#define mfBoundarySurface_h
// The boundary normals that constrain the frames of boundary voxels (MATH.md section 5,
// docs/sharp-features.md): from the part of the domain's boundary surface inside each voxel (a
// bucket grid over the boundary faces of the tet mesh), or from the voxel mask alone when there
// is no surface.
#include "mfFeatureEdges.h"
#include "mfParallel.h"
#include "mfTetMesh.h"
#include "mfVoxelGrid.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mf {
/// Unit boundary normals (Euclidean, either sign) of one voxel: count 0 (interior), 1 (one axis
/// along n[0]), 2 or 3 (a feature edge or corner, or an edge or corner of the mask: the frame is
/// fixed by n[0] and n[1]).
struct BoundaryNormals
{
  int count = 0;
  Eigen::Vector3d n[3]{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

/// Normals from the mask alone: the axis directions in which the voxel's neighbour is missing
/// (exact for an axis-aligned box, a staircase for anything else). Empty normals elsewhere.
std::vector<BoundaryNormals> maskBoundaryNormals(const VoxelGrid& grid,
                                                 const std::vector<unsigned char>& mask);

/// Queries on a triangulated boundary surface (the boundary faces of a tet mesh): its sharp
/// features (mfFeatureEdges.h), the normals of the part inside a box, nearest triangles.
/// Triangle orientation does not matter (a frame is aligned with a line, not a direction). Copies
/// share the (immutable) data.
class BoundarySurface
{
public:
  BoundarySurface() = default;
  /// Throws mf::InputError on a non-finite or degenerate (zero-area) triangle, naming it, or on
  /// what classifyFeatureEdges() refuses. insidePoints: see classifyFeatureEdges().
  explicit BoundarySurface(std::vector<std::array<Eigen::Vector3d, 3>> triangles,
                           const FeatureEdgeOptions& features = FeatureEdgeOptions(),
                           const std::vector<Eigen::Vector3d>& insidePoints = {});

  bool empty() const { return !this->D || this->D->triangles.empty(); }
  /// The classified edges (triangle t of the constructor is triangle t there).
  const FeatureEdges& features() const;

  /// The normals of the surface inside the closed box: a feature corner inside it fixes the frame
  /// by the two normals of its corner edge (lowest point id first); else the feature edge with the
  /// longest piece inside (lowest edge id on ties) by its two faces' normals; else the
  /// area-weighted mean line of the triangles' pieces inside (the dominant eigenvector of
  /// sum area_t n_t n_t^T: smooth across the faces of a coarse surface, and one face's normal
  /// where two orthogonal faces share the box); count 0 when the surface misses the box (or only
  /// touches it with zero area and no feature).
  BoundaryNormals boxNormals(const Eigen::AlignedBox3d& box) const;

  /// The options the features were classified with.
  const FeatureEdgeOptions& featureOptions() const;

  /// A rounding taken as sharp (FeatureEdgeOptions::roundingWidth). Take the pieces of the surface
  /// inside the box of side roundingWidth about centre. When they turn by featureAngle degrees or
  /// more (two of their normals that far apart, as a feature edge's two faces) and do not nearly
  /// cancel (a small ball), the result is the frame best aligned with all of them, as count 2 with
  /// its axes in n[0], n[1], n[2]. That frame is the rotation R maximising sum_t area_t sum_i
  /// (R_i . n_t)^4 (mf::projectOctahedral of sum_t area_t Y(n_t)): a fillet between two faces
  /// gives the frame of the edge it rounds, a rounded corner that of the corner. Beside a sharp
  /// edge (in the box, not in the voxel's own, which the feature rule fixes) it is the frame of the
  /// face that dominates the box, with the edge along an axis: what an aligned voxel there settles
  /// to, now fixed. The fit is Euclidean; the solver maps its axes by the metric as it does a
  /// feature's normals. Count 0 otherwise, and always when roundingWidth is 0.
  BoundaryNormals roundedNormals(const Eigen::Vector3d& centre) const;

  /// Unit normals of the triangles nearest to x: every triangle within `tieTolerance` of the
  /// smallest distance counts, normals closer than 30 degrees to an earlier one are merged, and
  /// the result (at most 3, nearest first, ties in lexicographic normal order) is independent of
  /// the triangle order. *distance receives the smallest distance.
  BoundaryNormals nearestNormals(const Eigen::Vector3d& x,
                                 double tieTolerance,
                                 double* distance = nullptr) const;

  /// Whether some triangle lies within distance r of x (closed): the yes-or-no test of the
  /// octree's boundary criterion and of the tet graph's hugging edges, which stops at the first
  /// such triangle instead of searching out to the nearest one.
  bool within(const Eigen::Vector3d& x, double r) const;

private:
  /// Calls visit(t) for the triangles t of the cells around x whose box lies within limit() of x,
  /// shell by shell (the cells of Chebyshev index k = 0, 1, ... from x's clamped cell), until
  /// every unvisited cell is farther than limit() (which visit may lower; negative: stop).
  template<class Visit, class Limit>
  void searchShells(const Eigen::Vector3d& x, Visit visit, Limit limit) const;
  /// The triangles whose bounding boxes meet the box, ascending, each with the area of its part
  /// inside (0 for one that only touches it).
  std::vector<std::pair<int, double>> pieces(const Eigen::AlignedBox3d& box) const;
  struct Data
  {
    std::vector<std::array<Eigen::Vector3d, 3>> triangles;
    std::vector<Eigen::Vector3d> normals;
    FeatureEdgeOptions featureOptions;
    FeatureEdges features;
    // Uniform bucket grid over the triangles' bounding boxes.
    Eigen::Vector3d lower = Eigen::Vector3d::Zero();
    double cell = 1;
    std::array<int, 3> cells{{0, 0, 0}};
    std::vector<int> cellStart; // CSR: triangles of cell c at cellItems[cellStart[c] .. c+1]
    std::vector<int> cellItems;
  };
  std::shared_ptr<const Data> D;
};

/// The boundary faces of a tet mesh (in mesh.boundaryFaces order: triangle t is boundary face t)
/// as a BoundarySurface, each oriented exactly by the vertex of its tet off the face
/// (classifyFeatureEdges' inside points, so cavities are told from the outer boundary).
BoundarySurface meshBoundarySurface(const TetMesh& mesh,
                                    const FeatureEdgeOptions& features = FeatureEdgeOptions());

/// The closed box of voxel v, grown by 1e-6 of its size on every side so that a surface lying on
/// the grid planes (an axis-aligned box meshed over the grid's bounding box) counts for the voxels
/// on both sides despite the round-off of the grid coordinates.
Eigen::AlignedBox3d voxelBox(const VoxelGrid& grid, long long v);

/// Which voxels are boundary voxels and which normal a voxel off the sharp features gets
/// (docs/sharp-features.md, where each choice is measured; the alternatives stay so that each
/// factor can be measured on its own).
struct BoundaryVoxelOptions
{
  enum class Layer : unsigned char
  {
    SurfaceCrossing, ///< the inside voxels whose box (voxelBox()) the surface crosses
    MaskedNeighbour  ///< the inside voxels with a masked (or missing) face neighbour
  };
  Layer layer = Layer::SurfaceCrossing;
  /// Off the features a boundary voxel takes the area-weighted mean line of the surface inside
  /// its box (boxNormals()) where it is at most maxBlend degrees from the normal of the triangle
  /// nearest to the voxel centre, else that triangle's normal: the mean smooths the faces of a
  /// coarse surface, but where it blends faces farther apart (a crease or vertex of the surface in
  /// the voxel, a piece in a corner of its box) it is normal to none of them and costs singular
  /// curves (docs/sharp-features.md). 0: always the nearest triangle's; 90: always the mean.
  double maxBlend = 10;

  /// Throws mf::InputError unless maxBlend is in [0, 90].
  void validate() const;
};

/// The normals of one boundary voxel or octree leaf (box: its closed box, centre: its centre), the
/// one rule of the uniform and the adaptive solve: a feature edge or corner inside the box fixes
/// the frame (boxNormals()); else a rounding taken as sharp about the centre
/// (BoundarySurface::roundedNormals()); else the area-weighted mean of the surface inside the box
/// where it is at most maxBlend degrees from the normal of the triangle nearest to the centre
/// (BoundaryVoxelOptions::maxBlend), else that triangle's normal. Where the surface misses the box:
/// the nearest triangle's normal when nearestWhenMissed, else count 0. tieTolerance: see
/// BoundarySurface::nearestNormals().
BoundaryNormals blendedBoundaryNormals(const BoundarySurface& surface,
                                       const Eigen::AlignedBox3d& box,
                                       const Eigen::Vector3d& centre,
                                       double maxBlend,
                                       bool nearestWhenMissed,
                                       double tieTolerance);

/// Names for the command line ("crossing", "neighbour"); the parser throws mf::InputError naming
/// the accepted values.
const char* layerName(BoundaryVoxelOptions::Layer layer);
BoundaryVoxelOptions::Layer layerFromName(const std::string& name);

/// Normals of the boundary voxels (options.layer), empty normals elsewhere, by
/// blendedBoundaryNormals() (the nearest triangle's normal where the surface misses the box of a
/// MaskedNeighbour voxel). Throws mf::InputError for invalid
/// options or when a MaskedNeighbour voxel finds no triangle.
std::vector<BoundaryNormals> surfaceBoundaryNormals(
  const VoxelGrid& grid,
  const std::vector<unsigned char>& mask,
  const BoundarySurface& surface,
  const BoundaryVoxelOptions& options = BoundaryVoxelOptions(),
  const ParallelFor& parallelFor = ParallelFor());
} // namespace mf

#endif
