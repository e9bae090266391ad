#include "mfFrameExport.h"

#include "mfBoundarySurface.h"
#include "mfConnection.h"
#include "mfError.h"
#include "mfFeatureEdges.h"
#include "mfFrameLevels.h"
#include "mfSingularities.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace mf {
Eigen::Quaterniond sampleFrameRotation(const SHGrid& grid, const Eigen::Vector3d& x)
{
  int base[3];
  double frac[3];
  for (int a = 0; a < 3; ++a) {
    const double u = (x[a] - grid.origin[a]) / grid.spacing[a];
    const int top = std::max(grid.dims[a] - 2, 0);
    base[a] = std::clamp(static_cast<int>(std::floor(u)), 0, top);
    frac[a] = grid.dims[a] > 1 ? std::clamp(u - base[a], 0.0, 1.0) : 0.0;
  }
  SH9 sum = SH9::Zero();
  double weights = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int d[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
    int ijk[3];
    double w = 1.0;
    for (int a = 0; a < 3; ++a) {
      ijk[a] = std::min(base[a] + d[a], grid.dims[a] - 1);
      w *= d[a] ? frac[a] : 1.0 - frac[a];
    }
    const long long id = voxelIndex(grid, ijk[0], ijk[1], ijk[2]);
    if (w > 0.0 && grid.mask[id]) {
      sum += w * grid.sh[id];
      weights += w;
    }
  }
  if (weights <= 0.0 || sum.norm() < 1e-9) {
    // x is next to the boundary of the valid region: use the nearest valid node.
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < grid.dims[2]; ++k)
      for (int j = 0; j < grid.dims[1]; ++j)
        for (int i = 0; i < grid.dims[0]; ++i) {
          const long long id = voxelIndex(grid, i, j, k);
          if (!grid.mask[id])
            continue;
          const Eigen::Vector3d node = grid.centre(i, j, k);
          const double dist = (node - x).squaredNorm();
          if (dist < best) {
            best = dist;
            sum = grid.sh[id];
          }
        }
    if (!std::isfinite(best)) {
      throw InputError("the frame field has no valid voxel");
    }
  }
  return projectOctahedral(sum, 3).rotation;
}

void TetBoundaryOptions::validate() const
{
  FeatureEdgeOptions{this->featureAngle, this->roundingWidth}.validate();
}

namespace {
// The boundary normals of the tets, after the solver's features (mf::BoundarySurface::boxNormals
// fixes a voxel holding a feature): a tet at a feature corner, on a feature edge or with a vertex
// on one (in that order; the lowest id among several) of the mesh's boundary surface is fixed by
// that feature's two face normals, so that the tets around a sharp edge get one frame, as the
// voxels there do; any other tet with boundary faces takes the area-weighted mean line of their
// normals (faces of one tet share an edge, smooth or a knife edge here, so one line; the voxels'
// blend limit is not needed at the scale of one tet).
class TetBoundaryNormals
{
public:
  TetBoundaryNormals(const TetMesh& mesh, const FeatureEdgeOptions& features) : Mesh(mesh)
  {
    if (mesh.boundaryFaces.empty())
      return;
    this->Surface = meshBoundarySurface(mesh, features);
    const FeatureEdges& f = this->Surface.features();
    this->VertexFeature.assign(f.points.size(), -1);
    for (int e : f.featureEdges) // ascending
      for (int v : f.edges[static_cast<std::size_t>(e)].vertices)
        if (this->VertexFeature[static_cast<std::size_t>(v)] < 0)
          this->VertexFeature[static_cast<std::size_t>(v)] = e;
    this->Welded.resize(mesh.points.size());
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
      this->Welded[v] = f.pointId(mesh.points[v]);
  }

  BoundaryNormals of(int t) const
  {
    BoundaryNormals bn;
    if (this->Surface.empty())
      return bn;
    const FeatureEdges& f = this->Surface.features();
    int w[4];
    for (int k = 0; k < 4; ++k)
      w[k] = this->Welded[static_cast<std::size_t>(this->Mesh.tets[t][k])];
    int feature = -1, corner = -1;
    for (int k = 0; k < 4; ++k) {
      const int c = w[k] >= 0 ? f.cornerIndex(w[k]) : -1;
      if (c >= 0 && (corner < 0 || w[k] < f.corners[static_cast<std::size_t>(corner)]))
        corner = c;
    }
    if (corner >= 0)
      feature = f.cornerEdges[static_cast<std::size_t>(corner)];
    for (int i = 0; i < 4 && corner < 0; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int e = w[i] >= 0 && w[j] >= 0 ? f.edgeId(w[i], w[j]) : -1;
        if (e >= 0 && f.edges[static_cast<std::size_t>(e)].isFeature())
          feature = feature < 0 ? e : std::min(feature, e);
      }
    // A tet that touches a feature edge only at a vertex takes it too: else, beside an edge whose
    // dihedral is not a right angle (the bracket's 135-degree chamfer), a tet aligned with one
    // face would meet one aligned with the other, 45 degrees apart, and their matching would be a
    // tie between two rotations.
    int vertexFeature = -1;
    for (int k = 0; k < 4 && corner < 0 && feature < 0; ++k) {
      const int e = w[k] >= 0 ? this->VertexFeature[static_cast<std::size_t>(w[k])] : -1;
      if (e >= 0)
        vertexFeature = vertexFeature < 0 ? e : std::min(vertexFeature, e);
    }
    if (feature < 0)
      feature = vertexFeature; // the lowest id: independent of the tet's vertex order
    if (feature >= 0) {
      const SurfaceEdge& e = f.edges[static_cast<std::size_t>(feature)];
      bn.count = 2;
      bn.n[0] = f.faceNormals[static_cast<std::size_t>(e.faces[0])];
      bn.n[1] = f.faceNormals[static_cast<std::size_t>(e.faces[1])];
      return bn;
    }
    // The boundary faces' mean normal line and centroid (a rounding taken as sharp is looked for
    // about the centroid).
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
    int boundaryFaces = 0;
    for (int k = 0; k < 4; ++k) {
      if (this->Mesh.neighbors[t][k] >= 0)
        continue;
      const auto& v = TetMesh::faceVertices[k];
      const Eigen::Vector3d c = (this->Mesh.vertex(t, v[1]) - this->Mesh.vertex(t, v[0]))
                                  .cross(this->Mesh.vertex(t, v[2]) - this->Mesh.vertex(t, v[0]));
      sum += (sum.dot(c) < 0 ? -1.0 : 1.0) * c; // |c| = twice the area; lines, not directions
      for (int w : v)
        centroid += this->Mesh.vertex(t, w) / 3;
      ++boundaryFaces;
    }
    if (boundaryFaces > 0) {
      const BoundaryNormals rounded = this->Surface.roundedNormals(centroid / boundaryFaces);
      if (rounded.count == 2)
        return rounded;
    }
    if (sum.norm() > 0) {
      bn.count = 1;
      bn.n[0] = sum.normalized();
    }
    return bn;
  }

private:
  const TetMesh& Mesh;
  BoundarySurface Surface;
  std::vector<int> Welded;        // per mesh point: its welded id, -1 off the boundary
  std::vector<int> VertexFeature; // per welded point: its lowest-id feature edge, or -1
};
} // namespace

