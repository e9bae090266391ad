#include "vtkMFSingularGraphOutput.h"

#include "vtkMFArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <initializer_list>

namespace {
// The cell arrays of the output, appended cell by cell (nodes first, then curves or edges).
struct CellArrays
{
  vtkNew<vtkIntArray> curveId, valence, type, nodeType, degree;
  vtkNew<vtkDoubleArray> length, rawLength;
  vtkNew<vtkUnsignedCharArray> closed;

  CellArrays()
  {
    curveId->SetName("CurveId");
    valence->SetName("Valence");
    type->SetName("Type");
    nodeType->SetName("NodeType");
    degree->SetName("Degree");
    length->SetName("Length");
    rawLength->SetName("RawLength");
    closed->SetName("Closed");
  }
  void addNode(const mf::SingularNode& node)
  {
    this->add(-1, 0, -1, 0, 0, false, static_cast<int>(node.type), node.degree);
  }
  void addLine(int curve, mf::SingularityType t, double len, double raw, bool isClosed)
  {
    this->add(curve, mf::singularityValence(t), static_cast<int>(t), len, raw, isClosed, -1, 0);
  }
  void attach(vtkCellData* cd)
  {
    for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{
           curveId, valence, type, length, rawLength, closed, nodeType, degree})
      cd->AddArray(a);
    cd->SetActiveScalars("Valence");
  }

private:
  void add(int c, int val, int t, double len, double raw, bool isClosed, int nt, int deg)
  {
    curveId->InsertNextValue(c);
    valence->InsertNextValue(val);
    type->InsertNextValue(t);
    length->InsertNextValue(len);
    rawLength->InsertNextValue(raw);
    closed->InsertNextValue(isClosed ? 1 : 0);
    nodeType->InsertNextValue(nt);
    degree->InsertNextValue(deg);
  }
};

// Nodes as vertex cells (point i = node i), then one polyline per curve through its smoothed
// points, or (rawEdges) one line per singular dual edge.
} // namespace

namespace mfvtk {
void fillSingularGraph(vtkPolyData* output,
                       const mf::SingularNetwork& edges,
                       const mf::SingularGraph& graph,
                       bool rawEdges)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts, lines;
  CellArrays arrays;
  for (const mf::SingularNode& node : graph.nodes) {
    verts->InsertNextCell(1);
    verts->InsertCellPoint(points->InsertNextPoint(node.position.data()));
    arrays.addNode(node);
  }
  for (int c = 0; c < static_cast<int>(graph.curves.size()); ++c) {
    const mf::SingularGraphCurve& curve = graph.curves[static_cast<std::size_t>(c)];
    if (rawEdges) {
      for (int e : curve.edges) {
        const mf::SingularNetworkEdge& edge = edges.edges[static_cast<std::size_t>(e)];
        lines->InsertNextCell(2);
        for (int p : edge.points)
          lines->InsertCellPoint(
            points->InsertNextPoint(edges.points[static_cast<std::size_t>(p)].data()));
        arrays.addLine(c, edge.type, edge.length, edge.length, false);
      }
      continue;
    }
    const std::size_t n = curve.smoothed.size();
    lines->InsertNextCell(static_cast<vtkIdType>(n));
    const vtkIdType first = curve.nodes[0] >= 0 ? curve.nodes[0] : -1;
    const vtkIdType last = curve.nodes[1] >= 0 ? curve.nodes[1] : -1;
    vtkIdType start = -1;
    for (std::size_t i = 0; i < n; ++i) {
      vtkIdType id;
      if (i == 0 && first >= 0)
        id = first;
      else if (i + 1 == n && last >= 0)
        id = last;
      else if (i + 1 == n && curve.closed)
        id = start;
      else
        id = points->InsertNextPoint(curve.smoothed[i].data());
      if (i == 0)
        start = id;
      lines->InsertCellPoint(id);
    }
    arrays.addLine(c, curve.type, curve.length, curve.rawLength, curve.closed);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->SetLines(lines);
  arrays.attach(output->GetCellData());
}

void fillSingularGraphFieldData(vtkFieldData* fd,
                                const SingularEdgeSummary& edges,
                                const mf::SingularGraph& graph)
{
  using T = mf::SingularityType;
  using N = mf::SingularNodeType;
  const auto curves = [&](T t) { return graph.curveCounts[static_cast<int>(t)]; };
  const auto nodes = [&](N t) { return graph.nodeCounts[static_cast<int>(t)]; };
  const auto count = [&](const char* name, double value) {
    mfvtk::addFieldValue(fd, vtkNew<vtkIntArray>(), name, value);
  };
  const auto real = [&](const char* name, double value) {
    mfvtk::addFieldValue(fd, vtkNew<vtkDoubleArray>(), name, value);
  };
  count("NumberOfCurves", static_cast<double>(graph.curves.size()));
  count("Valence3Curves", curves(T::Valence3));
  count("Valence5Curves", curves(T::Valence5));
  count("HalfTurnCurves", curves(T::HalfTurn));
  count("OtherCurves", curves(T::Other));
  count("Junctions", nodes(N::Junction));
  count("BoundaryEnds", nodes(N::BoundaryEnd));
  count("InteriorEnds", nodes(N::InteriorEnd));
  real("TotalLength", graph.totalLength);
  real("TotalRawLength", graph.totalRawLength);
  real("Valence3Length", graph.curveLengths[static_cast<int>(T::Valence3)]);
  real("Valence5Length", graph.curveLengths[static_cast<int>(T::Valence5)]);
  real("LoopsTested", static_cast<double>(edges.loopsTested));
  real("MaxHolonomyAngle", edges.maxHolonomyAngle);
  real("MaxResidualAngle", edges.maxResidualAngle);
  if (edges.huggingEdges >= 0) {
    count("BoundaryHuggingEdges", static_cast<double>(edges.huggingEdges));
    real("SingularEdgeLength", edges.edgeLength);
  }
  vtkNew<vtkIntArray> edgeCounts;
  edgeCounts->SetName("SingularEdges");
  edgeCounts->SetNumberOfComponents(mf::SingularityTypeCount);
  edgeCounts->SetNumberOfTuples(1);
  for (int t = 0; t < mf::SingularityTypeCount; ++t)
    edgeCounts->SetTypedComponent(0, t, edges.edgeCounts[static_cast<std::size_t>(t)]);
  fd->AddArray(edgeCounts);
}
} // namespace mfvtk
