// metricfields walk: the tets crossed by given segments (the exact walk, mf::SegmentWalker).
#include "mfcli.h"
#include "mfcliSegments.h"

#include "vtkMFTetMeshConversion.h"

#include "mfError.h"
#include "mfSegmentWalk.h"
#include "mfTetMesh.h"

#include "vtkUnstructuredGrid.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {
using mfcli::readSegments;
using mfcli::Segment;

int runWalk(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  const std::string segmentsPath = args.required("--segments");
  args.expectPositional(1, "an input tetrahedral mesh");
  const bool withPieces = args.has("--pieces");

  vtkSmartPointer<vtkUnstructuredGrid> grid = mfcli::readMesh(args.positional[0]);
  const std::vector<Segment> segments = readSegments(segmentsPath);

  std::FILE* out = std::fopen(output.c_str(), "w");
  if (!out) {
    throw mfcli::Failure("cannot write '" + output + "'");
  }
  long long pieceCount = 0, degenerate = 0, outside = 0;
  try {
    const mf::TetMesh mesh = mfvtk::toTetMesh(grid);
    mf::SegmentWalker walker(mesh);
    std::vector<mf::WalkPiece> pieces;
    int hint = -1;
    for (const Segment& s : segments) {
      // Consecutive segments often continue one another (p of one is q of the next).
      hint = walker.walk(s.q, s.p, pieces, hint);
      std::fprintf(out, "%zu", pieces.size());
      for (const mf::WalkPiece& piece : pieces) {
        if (withPieces) {
          std::fprintf(out, " %d %.17g %.17g", piece.tet, piece.tIn, piece.tOut);
        } else {
          std::fprintf(out, " %d", piece.tet);
        }
        degenerate += piece.inside && piece.support != 15;
        outside += piece.inside ? 0 : 1;
      }
      std::fputc('\n', out);
      pieceCount += static_cast<long long>(pieces.size());
    }
  } catch (const mf::InputError& e) {
    std::fclose(out);
    std::remove(output.c_str()); // no half-written result
    throw mfcli::Failure(e.what());
  }
  if (std::fclose(out) != 0) {
    throw mfcli::Failure("cannot write '" + output + "'");
  }
  std::ostringstream summary;
  summary << "walk: " << segments.size() << " segments, " << pieceCount << " pieces (" << degenerate
          << " on a face or an edge, " << outside << " outside the domain) -> " << output;
  mfcli::info(summary.str());
  return mfcli::ExitOk;
}

mfcli::Registrar registrar(
  {"walk",
   "the tets crossed by segments, in order (exact walk)",
   "  metricfields walk MESH.vtu --segments SEGS.txt -o CELLS.txt [--pieces]\n"
   "  SEGS.txt: one segment per line, \"x0 y0 z0 x1 y1 z1\" ('#' starts a comment line).\n"
   "  CELLS.txt: one line per segment, \"k id_1 ... id_k\": the k pieces of the segment in walk\n"
   "  order, each the 0-based id of its cell, -1 for a stretch outside the domain; with --pieces\n"
   "  each id is followed by t_in t_out (%.17g; the pieces cover [0, 1], t along q -> p).\n"
   "  A piece is a maximal stretch inside one tet, face or edge: a cell can appear twice in a row\n"
   "  (along its face, then inside it). A piece on a face or edge shared by several cells names\n"
   "  one of them by a fixed geometric rule (independent of cell numbering).",
   {
     {"--segments", 1, "SEGS", "segments file (see above)"},
     {"--pieces", 0, "", "write t_in t_out after each cell id"},
     {"-o", 1, "OUT", "output text file"},
   },
   runWalk});
} // namespace
