// metricfields transport: rotation coefficients R_qp along given segments (mf::MeshTransporter).
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliSegments.h"

#include "vtkMFTetMeshConversion.h"

#include "mfConnection.h"
#include "mfError.h"
#include "mfTetMesh.h"
#include "mfTransport.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {
std::string runTransport(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.required("--segments");
  args.expectPositional(1, "an input mesh with the point array MetricSqrt");
  const mf::ConnectionScheme scheme = mfcli::scheme(args);
  const mf::CellMetric cellMetric = mfcli::cellMetric(args);
  mf::TransportSettings settings;
  settings.epsilon = mfcli::positiveEpsilon(args);

  const mfcli::SegmentInput input = mfcli::readSegmentInput(args);
  vtkUnstructuredGrid* grid = input.grid;
  std::vector<mf::SegmentTransport> results;
  results.reserve(input.segments.size());
  try {
    vtkDataArray* metric = grid->GetPointData()->GetArray("MetricSqrt");
    if (!metric && !(scheme == mf::ConnectionScheme::PiecewiseConstant &&
                     grid->GetCellData()->GetArray("MetricSqrt"))) {
      throw mf::InputError("'" + args.positional[0] +
                           "' has no point array 'MetricSqrt' (run `metricfields metric` first)");
    }
    const mf::TetMesh mesh = mfvtk::toTetMesh(grid);
    const std::unique_ptr<mf::Connection> connection = mfvtk::meshConnection(
      nullptr, metric, vtkDataObject::FIELD_ASSOCIATION_POINTS, grid, mesh, scheme, cellMetric);
    mf::MeshTransporter transporter(mesh, *connection, settings);
    int hint = -1;
    for (const mfcli::Segment& s : input.segments) {
      results.push_back(transporter.transport(s.q, s.p, hint));
      // consecutive segments often continue one another: p of one is q of the next
      hint = results.back().endTet;
    }
    if (transporter.statistics().depthCapHits > 0) {
      std::fprintf(stderr,
                   "warning: %lld sub-steps reached the subdivision cap without meeting eps\n",
                   transporter.statistics().depthCapHits);
    }
  } catch (const mf::InputError& e) {
    throw mfcli::Failure(e.what());
  }

  mfcli::TextOutput file(output);
  std::FILE* out = file.get();
  std::size_t outside = 0;
  for (const mf::SegmentTransport& r : results) {
    for (int k = 0; k < 9; ++k) {
      const double value = r.rotation(k / 3, k % 3);
      if (r.valid) {
        std::fprintf(out, k ? " %.17g" : "%.17g", value);
      } else {
        std::fputs(k ? " nan" : "nan", out);
      }
    }
    std::fputc('\n', out);
    outside += r.valid ? 0 : 1;
  }
  file.close();
  std::ostringstream summary;
  summary << "transport: " << results.size() << " segments, " << outside
          << " leaving the domain (written as nan); scheme " << mf::connectionSchemeName(scheme)
          << ", eps " << settings.epsilon << " -> " << output;
  return summary.str();
}

mfcli::Registrar registrar(
  {"transport",
   "parallel-transport rotations R_qp along segments (R(p) = R_qp R(q))",
   "  metricfields transport MESH.vtu --segments SEGS.txt [--eps E]\n"
   "                         [--scheme NAME [--cell-metric RULE]] -o ROTS.txt\n"
   "  SEGS.txt: one segment per line, \"x0 y0 z0 x1 y1 z1\" ('#' starts a comment line).\n"
   "  ROTS.txt: one line per segment, the 9 entries of R_qp row-major (%.17g); 9 times nan\n"
   "  where the segment is not entirely inside the domain (the transport is undefined there).",
   {
     {"--segments", 1, "SEGS", "segments file (see above)"},
     mfcli::epsilonOption(),
     mfcli::schemeOption(),
     mfcli::cellMetricOption(),
     {"-o", 1, "OUT", "output text file"},
   },
   runTransport});
} // namespace
