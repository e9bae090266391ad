// Tests of the exact segment walk (mfSegmentWalk) against an independent exact reference
// (mfWalkReference.h: integer / big-integer rational arithmetic, brute force over the tets near
// the segment). Zero mismatches is the only passing result: the pieces must be the reference's
// partition of [0, 1] into stretches of constant support, with the same support sets, the same
// interior-crossed tets, t within 1e-9, and the tie-break rule evaluated independently.
#include "mfError.h"
#include "mfSegmentWalk.h"
#include "mfTetMesh.h"
#include "mfWalkReference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>

using Eigen::Vector3d;
using mfref::Segment;
using mfref::SegmentClass;

namespace {
constexpr double kTolerance = 1e-9;

struct ClassReport
{
  std::string name;
  int segments = 0;
  int mismatches = 0;
  std::string firstMismatch;
  long long pieces = 0;
  long long degeneratePieces = 0; // on a face or an edge
  long long outsidePieces = 0;
  int multiComponent = 0; // segments with two or more separate inside stretches
  double maxTError = 0.0;
};

template<class Z>
std::vector<ClassReport> compareWithReference(const mf::TetMesh& mesh,
                                              const std::vector<SegmentClass>& classes,
                                              int K)
{
  mfref::Reference<Z> reference(mesh, K);
  mf::SegmentWalker walker(mesh);
  std::vector<mf::WalkPiece> pieces, hinted;
  std::vector<ClassReport> reports;
  for (const auto& c : classes) {
    ClassReport r;
    r.name = c.name;
    int previousEnd = -1;
    for (const auto& s : c.segments) {
      ++r.segments;
      walker.walk(s.first, s.second, pieces);
      std::string e = reference.check(s.first, s.second, pieces, kTolerance, &r.maxTError);
      // The same walk started from an arbitrary (usually wrong) hint must agree bit for bit.
      walker.walk(s.first, s.second, hinted, previousEnd);
      if (e.empty()) {
        bool same = hinted.size() == pieces.size();
        for (std::size_t i = 0; same && i < pieces.size(); ++i) {
          same = hinted[i].tet == pieces[i].tet && hinted[i].tIn == pieces[i].tIn &&
                 hinted[i].tOut == pieces[i].tOut && hinted[i].support == pieces[i].support &&
                 hinted[i].inside == pieces[i].inside;
        }
        if (!same) {
          e = "result depends on the start hint";
        }
      }
      previousEnd = pieces.back().inside ? pieces.back().tet : -1;
      if (!e.empty() && r.mismatches++ == 0) {
        r.firstMismatch = e;
      }
      int components = 0;
      bool wasInside = false;
      for (const auto& p : pieces) {
        ++r.pieces;
        r.degeneratePieces += p.inside && p.support != 15;
        r.outsidePieces += !p.inside;
        components += p.inside && !wasInside;
        wasInside = p.inside;
      }
      r.multiComponent += components >= 2;
    }
    reports.push_back(r);
  }
  return reports;
}

std::vector<ClassReport> compareMesh(const mf::TetMesh& mesh,
                                     const std::vector<SegmentClass>& classes)
{
  std::vector<Segment> all;
  for (const auto& c : classes) {
    all.insert(all.end(), c.segments.begin(), c.segments.end());
  }
  const mfref::ScaleInfo scale = mfref::scaleFor(mesh, all);
  if (scale.fitsInt128) {
    return compareWithReference<mfref::Int128>(mesh, classes, scale.K);
  }
  return compareWithReference<mfref::BigInt>(mesh, classes, scale.K);
}

void expectNoMismatch(const std::string& meshName, const std::vector<ClassReport>& reports)
{
  for (const auto& r : reports) {
    EXPECT_EQ(r.mismatches, 0) << meshName << ", class '" << r.name << "': " << r.mismatches
                               << " of " << r.segments
                               << " segments differ; first: " << r.firstMismatch;
    std::cout << "[ walk ] " << meshName << " / " << r.name << ": " << r.segments << " segments, "
              << r.pieces << " pieces (" << r.degeneratePieces << " on faces/edges, "
              << r.outsidePieces << " outside), max |t - t_exact| " << r.maxTError
              << ", mismatches " << r.mismatches << "\n";
  }
}

const ClassReport& reportNamed(const std::vector<ClassReport>& reports, const std::string& name)
{
  for (const auto& r : reports) {
    if (r.name == name) {
      return r;
    }
  }
  throw std::logic_error("no class " + name);
}
} // namespace

