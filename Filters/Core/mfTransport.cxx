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

Eigen::Matrix3d rotationExp(const Eigen::Vector3d& w)
{
  // exp([w]_x) = I + s [w]_x + c [w]_x^2 with s = sin(t)/t, c = (1 - cos(t))/t^2, t = |w|.
  // Below t = 1e-3 the truncated series is exact to ~t^6/5040 < 1e-21, while 1 - cos(t) would
  // already have lost six digits to cancellation.
  const double t2 = w.squaredNorm();
  double s, c;
  if (t2 < 1e-6) {
    s = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0);
    c = 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0);
  } else {
    const double t = std::sqrt(t2);
    s = std::sin(t) / t;
    c = (1.0 - std::cos(t)) / t2;
  }
  // [w]_x^2 = w w^T - |w|^2 I, written out to avoid forming the cross matrix twice.
  Eigen::Matrix3d R;
  const double x = w.x(), y = w.y(), z = w.z();
  R(0, 0) = 1.0 + c * (x * x - t2);
  R(1, 1) = 1.0 + c * (y * y - t2);
  R(2, 2) = 1.0 + c * (z * z - t2);
  R(0, 1) = c * x * y - s * z;
  R(1, 0) = c * x * y + s * z;
  R(0, 2) = c * x * z + s * y;
  R(2, 0) = c * x * z - s * y;
  R(1, 2) = c * y * z - s * x;
  R(2, 1) = c * y * z + s * x;
  return R;
}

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

Eigen::Matrix3d MeshTransporter::pieceW(const WalkPiece& piece, const Eigen::Vector3d& x)
{
  this->collectPieceTets(piece);
  return meanW(*this->Conn, this->PieceTets, x);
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

SegmentTransport transportSegment(const TetMesh& mesh,
                                  const Connection& connection,
                                  const Eigen::Vector3d& q,
                                  const Eigen::Vector3d& p,
                                  const TransportSettings& settings)
{
  MeshTransporter transporter(mesh, connection, settings);
  return transporter.transport(q, p);
}

Eigen::Vector4d quaternionFromRotation(const Eigen::Matrix3d& R)
{
  Eigen::Quaterniond q(R);
  q.normalize();
  Eigen::Vector4d v(q.w(), q.x(), q.y(), q.z());
  if (v[0] < 0.0) {
    v = -v;
  }
  return v;
}

Eigen::Matrix3d rotationFromQuaternion(const Eigen::Vector4d& v)
{
  return Eigen::Quaterniond(v[0], v[1], v[2], v[3]).normalized().toRotationMatrix();
}
} // namespace mf
