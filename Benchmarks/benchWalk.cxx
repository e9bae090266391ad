// Benchmark (not a test): the exact segment walk (mf::SegmentWalker) side by side with
//   (a) vtkStaticCellLocator::FindCellsAlongLine plus an exact filter of its candidate cells
//       (keep a candidate iff the open segment meets the open tet, decided by orient3d), and
//   (b) CGAL's Triangulation_3 segment traverser on a Triangulation_3 built from the same tets
//       (only when CGAL was found at configure time),
// on a Kuhn lattice, a jittered lattice and cubeM.mesh, for the segment classes of the tests
// (mfWalkReference.h). Per method and class it prints
//   ns/seg   wall time per segment,
//   ns/tet   wall time per tet the method visited (walk: tets of its pieces; VTK: candidate
//            cells tested; CGAL: cells the traverser reported),
//   seg/s    segments per second,
//   bad      segments whose result differs from the exact reference (walk: pieces, supports and
//            interior-crossed tets; VTK and CGAL: their set of cells vs the exact set of
//            interior-crossed tets), split into "miss" (an interior-crossed tet is absent) and
//            "extra" (a tet whose interior the segment does not cross is reported).
// Then the coefficient workload: all +x/+y/+z voxel-neighbour segments of a 64^3 voxel grid over
// cubeM.mesh (21,877 tets), walked voxel after voxel with the previous end tet as the start hint,
// on 1 and 2 threads, with the same sweep for VTK and CGAL on 1 thread, and the exact reference
// on a sample.
//
//   benchWalk [--segments N] [--grid G] [--sample S]
//     N segments per class (default 2000), G voxels per axis (default 64), S sweep segments
//     checked against the reference (default 20000).
#include "mfPredicates.h"
#include "mfSegmentWalk.h"
#include "mfTetMesh.h"
#include "mfWalkReference.h"
#include "vtkMFTetMeshConversion.h"

#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#ifdef METRICFIELDS_HAVE_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/version.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using Eigen::Vector3d;
using mfref::Segment;

namespace {
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

// ---- the exact filter for VTK's candidates -------------------------------------------------
// Does the open segment q -> p meet the open tet? Per outward face k: a = side of q, b = side of
// p. A face with a >= 0 and b >= 0 separates. Faces entered (a >= 0 > b) give lower bounds t_i,
// faces left (a < 0 <= b) upper bounds t_j; the open interval is nonempty iff every t_i < t_j,
// and for two faces of one tet sharing the edge (u, v), sign(t_i - t_j) =
// parity(u, v, i, j) * orient3d(v_u, v_v, q, p) for an entered i and a left j (see
// mfSegmentWalk.h).
int parity(int a, int b, int i, int j)
{
  const int v[4] = {a, b, i, j};
  int inv = 0;
  for (int x = 0; x < 4; ++x) {
    for (int y = x + 1; y < 4; ++y) {
      inv += v[x] > v[y];
    }
  }
  return inv % 2 ? -1 : 1;
}

bool crossesInterior(const mf::TetMesh& mesh, int tet, const Vector3d& q, const Vector3d& p)
{
  int entered[4], left[4], ne = 0, nl = 0;
  for (int k = 0; k < 4; ++k) {
    const int* f = mf::TetMesh::faceVertices[k];
    const Vector3d& a = mesh.vertex(tet, f[0]);
    const Vector3d& b = mesh.vertex(tet, f[1]);
    const Vector3d& c = mesh.vertex(tet, f[2]);
    const int sq = mf::orient3dSign(a, b, c, q);
    const int sp = mf::orient3dSign(a, b, c, p);
    if (sq >= 0 && sp >= 0) {
      return false;
    }
    if (sq >= 0) {
      entered[ne++] = k;
    } else if (sp >= 0) {
      left[nl++] = k;
    }
  }
  for (int x = 0; x < ne; ++x) {
    for (int y = 0; y < nl; ++y) {
      const int i = entered[x], j = left[y];
      int u = -1, v = -1;
      for (int k = 0; k < 4; ++k) {
        if (k != i && k != j) {
          (u < 0 ? u : v) = k;
        }
      }
      const int s =
        parity(u, v, i, j) * mf::orient3dSign(mesh.vertex(tet, u), mesh.vertex(tet, v), q, p);
      if (s >= 0) {
        return false; // t_i >= t_j
      }
    }
  }
  return true;
}

// Wall time of the fastest of three runs (the machine is shared; the minimum is the least
// disturbed measurement).
template<class F>
double bestOf3(F&& f)
{
  double best = 1e300;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, seconds(t0, Clock::now()));
  }
  return best;
}