TEST(SegmentWalk, KuhnLatticeMatchesExactReference)
{
  const mf::TetMesh mesh = mfref::latticeMesh(6, 6);
  const auto reports = compareMesh(mesh, mfref::latticeClasses(6, 2000, 11));
  expectNoMismatch("Kuhn lattice 6^3", reports);
  // The classes really are degenerate: most lattice-line pieces run along edges, the half-offset
  // ones inside faces.
  EXPECT_GT(reportNamed(reports, "lattice lines").degeneratePieces, 2000);
  EXPECT_GT(reportNamed(reports, "half offset in 1 coordinate").degeneratePieces, 2000);
  EXPECT_GT(reportNamed(reports, "leaving the domain").outsidePieces, 1000);
}

TEST(SegmentWalk, FiveTetLatticeMatchesExactReference)
{
  const mf::TetMesh mesh = mfref::latticeMesh(6, 5);
  expectNoMismatch("5-tet lattice 6^3", compareMesh(mesh, mfref::latticeClasses(6, 2000, 12)));
}

TEST(SegmentWalk, JitteredLatticeMatchesExactReference)
{
  const mf::TetMesh mesh = mfref::latticeMesh(6, 6, 0.15, 7);
  auto classes = mfref::latticeClasses(6, 2000, 13);
  const auto more = mfref::meshClasses(mesh, 2000, 14, 12);
  for (auto c : more) {
    c.name = "mesh: " + c.name;
    classes.push_back(c);
  }
  const auto reports = compareMesh(mesh, classes);
  expectNoMismatch("jittered lattice 6^3", reports);
  EXPECT_GT(reportNamed(reports, "mesh: edge lines").degeneratePieces, 1000);
}

TEST(SegmentWalk, MeditMeshesMatchExactReference)
{
  for (const char* name : {"cubeS.mesh", "sphere_r0.17.mesh", "octopus-low.mesh"}) {
    const mf::TetMesh mesh = mfref::meditMesh(std::string(METRICFIELDS_DATA_DIR) + "/" + name);
    const auto reports = compareMesh(mesh, mfref::meshClasses(mesh, 1000, 21));
    expectNoMismatch(name, reports);
    if (std::string(name) == "octopus-low.mesh") {
      // Non-convex: segments that leave and re-enter the domain (the exact re-entry search).
      EXPECT_GT(reportNamed(reports, "leaving the domain").multiComponent, 20);
    }
  }
}

TEST(SegmentWalk, BunnyMatchesExactReference)
{
  const mf::TetMesh mesh = mfref::meditMesh(std::string(METRICFIELDS_DATA_DIR) + "/bunny.mesh");
  const auto reports = compareMesh(mesh, mfref::meshClasses(mesh, 1000, 22));
  expectNoMismatch("bunny.mesh", reports);
  EXPECT_GT(reportNamed(reports, "leaving the domain").outsidePieces, 500);
}

namespace {
// The mesh with cells renumbered by a random permutation and the vertices of every cell listed
// in a random order; perm[old] = new.
mf::TetMesh shuffled(const mf::TetMesh& mesh, unsigned seed, std::vector<int>& perm)
{
  std::mt19937_64 rng(seed);
  perm.resize(mesh.numberOfTets());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<std::array<int, 4>> tets(mesh.numberOfTets());
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    std::array<int, 4> v = mesh.tets[t];
    std::shuffle(v.begin(), v.end(), rng);
    tets[perm[t]] = v;
  }
  return mf::TetMesh::create(mesh.points, tets);
}

std::set<int> globalSimplex(const mf::TetMesh& mesh, const mf::WalkPiece& p)
{
  std::set<int> s;
  for (int k = 0; k < 4; ++k) {
    if (p.support & (1u << k)) {
      s.insert(mesh.tets[p.tet][k]);
    }
  }
  return s;
}
} // namespace

