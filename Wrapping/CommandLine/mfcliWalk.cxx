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
std::string runWalk(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.required("--segments");
  args.expectPositional(1, "an input tetrahedral mesh");
  const bool withPieces = args.has("--pieces");
  const mfcli::SegmentInput input = mfcli::readSegmentInput(args);
  mfcli::TextOutput file(output);
  std::FILE* out = file.get();
  long long pieceCount = 0, degenerate = 0, outside = 0;
  try {
    const mf::TetMesh mesh = mfvtk::toTetMesh(input.grid);
    mf::SegmentWalker walker(mesh);
    std::vector<mf::WalkPiece> pieces;
    int hint = -1;
    for (const mfcli::Segment& s : input.segments) {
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
    throw mfcli::Failure(e.what()); // the TextOutput removes the half-written result
  }
  file.close();
  std::ostringstream summary;
  summary << "walk: " << input.segments.size() << " segments, " << pieceCount << " pieces ("
          << degenerate << " on a face or an edge, " << outside << " outside the domain) -> "
          << output;
  return summary.str();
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