struct Tally
{
  double wall = 0.0;
  long long segments = 0;
  long long visited = 0;
  long long bad = 0, miss = 0, extra = 0;
};

void compareSets(std::vector<int> got, const std::vector<int>& exact, Tally& t)
{
  std::sort(got.begin(), got.end());
  got.erase(std::unique(got.begin(), got.end()), got.end());
  const bool missed = !std::includes(got.begin(), got.end(), exact.begin(), exact.end());
  const bool extra = !std::includes(exact.begin(), exact.end(), got.begin(), got.end());
  t.miss += missed;
  t.extra += extra;
  t.bad += missed || extra;
}

void printRow(const char* mesh, const std::string& cls, const char* method, const Tally& t)
{
  const double nsSeg = 1e9 * t.wall / std::max<long long>(1, t.segments);
  const double nsTet = 1e9 * t.wall / std::max<long long>(1, t.visited);
  std::printf("%-16s %-30s %-24s %9.0f %8.1f %11.0f %6lld %6lld %6lld\n",
              mesh,
              cls.c_str(),
              method,
              nsSeg,
              nsTet,
              t.segments / std::max(1e-12, t.wall),
              t.bad,
              t.miss,
              t.extra);
}

// ---- VTK ---------------------------------------------------------------------------------------
struct VtkLocator
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkStaticCellLocator> locator;
  vtkNew<vtkIdList> ids;
  explicit VtkLocator(const mf::TetMesh& mesh)
  {
    mfvtk::fromTetMesh(mesh, grid);
    locator->SetDataSet(grid);
    locator->BuildLocator();
  }
  // Candidates, then the exact filter.
  void cells(const mf::TetMesh& mesh,
             const Vector3d& q,
             const Vector3d& p,
             std::vector<int>& out,
             long long& visited)
  {
    double a[3] = {q.x(), q.y(), q.z()}, b[3] = {p.x(), p.y(), p.z()};
    ids->Reset();
    locator->FindCellsAlongLine(a, b, 0.0, ids);
    out.clear();
    visited += ids->GetNumberOfIds();
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
      const int t = static_cast<int>(ids->GetId(i));
      if (crossesInterior(mesh, t, q, p)) {
        out.push_back(t);
      }
    }
  }
};

// ---- CGAL --------------------------------------------------------------------------------------
#ifdef METRICFIELDS_HAVE_CGAL
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<int, K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Tr = CGAL::Triangulation_3<K, Tds>;