TEST(SegmentWalk, IndependentOfCellOrderAndVertexOrder)
{
  // Same pieces (tets mapped through the renumbering, same support simplices, same t bit for bit)
  // after renumbering the cells and permuting the vertices inside each cell.
  struct Case
  {
    std::string name;
    mf::TetMesh mesh;
    std::vector<SegmentClass> classes;
  };
  std::vector<Case> cases;
  {
    mf::TetMesh m = mfref::latticeMesh(5, 6);
    auto cl = mfref::latticeClasses(5, 500, 31);
    cases.push_back({"Kuhn lattice", std::move(m), cl});
  }
  {
    mf::TetMesh m = mfref::latticeMesh(5, 5);
    auto cl = mfref::latticeClasses(5, 500, 32);
    cases.push_back({"5-tet lattice", std::move(m), cl});
  }
  {
    mf::TetMesh m = mfref::meditMesh(std::string(METRICFIELDS_DATA_DIR) + "/octopus-low.mesh");
    auto cl = mfref::meshClasses(m, 500, 33);
    cases.push_back({"octopus", std::move(m), cl});
  }
  for (const auto& c : cases) {
    for (unsigned seed : {1u, 2u}) {
      std::vector<int> perm;
      const mf::TetMesh other = shuffled(c.mesh, seed, perm);
      mf::SegmentWalker a(c.mesh), b(other);
      std::vector<mf::WalkPiece> pa, pb;
      int differences = 0, compared = 0, degenerate = 0;
      for (const auto& cl : c.classes) {
        for (const auto& s : cl.segments) {
          a.walk(s.first, s.second, pa);
          b.walk(s.first, s.second, pb);
          bool same = pa.size() == pb.size();
          for (std::size_t i = 0; same && i < pa.size(); ++i) {
            same = pa[i].inside == pb[i].inside && pa[i].tIn == pb[i].tIn &&
                   pa[i].tOut == pb[i].tOut &&
                   (!pa[i].inside || (perm[pa[i].tet] == pb[i].tet &&
                                      globalSimplex(c.mesh, pa[i]) == globalSimplex(other, pb[i])));
            degenerate += pa[i].inside && pa[i].support != 15;
          }
          differences += !same;
          ++compared;
        }
      }
      EXPECT_EQ(differences, 0) << c.name << " seed " << seed << ": " << differences << " of "
                                << compared << " segments differ";
      EXPECT_GT(degenerate, 100) << c.name; // the tie-break was exercised
    }
  }
}

TEST(SegmentWalk, ReversedSegmentGivesReversedPieces)
{
  // The tie-break translates the piece, which does not depend on the direction of travel: p -> q
  // has the same pieces in reverse order, with t -> 1 - t up to rounding.
  const mf::TetMesh mesh = mfref::latticeMesh(5, 6);
  mf::SegmentWalker walker(mesh);
  std::vector<mf::WalkPiece> f, r;
  int differences = 0, total = 0;
  for (const auto& c : mfref::latticeClasses(5, 300, 41)) {
    for (const auto& s : c.segments) {
      walker.walk(s.first, s.second, f);
      walker.walk(s.second, s.first, r);
      bool same = f.size() == r.size();
      for (std::size_t i = 0; same && i < f.size(); ++i) {
        const auto& x = f[i];
        const auto& y = r[r.size() - 1 - i];
        same = x.tet == y.tet && x.inside == y.inside && x.support == y.support &&
               std::abs(x.tIn - (1.0 - y.tOut)) < 1e-12 && std::abs(x.tOut - (1.0 - y.tIn)) < 1e-12;
      }
      differences += !same;
      ++total;
    }
  }
  EXPECT_EQ(differences, 0) << "of " << total;
}

TEST(SegmentWalk, ChainedVoxelRowsReuseTheEndTet)
{
  // The coefficient computation walks from voxel centre to voxel centre; the returned end tet is
  // the start hint of the next walk. Rows along x on a Kuhn lattice with 4 voxels per unit
  // (centres at k/4 + 1/8), compared with the reference.
  const int n = 4;
  const mf::TetMesh mesh = mfref::latticeMesh(n, 6);
  std::vector<Segment> segments;
  for (int k = 0; k < 4 * n; ++k) {
    for (int j = 0; j < 4 * n; ++j) {
      for (int i = 0; i + 1 < 4 * n; ++i) {
        const Vector3d c(i / 4.0 + 0.125, j / 4.0 + 0.125, k / 4.0 + 0.125);
        segments.push_back({c, c + Vector3d(0.25, 0, 0)});
      }
    }
  }
  const mfref::ScaleInfo scale = mfref::scaleFor(mesh, segments);
  ASSERT_TRUE(scale.fitsInt128);
  mfref::Reference<mfref::Int128> reference(mesh, scale.K);
  mf::SegmentWalker walker(mesh);
  std::vector<mf::WalkPiece> pieces;
  int hint = -1, mismatches = 0, hintHits = 0;
  std::string first;
  for (const auto& s : segments) {
    if (hint >= 0 && mesh.contains(hint, s.first)) {
      ++hintHits;
    }
    const int end = walker.walk(s.first, s.second, pieces, hint);
    const std::string e = reference.check(s.first, s.second, pieces, kTolerance);
    if (!e.empty() && mismatches++ == 0) {
      first = e;
    }
    ASSERT_GE(end, 0);
    EXPECT_TRUE(mesh.contains(end, s.second));
    // Next row starts afresh (its first centre is not this row's end).
    hint = s.second.x() + 0.25 < n ? end : -1;
  }
  EXPECT_EQ(mismatches, 0) << first;
  EXPECT_EQ(hintHits, static_cast<int>(segments.size()) - 16 * n * n);
}

