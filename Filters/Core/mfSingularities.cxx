#include "mfSingularities.h"

#include "mfError.h"
#include "mfSphericalHarmonics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace mf {
namespace {
// The group as (perm, sign) pairs: column i of G is sign[i] e_{perm[i]}, so
// tr(G^T M) = sum_i sign[i] M(perm[i], i).
struct Group
{
  std::array<Eigen::Matrix3d, 24> matrices;
  std::array<std::array<int, 3>, 24> perm;
  std::array<std::array<double, 3>, 24> sign;
  std::array<std::array<int, 24>, 24> product;
  std::array<int, 24> inverse;
  std::array<int, 24> degrees;
  std::array<Eigen::Vector3d, 24> axis;

  int find(const Eigen::Matrix3d& M) const
  {
    for (int k = 0; k < 24; ++k)
      if ((matrices[k] - M).cwiseAbs().maxCoeff() < 0.5)
        return k;
    return -1;
  }

  Group()
  {
    // Permutations with the identity first and sign patterns with all + first, so element 0 is I.
    const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    int n = 0;
    for (const auto& p : perms)
      for (int s = 0; s < 8; ++s) {
        Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
        std::array<double, 3> sg;
        for (int i = 0; i < 3; ++i) {
          sg[i] = (s >> i) & 1 ? -1.0 : 1.0;
          M(p[i], i) = sg[i];
        }
        if (M.determinant() < 0)
          continue;
        matrices[n] = M;
        perm[n] = {p[0], p[1], p[2]};
        sign[n] = sg;
        ++n;
      }
    for (int a = 0; a < 24; ++a) {
      for (int b = 0; b < 24; ++b)
        product[a][b] = find(matrices[a] * matrices[b]);
      inverse[a] = find(matrices[a].transpose());
      // Integer trace 1 + 2 cos(angle): 3, 1, 0, -1 for 0, 90, 120, 180 degrees.
      const int tr = (int)std::lround(matrices[a].trace());
      degrees[a] = tr == 3 ? 0 : tr == 1 ? 90 : tr == 0 ? 120 : 180;
      const Eigen::Matrix3d& G = matrices[a];
      // vee((G - G^T) / 2) = sin(angle) k: k itself for 90 degrees, (+-1, +-1, +-1) / 2 for 120.
      const Eigen::Vector3d v(
        0.5 * (G(2, 1) - G(1, 2)), 0.5 * (G(0, 2) - G(2, 0)), 0.5 * (G(1, 0) - G(0, 1)));
      if (degrees[a] == 90)
        axis[a] = v;
      else if (degrees[a] == 120)
        axis[a] = v.normalized();
      else if (degrees[a] == 180) {
        // G = 2 k k^T - I: k is the normalised column of (G + I)/2 with the largest diagonal
        // entry (a coordinate axis or a face diagonal); sign: first nonzero component > 0.
        const Eigen::Matrix3d K = 0.5 * (G + Eigen::Matrix3d::Identity());
        int i = 0;
        for (int r = 1; r < 3; ++r)
          if (K(r, r) > K(i, i))
            i = r;
        axis[a] = K.col(i).normalized();
      } else
        axis[a].setZero();
    }
  }
};

const Group& group()
{
  static const Group g;
  return g;
}

void checkElement(int k, const char* what)
{
  if (k < 0 || k >= 24)
    throw InputError(std::string(what) + ": group element " + std::to_string(k) +
                     " is outside [0, 24)");
}

inline int nearest(const Group& G, const Eigen::Matrix3d& M, double* trace)
{
  int best = 0;
  double bestTrace = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 24; ++k) {
    const auto& p = G.perm[k];
    const auto& s = G.sign[k];
    const double t = s[0] * M(p[0], 0) + s[1] * M(p[1], 1) + s[2] * M(p[2], 2);
    if (t > bestTrace) {
      bestTrace = t;
      best = k;
    }
  }
  if (trace)
    *trace = bestTrace;
  return best;
}

bool usableQuaternion(const Eigen::Quaterniond& q)
{
  const double n = q.coeffs().squaredNorm();
  return n > 0 && n < std::numeric_limits<double>::infinity();
}
} // namespace

// ---------------------------------------------------------------------------------------------
const Eigen::Matrix3d& octahedralElement(int k)
{
  checkElement(k, "octahedralElement");
  return group().matrices[k];
}

int octahedralProduct(int a, int b)
{
  checkElement(a, "octahedralProduct");
  checkElement(b, "octahedralProduct");
  return group().product[a][b];
}

