#include "mfTransport.h"

#include "mfError.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <sstream>

namespace mf {
namespace {
/// The tie rule's W: the mean of W over the given tets (one tet: its W, no arithmetic).
Eigen::Matrix3d meanW(const Connection& conn,
                      const std::vector<int>& tets,
                      const Eigen::Vector3d& x)
{
  if (tets.size() == 1) {
    return conn.W(tets[0], x);
  }
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (int t : tets) {
    sum += conn.W(t, x);
  }
  return sum / static_cast<double>(tets.size());
}
} // namespace

MeshTransporter::MeshTransporter(const TetMesh& mesh,
                                 const Connection& connection,
                                 const TransportSettings& settings)
  : Mesh(&mesh), Conn(&connection), Settings(settings), Walker(mesh)
{
  if (connection.numberOfTets() != mesh.numberOfTets() ||
      connection.numberOfPoints() != mesh.numberOfPoints()) {
    std::ostringstream msg;
    msg << "transport: the connection was built for " << connection.numberOfTets() << " tets and "
        << connection.numberOfPoints() << " points, the mesh has " << mesh.numberOfTets() << " and "
        << mesh.numberOfPoints();
    throw InputError(msg.str());
  }
  if (!(settings.epsilon > 0.0) || !std::isfinite(settings.epsilon)) {
    std::ostringstream msg;
    msg << "transport: epsilon must be finite and > 0, got " << settings.epsilon;
    throw InputError(msg.str());
  }
  if (settings.maxDepth < 1 || settings.maxDepth > 40) {
    std::ostringstream msg;
    msg << "transport: the subdivision depth cap must be in [1, 40], got " << settings.maxDepth;
    throw InputError(msg.str());
  }
  if (connection.scheme() == ConnectionScheme::PiecewiseConstant) {
    this->Transitions.reset(new PiecewiseConstantTransitions(mesh, connection.tetMetricSqrt()));
  }
}

void MeshTransporter::collectPieceTets(const WalkPiece& piece)
{
  if (piece.supportDimension() == 3) {
    this->PieceTets.assign(1, piece.tet);
    return;
  }
  tetsContainingPiece(*this->Mesh, piece, this->PieceTets);
  // Sum in a geometric order, not in id order: floating-point addition is not associative, and
  // the result must not change when the cells are renumbered.
  const TetMesh& mesh = *this->Mesh;
  std::sort(this->PieceTets.begin(), this->PieceTets.end(), [&mesh](int a, int b) {
    return mesh.geometricallyPrecedes(a, b);
  });
}

SegmentTransport MeshTransporter::transport(const Eigen::Vector3d& q,
                                            const Eigen::Vector3d& p,
                                            int startHint)
{
  SegmentTransport result;
  if (!q.allFinite() || !p.allFinite()) {
    std::ostringstream msg;
    msg << "transport: segment (" << q.transpose() << ") -> (" << p.transpose()
        << ") has a non-finite coordinate";
    throw InputError(msg.str());
  }
  if (q == p) {
    // No length, no rotation; defined iff the point is in the domain.
    this->Pieces.clear();
    result.endTet = this->Mesh->locate(q);
    result.valid = result.endTet >= 0;
    return result;
  }
  result.endTet = this->Walker.walk(q, p, this->Pieces, startHint);
  if (this->Transitions) {
    const SegmentTransport t = this->transportPiecewiseConstant(q, p);
    result.rotation = t.rotation;
    result.valid = t.valid;
    return result;
  }

  const std::vector<int>& tets = this->PieceTets;
  const Connection& conn = *this->Conn;
  auto W = [&tets, &conn](const Eigen::Vector3d& x) { return meanW(conn, tets, x); };

  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (const WalkPiece& piece : this->Pieces) {
    if (!piece.inside) {
      return result; // undefined through the void: invalid, identity
    }
    // (1 - t) q + t p is exact at both ends (t = 0 gives q, t = 1 gives p), unlike q + t (p - q).
    const Eigen::Vector3d a = (1.0 - piece.tIn) * q + piece.tIn * p;
    const Eigen::Vector3d b = (1.0 - piece.tOut) * q + piece.tOut * p;
    this->collectPieceTets(piece);
    R = transportStraight(W, a, b, this->Settings, &this->Stats) * R;
  }
  if (!R.allFinite()) {
    return result; // counted in Stats.nonFinite by the subdivision
  }
  result.rotation = R;
  result.valid = true;
  return result;
}

SegmentTransport MeshTransporter::transportPiecewiseConstant(const Eigen::Vector3d& q,
                                                             const Eigen::Vector3d& p)
{
  SegmentTransport result;
  int current = this->Mesh->findTet(q);
  const int last = this->Mesh->findTet(p);
  if (current < 0 || last < 0) {
    return result;
  }
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity(), step;
  for (const WalkPiece& piece : this->Pieces) {
    if (!piece.inside) {
      return result; // undefined through the void
    }
    if (piece.tet != current) {
      if (!this->Transitions->transition(current, piece.tet, step)) {
        return result;
      }
      R = step * R;
      ++this->Stats.steps;
      current = piece.tet;
    }
  }
  if (last != current) {
    if (!this->Transitions->transition(current, last, step)) {
      return result;
    }
    R = step * R;
    ++this->Stats.steps;
  }
  if (!R.allFinite()) {
    ++this->Stats.nonFinite;
    return result;
  }
  result.rotation = R;
  result.valid = true;
  return result;
}

SegmentTransport transportSegment(const TetMesh& mesh,
                                  const Connection& connection,
                                  const Eigen::Vector3d& q,
                                  const Eigen::Vector3d& p,
                                  const TransportSettings& settings)
{
  MeshTransporter transporter(mesh, connection, settings);
  return transporter.transport(q, p);
}
} // namespace mf