// A Triangulation_3 whose finite cells are exactly the mesh's tets (cell info = tet id), closed
// by infinite cells on the boundary faces. Valid for convex domains only.
std::unique_ptr<Tr> buildCgal(const mf::TetMesh& mesh)
{
  auto tr = std::make_unique<Tr>();
  Tds& tds = tr->tds();
  tds.clear();
  Tr::Vertex_handle inf = tds.create_vertex();
  inf->info() = -1;
  tr->set_infinite_vertex(inf);
  std::vector<Tr::Vertex_handle> vh(mesh.numberOfPoints());
  for (int i = 0; i < mesh.numberOfPoints(); ++i) {
    vh[i] = tds.create_vertex();
    vh[i]->set_point(K::Point_3(mesh.points[i].x(), mesh.points[i].y(), mesh.points[i].z()));
    vh[i]->info() = i;
  }
  std::vector<Tr::Cell_handle> ch(mesh.numberOfTets());
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    const auto& v = mesh.tets[t]; // positively oriented: CGAL's convention too
    ch[t] = tds.create_cell(vh[v[0]], vh[v[1]], vh[v[2]], vh[v[3]]);
    ch[t]->info() = t;
    for (int k = 0; k < 4; ++k) {
      vh[v[k]]->set_cell(ch[t]);
    }
  }
  for (int t = 0; t < mesh.numberOfTets(); ++t) {
    for (int k = 0; k < 4; ++k) {
      const int nb = mesh.neighbors[t][k];
      if (nb > t) {
        tds.set_adjacency(ch[t], k, ch[nb], mesh.neighborLocal[t][k]);
      }
    }
  }
  // Infinite cells (inf, f0, f2, f1) on each outward boundary face (f0, f1, f2): positive with
  // the infinite vertex standing for a point outside.
  std::map<std::pair<int, int>, std::pair<Tr::Cell_handle, int>> open;
  for (const auto& f : mesh.boundaryFaces) {
    Tr::Cell_handle c =
      tds.create_cell(inf, vh[f.vertices[0]], vh[f.vertices[2]], vh[f.vertices[1]]);
    c->info() = -1;
    inf->set_cell(c);
    tds.set_adjacency(c, 0, ch[f.tet], f.local);
    for (int i = 1; i < 4; ++i) {
      // facet i contains inf and the two finite vertices other than vertex i
      int e[2], n = 0;
      for (int j = 1; j < 4; ++j) {
        if (j != i) {
          e[n++] = c->vertex(j)->info();
        }
      }
      const auto key = std::make_pair(std::min(e[0], e[1]), std::max(e[0], e[1]));
      auto it = open.find(key);
      if (it == open.end()) {
        open[key] = {c, i};
      } else {
        tds.set_adjacency(c, i, it->second.first, it->second.second);
        open.erase(it);
      }
    }
  }
  tds.set_dimension(3);
  if (!open.empty() || !tr->is_valid()) {
    std::fprintf(stderr, "CGAL triangulation from the mesh is not valid (non-convex domain?)\n");
    return nullptr;
  }
  return tr;
}

void cgalCells(const Tr& tr,
               const Vector3d& q,
               const Vector3d& p,
               Tr::Cell_handle& hint,
               std::vector<int>& out,
               long long& visited)
{
  out.clear();
  const K::Point_3 a(q.x(), q.y(), q.z()), b(p.x(), p.y(), p.z());
  for (Tr::Cell_handle c : tr.segment_traverser_cell_handles(a, b, hint)) {
    ++visited;
    if (!tr.is_infinite(c)) {
      out.push_back(c->info());
      hint = c;
    }
  }
}
#endif