int octahedralInverse(int a)
{
  checkElement(a, "octahedralInverse");
  return group().inverse[a];
}

int octahedralAngleDegrees(int k)
{
  checkElement(k, "octahedralAngleDegrees");
  return group().degrees[k];
}

Eigen::Vector3d octahedralAxis(int k)
{
  checkElement(k, "octahedralAxis");
  return group().axis[k];
}

int nearestOctahedral(const Eigen::Matrix3d& M, double* trace)
{
  return nearest(group(), M, trace);
}

int matchFrames(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rab, const Eigen::Matrix3d& Rb)
{
  return nearest(group(), Ra.transpose() * Rab.transpose() * Rb, nullptr);
}

int loopElement(int gab, int gbc, int gcd, int gda)
{
  const Group& G = group();
  for (int k : {gab, gbc, gcd, gda})
    checkElement(k, "loopElement");
  return G.product[G.product[G.product[gab][gbc]][gcd]][gda];
}

int singularityValence(SingularityType type)
{
  return type == SingularityType::Valence3 ? 3 : type == SingularityType::Valence5 ? 5 : 0;
}

LoopClassification classifyLoop(int loopElement,
                                const Eigen::Matrix3d& Ra,
                                const Eigen::Vector3d& normal,
                                double alignmentThreshold)
{
  checkElement(loopElement, "classifyLoop");
  const Group& G = group();
  LoopClassification c;
  c.element = loopElement;
  switch (G.degrees[loopElement]) {
    case 0:
      c.type = SingularityType::Regular;
      return c;
    case 180:
      c.type = SingularityType::HalfTurn;
      return c;
    case 120:
      c.type = SingularityType::Other;
      return c;
    default:
      break;
  }
  const double len = normal.norm();
  if (!(len > 0 && len < std::numeric_limits<double>::infinity())) {
    std::ostringstream msg;
    msg << "classifyLoop: the loop normal (" << normal.transpose() << ") is zero or not finite";
    throw InputError(msg.str());
  }
  // w = R_a k: the +90-degree axis of G_loop (frame-a coordinates) as a direction.
  const Eigen::Vector3d w = Ra * G.axis[loopElement];
  c.alignment = w.dot(normal) / (len * w.norm());
  if (std::abs(c.alignment) < alignmentThreshold)
    c.type = SingularityType::Misaligned;
  else
    c.type = c.alignment < 0 ? SingularityType::Valence3 : SingularityType::Valence5;
  return c;
}

// ---------------------------------------------------------------------------------------------

