#ifndef vtkMFSingularGraphOutput_h
#define vtkMFSingularGraphOutput_h
// Internal (not wrapped, not installed): the vtkPolyData of vtkMFSingularities's singular graph,
// the same cells, cell arrays and field arrays for voxel and per-tet fields (documented in
// vtkMFSingularities.h).
#include "mfSingularGraph.h"
#include "mfSingularities.h"

#include <array>

class vtkFieldData;
class vtkPolyData;

namespace mfvtk {
/// What the extraction of the singular edges reports besides the edges.
struct SingularEdgeSummary
{
  long long loopsTested = 0;
  std::array<int, mf::SingularityTypeCount> edgeCounts{{}};
  double maxHolonomyAngle = 0;
  double maxResidualAngle = 0;
  /// Per-tet fields: singular edges that hug the boundary (mf::TetSingularEdge); -1: not counted.
  long long huggingEdges = -1;
  /// Per-tet fields: the summed length of the singular edges.
  double edgeLength = 0;
};

/// Nodes as vertex cells (point i = node i), then one polyline per curve through its smoothed
/// points, or (rawEdges) one line per singular edge with its own loop's type; the cell arrays.
void fillSingularGraph(vtkPolyData* output,
                       const mf::SingularNetwork& edges,
                       const mf::SingularGraph& graph,
                       bool rawEdges);

/// The field arrays: counts and lengths of the graph, and the extraction's summary.
void fillSingularGraphFieldData(vtkFieldData* fd,
                                const SingularEdgeSummary& edges,
                                const mf::SingularGraph& graph);
} // namespace mfvtk

#endif