// ---- one mesh, all classes -----------------------------------------------------------------
void benchClasses(const char* name,
                  const mf::TetMesh& mesh,
                  const std::vector<mfref::SegmentClass>& classes,
                  [[maybe_unused]] bool convex) // read only with CGAL
{
  std::vector<Segment> all;
  for (const auto& c : classes) {
    all.insert(all.end(), c.segments.begin(), c.segments.end());
  }
  const mfref::ScaleInfo scale = mfref::scaleFor(mesh, all);
  // Exact reference first (not timed): per segment the checker and the interior-crossed set.
  std::unique_ptr<mfref::Reference<mfref::Int128>> r128;
  std::unique_ptr<mfref::Reference<mfref::BigInt>> rBig;
  if (scale.fitsInt128) {
    r128 = std::make_unique<mfref::Reference<mfref::Int128>>(mesh, scale.K);
  } else {
    rBig = std::make_unique<mfref::Reference<mfref::BigInt>>(mesh, scale.K);
  }
  auto interiorOf = [&](const Segment& s) {
    return r128 ? r128->run(s.first, s.second).interior : rBig->run(s.first, s.second).interior;
  };
  auto check = [&](const Segment& s, const std::vector<mf::WalkPiece>& w) {
    return r128 ? r128->check(s.first, s.second, w, 1e-9) : rBig->check(s.first, s.second, w, 1e-9);
  };

  mf::SegmentWalker walker(mesh);
  VtkLocator vtk(mesh);
#ifdef METRICFIELDS_HAVE_CGAL
  std::unique_ptr<Tr> cgal = convex ? buildCgal(mesh) : nullptr;
  std::vector<Tr::Cell_handle> cgalStart;
#endif
  std::vector<mf::WalkPiece> pieces;
  std::vector<int> cells;
  for (const auto& c : classes) {
    std::vector<std::vector<int>> exact;
    std::vector<int> start;
    for (const auto& s : c.segments) {
      exact.push_back(interiorOf(s));
      start.push_back(mesh.locate(s.first)); // the same start cell for walk and CGAL runs
    }
    const long long n = static_cast<long long>(c.segments.size());

    // The walk, locating q itself (grid), then given the start tet.
    for (int withHint = 0; withHint < 2; ++withHint) {
      Tally t;
      t.wall = bestOf3([&] {
        walker.resetStatistics();
        for (long long i = 0; i < n; ++i) {
          walker.walk(c.segments[i].first, c.segments[i].second, pieces, withHint ? start[i] : -1);
        }
      });
      t.segments = n;
      t.visited = static_cast<long long>(walker.tetsVisited());
      for (long long i = 0; i < n; ++i) {
        walker.walk(c.segments[i].first, c.segments[i].second, pieces);
        if (!check(c.segments[i], pieces).empty()) {
          ++t.bad;
        }
        std::vector<int> interior;
        for (const auto& p : pieces) {
          if (p.inside && p.support == 15) {
            interior.push_back(p.tet);
          }
        }
        Tally sets;
        compareSets(interior, exact[i], sets);
        t.miss += sets.miss;
        t.extra += sets.extra;
      }
      printRow(name, c.name, withHint ? "mf walk (start tet given)" : "mf walk (grid location)", t);
    }
    {
      Tally t;
      std::vector<std::vector<int>> results(n);
      t.wall = bestOf3([&] {
        t.visited = 0;
        for (long long i = 0; i < n; ++i) {
          vtk.cells(mesh, c.segments[i].first, c.segments[i].second, results[i], t.visited);
        }
      });
      t.segments = n;
      for (long long i = 0; i < n; ++i) {
        compareSets(results[i], exact[i], t);
      }
      printRow(name, c.name, "VTK static loc. + exact", t);
    }
#ifdef METRICFIELDS_HAVE_CGAL
    if (cgal) {
      Tally t;
      std::vector<std::vector<int>> results(n);
      std::vector<Tr::Cell_handle> hints(n);
      // Map tet ids to cell handles once, for the start hints.
      if (cgalStart.empty()) {
        cgalStart.resize(mesh.numberOfTets());
        for (auto it = cgal->finite_cells_begin(); it != cgal->finite_cells_end(); ++it) {
          cgalStart[it->info()] = it;
        }
      }
      t.wall = bestOf3([&] {
        t.visited = 0;
        for (long long i = 0; i < n; ++i) {
          hints[i] = start[i] >= 0 ? cgalStart[start[i]] : Tr::Cell_handle();
        }
        for (long long i = 0; i < n; ++i) {
          try {
            cgalCells(
              *cgal, c.segments[i].first, c.segments[i].second, hints[i], results[i], t.visited);
          } catch (...) {
            results[i] = {-2}; // counted as a mismatch
          }
        }
      });
      t.segments = n;
      for (long long i = 0; i < n; ++i) {
        compareSets(results[i], exact[i], t);
      }
      printRow(name, c.name, "CGAL traverser (start)", t);
    }
#endif
    std::fflush(stdout);
  }
}

// ---- the voxel sweep ---------------------------------------------------------------------------
struct Sweep
{
  std::vector<Segment> segments; // in sweep order: voxel by voxel, +x, +y, +z
};