TetFrameField resampleOntoTets(const TetMesh& mesh,
                               const std::vector<Eigen::Matrix3d>& vertexA,
                               const SHGrid& grid,
                               const Connection* connection,
                               const TransportSettings& settings,
                               const TetBoundaryOptions& boundary)
{
  if (static_cast<int>(vertexA.size()) != mesh.numberOfPoints()) {
    throw InputError("the metric has " + std::to_string(vertexA.size()) + " values for " +
                     std::to_string(mesh.numberOfPoints()) + " mesh points");
  }
  const long long nodes = grid.voxelCount();
  if (nodes <= 0 || static_cast<long long>(grid.sh.size()) != nodes ||
      static_cast<long long>(grid.mask.size()) != nodes) {
    throw InputError("the frame grid's arrays do not match its dimensions");
  }
  boundary.validate();
  std::unique_ptr<TetBoundaryNormals> boundaryNormals;
  if (boundary.align)
    boundaryNormals = std::make_unique<TetBoundaryNormals>(
      mesh, FeatureEdgeOptions{boundary.featureAngle, boundary.roundingWidth});
  TetFrameField result;
  const int n = mesh.numberOfTets();
  result.rotations.resize(n);
  result.frames.resize(n);
  std::vector<Eigen::Vector3d> centroids(n);
  for (int t = 0; t < n; ++t) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    centroids[t].setZero();
    for (int v = 0; v < 4; ++v) {
      centroids[t] += 0.25 * mesh.vertex(t, v);
      A += 0.25 * vertexA[mesh.tets[t][v]];
    }
    result.rotations[t] = sampleFrameRotation(grid, centroids[t]);
    const BoundaryNormals bn = boundaryNormals ? boundaryNormals->of(t) : BoundaryNormals();
    if (bn.count > 0) {
      const BoundaryConstraint c = boundaryConstraint(A, bn);
      result.rotations[t] =
        c.kind == VoxelKind::Fixed
          ? c.fixed
          : AlignedProjector(c.axis).project(frameSH(result.rotations[t])).rotation;
    }
    result.frames[t] = A.inverse() * result.rotations[t].toRotationMatrix();
  }
  if (!connection) {
    return result;
  }
  MeshTransporter transporter(mesh, *connection, settings);
  for (int a = 0; a < n; ++a) {
    for (int k = 0; k < 4; ++k) {
      const int b = mesh.neighbors[a][k];
      if (b <= a) {
        continue; // boundary, or visited from b
      }
      // Through the shared face's centroid: each piece lies in its own closed tet, so the
      // transport is defined on every interior face, also where the straight segment between the
      // centroids would leave a non-convex domain, and it only uses the W of the two tets.
      Eigen::Vector3d face = Eigen::Vector3d::Zero();
      for (int v : TetMesh::faceVertices[k])
        face += mesh.vertex(a, v) / 3.0;
      const SegmentTransport toFace = transporter.transport(centroids[a], face, a);
      const SegmentTransport fromFace = transporter.transport(face, centroids[b], b);
      if (!toFace.valid || !fromFace.valid) {
        ++result.invalidTransports; // only a non-finite W gets here
        continue;
      }
      const SegmentTransport tr{fromFace.rotation * toFace.rotation, true, b};
      const Eigen::Matrix3d Ra = result.rotations[a].toRotationMatrix();
      const Eigen::Matrix3d Rb = result.rotations[b].toRotationMatrix();
      const int g = matchFrames(Ra, tr.rotation, Rb);
      if (g == 0) {
        continue; // identity
      }
      // R_b = R_ab R_a G: column j of R_b is column i of R_ab R_a with sign G(i, j), so vector i
      // of a corresponds to +-vector j of b where G(i, j) = +-1, i.e. the rows of G.
      result.matchings.push_back({a, b, signedAxes(octahedralElement(g).transpose())});
    }
  }
  return result;
}
} // namespace mf