TEST(SegmentWalk, PointSegmentIsOnePiece)
{
  const mf::TetMesh mesh = mfref::latticeMesh(3, 6);
  mf::SegmentWalker walker(mesh);
  std::vector<mf::WalkPiece> pieces;
  // A lattice vertex shared by 24 tets: one piece [0, 1] in the preferred tet of the point.
  const Vector3d v(1, 1, 1);
  EXPECT_EQ(walker.walk(v, v, pieces), mesh.locate(v));
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].tIn, 0.0);
  EXPECT_EQ(pieces[0].tOut, 1.0);
  EXPECT_TRUE(pieces[0].inside);
  EXPECT_EQ(pieces[0].tet, mesh.findTet(v));
  EXPECT_EQ(pieces[0].supportDimension(), 0);
  // Outside the domain: one outside piece.
  EXPECT_EQ(walker.walk(Vector3d(5, 5, 5), Vector3d(5, 5, 5), pieces), -1);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_FALSE(pieces[0].inside);
  EXPECT_EQ(pieces[0].tet, -1);
}

TEST(SegmentWalk, SegmentMissingTheDomain)
{
  const mf::TetMesh mesh = mfref::latticeMesh(3, 6);
  mf::SegmentWalker walker(mesh);
  std::vector<mf::WalkPiece> pieces;
  EXPECT_EQ(walker.walk(Vector3d(-1, -1, -1), Vector3d(-1, 5, 2), pieces), -1);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_FALSE(pieces[0].inside);
  EXPECT_EQ(pieces[0].tIn, 0.0);
  EXPECT_EQ(pieces[0].tOut, 1.0);
  // Touching the domain at one corner only (the segment passes through vertex (0, 0, 0)): still
  // one outside piece, no zero-length inside piece.
  EXPECT_EQ(walker.walk(Vector3d(-1, 1, 0), Vector3d(1, -1, 0), pieces), -1);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_FALSE(pieces[0].inside);
}

TEST(SegmentWalk, MainDiagonalOfAKuhnCube)
{
  // Closed form: in the Kuhn split every tet of a cube contains the cube's main diagonal (an
  // edge). The segment (0,0,0) -> (2,2,2) runs along the diagonals of two cubes: two pieces,
  // split at t = 1/2 exactly, each supported by the six tets of its cube.
  const mf::TetMesh mesh = mfref::latticeMesh(2, 6);
  const auto pieces = mf::walkSegment(mesh, Vector3d(0, 0, 0), Vector3d(2, 2, 2));
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].tOut, 0.5);
  std::vector<int> tets;
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(pieces[i].supportDimension(), 1);
    mf::tetsContainingPiece(mesh, pieces[i], tets);
    EXPECT_EQ(tets.size(), 6u);
    const int cube = i == 0 ? 0 : 7; // cubes (0,0,0) and (1,1,1), 6 tets each in order
    for (int t : tets) {
      EXPECT_EQ(t / 6, cube);
    }
  }
  // Inside the boundary face plane z = 0: every piece lies on a boundary face (one tet each) and
  // the breakpoints are where the segment crosses the face diagonals and the cube edges.
  const auto face = mf::walkSegment(mesh, Vector3d(0.25, 0.5, 0), Vector3d(1.75, 0.5, 0));
  for (const auto& p : face) {
    EXPECT_TRUE(p.inside);
    EXPECT_EQ(p.supportDimension(), 2);
    mf::tetsContainingPiece(mesh, p, tets);
    EXPECT_EQ(tets.size(), 1u);
  }
}

TEST(SegmentWalk, RejectsNonFiniteEndPoints)
{
  const mf::TetMesh mesh = mfref::latticeMesh(2, 6);
  mf::SegmentWalker walker(mesh);
  std::vector<mf::WalkPiece> pieces;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(walker.walk(Vector3d(nan, 0, 0), Vector3d(1, 1, 1), pieces), mf::InputError);
  EXPECT_THROW(walker.walk(Vector3d(0, 0, 0), Vector3d(1, HUGE_VAL, 1), pieces), mf::InputError);
}