Sweep voxelSweep(const mf::TetMesh& mesh, int g)
{
  const Vector3d lo = mesh.grid.lower, hi = mesh.grid.upper, h = (hi - lo) / g;
  Sweep s;
  for (int k = 0; k < g; ++k) {
    for (int j = 0; j < g; ++j) {
      for (int i = 0; i < g; ++i) {
        const Vector3d c = lo + Vector3d((i + 0.5) * h.x(), (j + 0.5) * h.y(), (k + 0.5) * h.z());
        if (i + 1 < g) {
          s.segments.push_back(
            {c, lo + Vector3d((i + 1.5) * h.x(), (j + 0.5) * h.y(), (k + 0.5) * h.z())});
        }
        if (j + 1 < g) {
          s.segments.push_back(
            {c, lo + Vector3d((i + 0.5) * h.x(), (j + 1.5) * h.y(), (k + 0.5) * h.z())});
        }
        if (k + 1 < g) {
          s.segments.push_back(
            {c, lo + Vector3d((i + 0.5) * h.x(), (j + 0.5) * h.y(), (k + 1.5) * h.z())});
        }
      }
    }
  }
  return s;
}

// Walks segments [begin, end) of the sweep; the start hint of a segment is the tet of the
// previous segment's first piece when both start at the same centre, else the previous +x
// segment's end tet (whose end is this centre).
void sweepRange(const mf::TetMesh& mesh,
                const std::vector<Segment>& seg,
                std::size_t begin,
                std::size_t end,
                long long& visited,
                long long& pieceCount)
{
  mf::SegmentWalker walker(mesh);
  std::vector<mf::WalkPiece> pieces;
  int hintSame = -1, hintNext = -1;
  for (std::size_t i = begin; i < end; ++i) {
    const bool sameStart = i > begin && seg[i].first == seg[i - 1].first;
    const int hint = sameStart ? hintSame : hintNext;
    const int endTet = walker.walk(seg[i].first, seg[i].second, pieces, hint);
    pieceCount += static_cast<long long>(pieces.size());
    if (!sameStart) {
      hintSame = pieces.front().tet;
      hintNext = -1;
    }
    if (seg[i].second.x() != seg[i].first.x()) {
      hintNext = endTet; // the +x neighbour's centre is the next voxel's
    }
  }
  visited += static_cast<long long>(walker.tetsVisited());
}

