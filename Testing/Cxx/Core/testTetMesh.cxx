// Tests of mfTetMesh: validation, face adjacency, boundary faces, vertex stars, exact point
// location (against brute force over all tets) and the tie-break rule of findTet (against an
// explicit tiny translation, and under cell renumbering / vertex permutation).
#include "mfError.h"
#include "mfExpectInputError.h"
#include "mfTetMesh.h"
#include "mfWalkReference.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

using Eigen::Vector3d;

namespace {
std::vector<int> bruteForceLocate(const mf::TetMesh& mesh, const Vector3d& x)
{
  std::vector<int> r;
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    if (mesh.pointSimplex(t, x) != 0) {
      r.push_back(t);
    }
  }
  return r;
}

std::set<int> faceOf(const mf::TetMesh& mesh, int t, int k)
{
  std::set<int> f;
  for (int j = 0; j < 4; ++j) {
    if (j != k) {
      f.insert(mesh.tets[t][j]);
    }
  }
  return f;
}
} // namespace

TEST(TetMesh, NormalisesOrientationAndKeepsCellIds)
{
  std::vector<Vector3d> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  // Cell 0 negatively oriented, cell 1 positively: both shared face (1, 2, 3).
  const mf::TetMesh mesh = mf::TetMesh::create(pts, {{0, 1, 3, 2}, {1, 2, 3, 4}});
  EXPECT_EQ(mesh.inputOrientation[0], -1);
  EXPECT_EQ(mesh.inputOrientation[1], 1);
  for (int t = 0; t < 2; ++t) {
    EXPECT_GT(mesh.volume(t), 0.0);
  }
  EXPECT_NEAR(mesh.volume(0), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(mesh.volume(1), 1.0 / 3.0, 1e-15);
  // Face adjacency: the face opposite point 0 in cell 0 is shared with cell 1.
  int k0 = -1;
  for (int k = 0; k < 4; ++k) {
    if (mesh.tets[0][k] == 0) {
      k0 = k;
    }
  }
  EXPECT_EQ(mesh.neighbors[0][k0], 1);
  EXPECT_EQ(mesh.tets[1][mesh.neighborLocal[0][k0]], 4);
  EXPECT_EQ(mesh.boundaryFaces.size(), 6u);
}

TEST(TetMesh, RejectsBadInput)
{
  std::vector<Vector3d> pts = {
    {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {-1, -1, -1}, {2, 0, 0}};
  EXPECT_THROW(mf::TetMesh::create(pts, {{0, 1, 2, 7}}), mf::InputError); // index
  EXPECT_THROW(mf::TetMesh::create(pts, {{0, 1, 2, 2}}), mf::InputError); // repeat
  EXPECT_THROW(mf::TetMesh::create(pts, {{0, 1, 6, 2}}), mf::InputError); // flat
  auto bad = pts;
  bad[3].z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(mf::TetMesh::create(bad, {{0, 1, 2, 3}}), mf::InputError);
  // Three cells on one face: not a manifold.
  mftest::expectInputError(
    [&] {
      mf::TetMesh::create(pts, {{1, 2, 3, 0}, {1, 2, 3, 4}, {1, 2, 3, 5}});
    },
    {"shared by 3 cells"});
  // Two cells on the same side of their common face: overlapping.
  mftest::expectInputError(
    [&] {
      mf::TetMesh::create(pts, {{1, 2, 3, 0}, {1, 2, 3, 5}});
    },
    {"overlap"});
}

TEST(TetMesh, LatticeAdjacencyBoundaryAndStars)
{
  for (int split : {5, 6}) {
    const int n = 4;
    const mf::TetMesh mesh = mfref::latticeMesh(n, split);
    ASSERT_EQ(mesh.numberOfTets(), split * n * n * n);
    int interiorFaces = 0;
    for (int t = 0; t < mesh.numberOfTets(); ++t) {
      for (int k = 0; k < 4; ++k) {
        const int nb = mesh.neighbors[t][k];
        if (nb < 0) {
          continue;
        }
        ++interiorFaces;
        const int kn = mesh.neighborLocal[t][k];
        EXPECT_EQ(mesh.neighbors[nb][kn], t);
        EXPECT_EQ(mesh.neighborLocal[nb][kn], k);
        EXPECT_EQ(faceOf(mesh, t, k), faceOf(mesh, nb, kn));
      }
    }
    // Each cube face is split into 2 triangles: 12 n^2 boundary triangles of total area 6 n^2.
    ASSERT_EQ(static_cast<int>(mesh.boundaryFaces.size()), 12 * n * n);
    EXPECT_EQ(interiorFaces + static_cast<int>(mesh.boundaryFaces.size()), 4 * mesh.numberOfTets());
    double area = 0.0;
    const Vector3d centre(n / 2.0, n / 2.0, n / 2.0);
    for (const auto& f : mesh.boundaryFaces) {
      const Vector3d& a = mesh.points[f.vertices[0]];
      const Vector3d& b = mesh.points[f.vertices[1]];
      const Vector3d& c = mesh.points[f.vertices[2]];
      const Vector3d n2 = (b - a).cross(c - a);
      area += 0.5 * n2.norm();
      EXPECT_NEAR((n2.normalized() - f.normal).norm(), 0.0, 1e-15);
      // Outward: the normal of a face of the box is the axis direction pointing away from it.
      EXPECT_GT(f.normal.dot((a + b + c) / 3.0 - centre), 0.0);
      EXPECT_NEAR(f.normal.cwiseAbs().maxCoeff(), 1.0, 1e-15);
      EXPECT_EQ(mesh.neighbors[f.tet][f.local], -1);
    }
    EXPECT_NEAR(area, 6.0 * n * n, 1e-12);
    // Vertex stars: ascending, complete, and of the known size at an interior vertex
    // (Kuhn: 24 tets around every interior vertex).
    for (int v = 0; v < mesh.numberOfPoints(); ++v) {
      const auto b = mesh.vertexTets.begin() + mesh.vertexTetOffsets[v];
      const auto e = mesh.vertexTets.begin() + mesh.vertexTetOffsets[v + 1];
      EXPECT_TRUE(std::is_sorted(b, e));
      for (auto it = b; it != e; ++it) {
        const auto& t = mesh.tets[*it];
        EXPECT_NE(std::find(t.begin(), t.end(), v), t.end());
      }
    }
    if (split == 6) {
      const int centreId = (2 * (n + 1) + 2) * (n + 1) + 2;
      EXPECT_EQ(mesh.vertexTetOffsets[centreId + 1] - mesh.vertexTetOffsets[centreId], 24);
    }
  }
}

TEST(TetMesh, GridCellsAreSmall)
{
  // The locator is a grid, not a scan: on a 21,877-tet mesh a cell lists a few dozen tets.
  const mf::TetMesh mesh = mfref::meditMesh(std::string(METRICFIELDS_DATA_DIR) + "/cubeM.mesh");
  const auto& g = mesh.grid;
  const int cells = g.dims[0] * g.dims[1] * g.dims[2];
  EXPECT_GT(cells, 1000);
  int largest = 0;
  for (int c = 0; c < cells; ++c) {
    largest = std::max(largest, g.cellOffsets[c + 1] - g.cellOffsets[c]);
  }
  EXPECT_LT(largest, 200);
  EXPECT_LT(static_cast<double>(g.cellTets.size()) / cells, 40.0);
}

TEST(TetMesh, LocationMatchesBruteForce)
{
  std::mt19937_64 rng(3);
  struct Case
  {
    std::string name;
    mf::TetMesh mesh;
  };
  std::vector<Case> cases;
  cases.push_back({"Kuhn", mfref::latticeMesh(4, 6)});
  cases.push_back({"5-tet", mfref::latticeMesh(4, 5)});
  cases.push_back({"jittered", mfref::latticeMesh(4, 6, 0.15, 9)});
  cases.push_back(
    {"octopus", mfref::meditMesh(std::string(METRICFIELDS_DATA_DIR) + "/octopus-low.mesh")});
  for (const auto& c : cases) {
    const mf::TetMesh& mesh = c.mesh;
    Vector3d lo = mesh.grid.lower, hi = mesh.grid.upper;
    std::vector<Vector3d> queries;
    // Random points (some outside), lattice points on a half grid (vertices, edge midpoints,
    // face centres, cube centres), the mesh vertices and edge midpoints.
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 2000; ++i) {
      Vector3d x;
      for (int a = 0; a < 3; ++a) {
        x[a] = lo[a] - 0.1 * (hi[a] - lo[a]) + 1.2 * (hi[a] - lo[a]) * u(rng);
      }
      queries.push_back(x);
    }
    for (int k = -1; k <= 9; ++k) {
      for (int j = -1; j <= 9; ++j) {
        for (int i = -1; i <= 9; ++i) {
          queries.push_back(Vector3d(i, j, k) / 2.0);
        }
      }
    }
    for (int t = 0; t < mesh.numberOfTets(); t += 7) {
      queries.push_back(mesh.vertex(t, 0));
      queries.push_back(0.5 * (mesh.vertex(t, 1) + mesh.vertex(t, 2)));
    }
    std::vector<int> all;
    int shared = 0, outside = 0;
    for (const auto& x : queries) {
      mesh.locateAll(x, all);
      const std::vector<int> expected = bruteForceLocate(mesh, x);
      ASSERT_EQ(all, expected) << c.name << " at " << x.transpose();
      std::uint8_t simplex = 0;
      const int one = mesh.locate(x, &simplex);
      if (expected.empty()) {
        EXPECT_EQ(one, -1);
        EXPECT_EQ(mesh.findTet(x), -1);
        ++outside;
        continue;
      }
      EXPECT_TRUE(std::binary_search(expected.begin(), expected.end(), one));
      EXPECT_EQ(simplex, mesh.pointSimplex(one, x));
      const int preferred = mesh.findTet(x);
      EXPECT_TRUE(std::binary_search(expected.begin(), expected.end(), preferred));
      std::vector<int> incident;
      mesh.incidentTets(one, simplex, incident);
      EXPECT_EQ(incident, expected) << c.name << " at " << x.transpose();
      shared += expected.size() > 1;
    }
    EXPECT_GT(shared, 100) << c.name;
    EXPECT_GT(outside, 100) << c.name;
  }
}

TEST(TetMesh, FindTetFollowsTheTranslationRule)
{
  // On integer lattices the symbolic translation eps (1, delta, delta^2) can be replaced by a
  // concrete tiny one: no lattice face plane passes between x and x + 2^-20 (1, 2^-10, 2^-20)
  // for these coordinates, so the tet containing the translate is the preferred one.
  const Vector3d d(1.0, std::ldexp(1.0, -10), std::ldexp(1.0, -20));
  const double eps = std::ldexp(1.0, -20);
  for (int split : {5, 6}) {
    const mf::TetMesh mesh = mfref::latticeMesh(4, split);
    int checked = 0;
    for (int k = 1; k <= 7; ++k) {
      for (int j = 1; j <= 7; ++j) {
        for (int i = 1; i <= 7; ++i) {
          const Vector3d x = Vector3d(i, j, k) / 2.0; // interior vertices, edges, faces, centres
          const int t = mesh.findTet(x);
          ASSERT_GE(t, 0);
          EXPECT_EQ(mesh.pointSimplex(t, x + eps * d), 15)
            << "split " << split << " at " << x.transpose();
          ++checked;
        }
      }
    }
    EXPECT_EQ(checked, 343);
  }
}

TEST(TetMesh, FindTetIsIndependentOfCellOrder)
{
  const mf::TetMesh mesh = mfref::latticeMesh(4, 6);
  std::mt19937_64 rng(17);
  std::vector<int> perm(mesh.numberOfTets());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<std::array<int, 4>> tets(mesh.numberOfTets());
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    auto v = mesh.tets[t];
    std::shuffle(v.begin(), v.end(), rng);
    tets[perm[t]] = v;
  }
  const mf::TetMesh other = mf::TetMesh::create(mesh.points, tets);
  int checked = 0;
  for (int k = 0; k <= 16; ++k) {
    for (int j = 0; j <= 16; ++j) {
      for (int i = 0; i <= 16; ++i) {
        // Quarter grid: vertices, edges, faces, interiors, and the boundary (fallback rule).
        const Vector3d x = Vector3d(i, j, k) / 4.0;
        const int a = mesh.findTet(x), b = other.findTet(x);
        ASSERT_GE(a, 0);
        EXPECT_EQ(perm[a], b) << x.transpose();
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 17 * 17 * 17);
}