namespace {
// The arguments of extractSingularities, for its steps.
struct FieldOnGrid
{
  const VoxelGrid& grid;
  const std::vector<Eigen::Quaterniond>& rotations;
  const std::vector<unsigned char>& mask;
  const std::vector<Eigen::Quaterniond>& transports; // 3 per voxel, or empty
  const TransportArrays& arrays;                     // in place, used when transports is empty
  bool inside(int v) const { return mask.empty() || mask[v] != 0; }
  bool curved() const { return !transports.empty() || !arrays.flat(); }
  /// R_{v, v + e_a}.
  Eigen::Quaterniond transport(int v, int a) const
  {
    if (!transports.empty())
      return transports[3 * (size_t)v + a];
    const double* t = arrays.axis[a] + 4 * (size_t)v;
    return Eigen::Quaterniond(t[0], t[1], t[2], t[3]);
  }
};

// Throws mf::InputError on inconsistent sizes, bad spacing or options, or an unusable rotation.
void validateField(const FieldOnGrid& f, const SingularityOptions& options)
{
  const VoxelGrid& grid = f.grid;
  for (int a = 0; a < 3; ++a) {
    if (grid.dims[a] < 1) {
      std::ostringstream msg;
      msg << "singularities: grid dimension " << a << " is " << grid.dims[a] << " (must be >= 1)";
      throw InputError(msg.str());
    }
    if (!(grid.spacing[a] > 0 && grid.spacing[a] < std::numeric_limits<double>::infinity()) ||
        !std::isfinite(grid.origin[a])) {
      std::ostringstream msg;
      msg << "singularities: spacing (" << grid.spacing.transpose() << ") must be positive and "
          << "finite and origin (" << grid.origin.transpose() << ") finite";
      throw InputError(msg.str());
    }
  }
  const long long count = grid.voxelCount();
  if (count > std::numeric_limits<int>::max() / 4)
    throw InputError("singularities: the grid has too many voxels (" + std::to_string(count) + ")");
  if ((long long)f.rotations.size() != count) {
    std::ostringstream msg;
    msg << "singularities: " << f.rotations.size() << " rotations for " << count << " voxels";
    throw InputError(msg.str());
  }
  if (!f.mask.empty() && (long long)f.mask.size() != count) {
    std::ostringstream msg;
    msg << "singularities: mask has " << f.mask.size() << " entries for " << count << " voxels";
    throw InputError(msg.str());
  }
  if (!f.transports.empty() && !f.arrays.flat())
    throw InputError("singularities: transports given both as a vector and in place");
  if (!f.arrays.flat() && (!f.arrays.axis[0] || !f.arrays.axis[1] || !f.arrays.axis[2]))
    throw InputError("singularities: the in-place transports need all three axes");
  if (!f.transports.empty() && (long long)f.transports.size() != 3 * count) {
    std::ostringstream msg;
    msg << "singularities: " << f.transports.size() << " transports for " << count
        << " voxels (need 0 or 3 per voxel)";
    throw InputError(msg.str());
  }
  if (!(options.alignmentThreshold >= 0 && options.alignmentThreshold <= 1))
    throw InputError("singularities: alignmentThreshold " +
                     std::to_string(options.alignmentThreshold) + " is outside [0, 1]");
  for (int v = 0; v < (int)count; ++v)
    if (f.inside(v) && !usableQuaternion(f.rotations[v]))
      throw InputError("singularities: the rotation of " + voxelName(grid, v, false) +
                       " is zero or not finite");
}

// The matchings of every pair (v, v + e_axis) with both voxels inside: G index at [3 v + axis],
// or -1. Done once per pair (each pair lies on 4 loops), from quaternions:
// M = R_v^T T^T R_w  <->  conj(q_v) conj(t) q_w.
// rotationMatrix() divides by |q|^2, so the quaternions need no normalisation here.
// *minTrace: the smallest maximal trace (<-> the largest matching residual).
std::vector<signed char> matchPairs(const FieldOnGrid& f, double* minTrace)
{
  const VoxelGrid& grid = f.grid;
  const int nx = grid.dims[0], ny = grid.dims[1], nz = grid.dims[2];
  const int stride[3] = {1, nx, nx * ny};
  const Group& G = group();
  std::vector<signed char> match(3 * (size_t)grid.voxelCount(), -1);
  *minTrace = 3;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int v = grid.index(i, j, k);
        if (!f.inside(v))
          continue;
        const int ijk[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          if (ijk[a] + 1 >= grid.dims[a])
            continue;
          const int w = v + stride[a];
          if (!f.inside(w))
            continue;
          Eigen::Quaterniond m = f.rotations[v].conjugate();
          if (f.curved()) {
            const Eigen::Quaterniond t = f.transport(v, a);
            if (!usableQuaternion(t)) {
              throw InputError("singularities: the transport from " + voxelName(grid, v, false) +
                               " along axis " + std::to_string(a) + " is zero or not finite");
            }
            m = m * t.conjugate();
          }
          m = m * f.rotations[w];
          double tr;
          match[3 * (size_t)v + a] = (signed char)nearest(G, rotationMatrix(m), &tr);
          *minTrace = std::min(*minTrace, tr);
        }
      }
  return match;
}

// Point indices of the voxel corners used by singular edges, created on first use.
class CornerPoints
{
public:
  CornerPoints(const VoxelGrid& grid, std::vector<Eigen::Vector3d>& points)
    : Grid(grid), Points(points)
  {
  }
  int operator()(const int c[3])
  {
    const size_t nx = Grid.dims[0] + 1, ny = Grid.dims[1] + 1, nz = Grid.dims[2] + 1;
    if (this->Index.empty())
      this->Index.assign(nx * ny * nz, -1);
    const size_t id = c[0] + nx * (c[1] + ny * c[2]);
    if (this->Index[id] < 0) {
      this->Index[id] = (int)this->Points.size();
      this->Points.push_back(Grid.corner(c[0], c[1], c[2]));
    }
    return this->Index[id];
  }

private:
  const VoxelGrid& Grid;
  std::vector<Eigen::Vector3d>& Points;
  std::vector<int> Index; // corner linear index -> point index, -1 if unused
};