void benchSweep(const mf::TetMesh& mesh, int g, int sample)
{
  const Sweep sw = voxelSweep(mesh, g);
  const std::size_t n = sw.segments.size();
  std::printf("\nVoxel-neighbour sweep: %d^3 voxels over cubeM.mesh (%d tets), %zu segments\n",
              g,
              mesh.numberOfTets(),
              n);
  for (int threads : {1, 2}) {
    double best = 1e30;
    long long visited = 0, pieceCount = 0;
    for (int rep = 0; rep < 3; ++rep) {
      std::vector<long long> v(threads, 0), pc(threads, 0);
      const auto t0 = Clock::now();
      std::vector<std::thread> pool;
      for (int th = 0; th < threads; ++th) {
        // Split at a voxel boundary (segments of one voxel stay together).
        std::size_t b = n * th / threads, e = n * (th + 1) / threads;
        while (b > 0 && b < n && sw.segments[b].first == sw.segments[b - 1].first) {
          ++b;
        }
        while (e < n && sw.segments[e].first == sw.segments[e - 1].first) {
          ++e;
        }
        pool.emplace_back(sweepRange,
                          std::cref(mesh),
                          std::cref(sw.segments),
                          b,
                          e,
                          std::ref(v[th]),
                          std::ref(pc[th]));
      }
      for (auto& t : pool) {
        t.join();
      }
      best = std::min(best, seconds(t0, Clock::now()));
      visited = pieceCount = 0;
      for (int th = 0; th < threads; ++th) {
        visited += v[th];
        pieceCount += pc[th];
      }
    }
    std::printf("  mf walk, %d thread%s: %.3f s (best of 3), %.0f segments/s, %.0f ns/segment, "
                "%.1f ns per tet visited (%.2f tets/segment)\n",
                threads,
                threads > 1 ? "s" : " ",
                best,
                n / best,
                1e9 * best / n,
                1e9 * best * threads / visited,
                double(visited) / n);
  }
  {
    VtkLocator vtk(mesh);
    std::vector<int> cells;
    long long visited = 0;
    const auto t0 = Clock::now();
    for (const auto& s : sw.segments) {
      vtk.cells(mesh, s.first, s.second, cells, visited);
    }
    const double w = seconds(t0, Clock::now());
    std::printf("  VTK static locator + exact filter, 1 thread: %.3f s, %.0f segments/s, %.1f ns "
                "per candidate cell (%.2f candidates/segment)\n",
                w,
                n / w,
                1e9 * w / visited,
                double(visited) / n);
  }
#ifdef METRICFIELDS_HAVE_CGAL
  if (auto cgal = buildCgal(mesh)) {
    std::vector<int> cells;
    long long visited = 0;
    const double w = bestOf3([&] {
      Tr::Cell_handle hint;
      visited = 0;
      for (const auto& s : sw.segments) {
        cgalCells(*cgal, s.first, s.second, hint, cells, visited);
      }
    });
    std::printf("  CGAL traverser (previous cell as hint), 1 thread: %.3f s, %.0f segments/s, "
                "%.1f ns per cell (%.2f cells/segment)\n",
                w,
                n / w,
                1e9 * w / visited,
                double(visited) / n);
  }
#endif
  // Exactness on a sample of the sweep.
  std::vector<Segment> sampleSegs;
  for (std::size_t i = 0; i < n; i += std::max<std::size_t>(1, n / sample)) {
    sampleSegs.push_back(sw.segments[i]);
  }
  const mfref::ScaleInfo scale = mfref::scaleFor(mesh, sampleSegs);
  mf::SegmentWalker walker(mesh);
  std::vector<mf::WalkPiece> pieces;
  long long bad = 0;
  auto run = [&](auto& ref) {
    for (const auto& s : sampleSegs) {
      walker.walk(s.first, s.second, pieces);
      bad += !ref.check(s.first, s.second, pieces, 1e-9).empty();
    }
  };
  if (scale.fitsInt128) {
    mfref::Reference<mfref::Int128> ref(mesh, scale.K);
    run(ref);
  } else {
    mfref::Reference<mfref::BigInt> ref(mesh, scale.K);
    run(ref);
  }
  std::printf(
    "  exact reference on %zu sampled sweep segments: %lld mismatches\n", sampleSegs.size(), bad);
}
} // namespace

int main(int argc, char** argv)
{
  int perClass = 2000, grid = 64, sample = 20000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--segments")) {
      perClass = std::atoi(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--grid")) {
      grid = std::atoi(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--sample")) {
      sample = std::atoi(argv[i + 1]);
    } else {
      std::fprintf(stderr, "usage: benchWalk [--segments N] [--grid G] [--sample S]\n");
      return 2;
    }
  }
  mf::initializePredicates();
#ifdef METRICFIELDS_HAVE_CGAL
  std::printf("CGAL %s\n", CGAL_VERSION_STR);
#else
  std::printf("CGAL: not found at configure time, column skipped\n");
#endif
  std::printf("%-16s %-30s %-24s %9s %8s %11s %6s %6s %6s\n",
              "mesh",
              "class",
              "method",
              "ns/seg",
              "ns/tet",
              "seg/s",
              "bad",
              "miss",
              "extra");
  {
    const mf::TetMesh mesh = mfref::latticeMesh(16, 6);
    benchClasses("Kuhn 16^3", mesh, mfref::latticeClasses(16, perClass, 101), true);
  }
  {
    const mf::TetMesh mesh = mfref::latticeMesh(16, 6, 0.15, 5);
    benchClasses("jittered 16^3", mesh, mfref::latticeClasses(16, perClass, 102), true);
  }
  const mf::TetMesh cube = mfref::meditMesh(std::string(METRICFIELDS_DATA_DIR) + "/cubeM.mesh");
  benchClasses("cubeM.mesh", cube, mfref::meshClasses(cube, perClass, 103, grid), true);
  benchSweep(cube, grid, sample);
  return 0;
}