// Tests every loop around edges along axis a and adds its singular edges to out. With
// (b, c) = (a + 1, a + 2) mod 3 the loop is v0 -> v0 + e_b -> v0 + e_b + e_c -> v0 + e_c -> v0,
// whose right-hand normal is e_b x e_c = e_a. The largest holonomy is tracked as
// sin^2(angle/2) = |vec|^2 / |H|^2 in *maxHolonomySin2 (monotone in the angle), so that the loop
// needs no trigonometry; the angle itself only for singular edges.
void testLoops(const FieldOnGrid& f,
               const std::vector<signed char>& match,
               const SingularityOptions& options,
               int a,
               CornerPoints& pointOf,
               double* maxHolonomySin2,
               SingularityGraph& out)
{
  const VoxelGrid& grid = f.grid;
  const int nx = grid.dims[0], ny = grid.dims[1], nz = grid.dims[2];
  const int stride[3] = {1, nx, nx * ny};
  const Group& G = group();
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  Eigen::Vector3d nuWorld = Eigen::Vector3d::Zero();
  nuWorld[a] = 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int ijk[3] = {i, j, k};
        if (ijk[b] + 1 >= grid.dims[b] || ijk[c] + 1 >= grid.dims[c])
          continue;
        const int v0 = grid.index(i, j, k);
        const int v1 = v0 + stride[b], v3 = v0 + stride[c], v2 = v1 + stride[c];
        if (!f.inside(v0) || !f.inside(v1) || !f.inside(v2) || !f.inside(v3))
          continue;
        ++out.loopsTested;
        const int g01 = match[3 * (size_t)v0 + b], g12 = match[3 * (size_t)v1 + c];
        const int g32 = match[3 * (size_t)v3 + b], g03 = match[3 * (size_t)v0 + c];
        const int gl = G.product[G.product[G.product[g01][g12]][G.inverse[g32]]][G.inverse[g03]];
        double holonomy = 0;
        if (f.curved()) {
          // H = R_30 R_23 R_12 R_01 with R_23 = T(v3, b)^T, R_30 = T(v0, c)^T.
          const Eigen::Quaterniond H = f.transport(v0, c).conjugate() *
                                       f.transport(v3, b).conjugate() * f.transport(v1, c) *
                                       f.transport(v0, b);
          const double n2 = H.coeffs().squaredNorm();
          if (n2 > 0)
            *maxHolonomySin2 = std::max(*maxHolonomySin2, H.vec().squaredNorm() / n2);
          if (gl != 0)
            holonomy = rotationAngle(H);
        }
        if (gl == 0)
          continue;
        const Eigen::Vector3d nu =
          options.localDirection ? options.localDirection(v0, nuWorld) : nuWorld;
        SingularEdge e;
        e.axis = a;
        e.voxel = {i, j, k};
        e.loop = classifyLoop(gl, rotationMatrix(f.rotations[v0]), nu, options.alignmentThreshold);
        e.holonomyAngle = holonomy;
        e.length = grid.spacing[a];
        int lo[3] = {i, j, k};
        lo[b] += 1;
        lo[c] += 1;
        int hi[3] = {lo[0], lo[1], lo[2]};
        hi[a] += 1;
        e.points = {pointOf(lo), pointOf(hi)};
        out.edges.push_back(e);
        ++out.edgeCounts[(int)e.loop.type];
        out.totalLength += e.length;
      }
}

// extractSingularities of either transport form.
SingularityGraph extract(const FieldOnGrid& field, const SingularityOptions& options)
{
  const VoxelGrid& grid = field.grid;
  validateField(field, options);
  double minTrace;
  const std::vector<signed char> match = matchPairs(field, &minTrace);
  SingularityGraph out;
  out.maxResidualAngle = std::acos(std::max(-1.0, std::min(1.0, 0.5 * (minTrace - 1))));
  CornerPoints pointOf(grid, out.points);
  double maxHolonomySin2 = 0;
  for (int a = 0; a < 3; ++a)
    testLoops(field, match, options, a, pointOf, &maxHolonomySin2, out);
  out.maxHolonomyAngle = 2 * std::asin(std::sqrt(std::min(1.0, maxHolonomySin2)));
  return out;
}
} // namespace

SingularityGraph extractSingularities(const VoxelGrid& grid,
                                      const std::vector<Eigen::Quaterniond>& rotations,
                                      const std::vector<unsigned char>& mask,
                                      const std::vector<Eigen::Quaterniond>& transports,
                                      const SingularityOptions& options)
{
  const TransportArrays none;
  return extract(FieldOnGrid{grid, rotations, mask, transports, none}, options);
}

SingularityGraph extractSingularitiesInPlace(const VoxelGrid& grid,
                                             const std::vector<Eigen::Quaterniond>& rotations,
                                             const std::vector<unsigned char>& mask,
                                             const TransportArrays& transports,
                                             const SingularityOptions& options)
{
  const std::vector<Eigen::Quaterniond> none;
  return extract(FieldOnGrid{grid, rotations, mask, none, transports}, options);
}
} // namespace mf
