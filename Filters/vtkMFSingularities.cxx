#include "vtkMFSingularities.h"

#include "vtkMFArrays.h"

#include "mfError.h"
#include "mfMetric.h"
#include "mfRotation.h"
#include "mfSingularGraph.h"
#include "mfSingularities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Dense>

#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMFSingularities);

namespace {
const char* const kKind = "frames";

// The point arrays of a frames image; Rotation is required, the rest optional.
struct FrameArrays
{
  vtkDataArray* rotation = nullptr;
  vtkDataArray* mask = nullptr;
  vtkDataArray* metric = nullptr;
  vtkDataArray* transport[3] = {nullptr, nullptr, nullptr};

  bool curved() const { return transport[0] && transport[1] && transport[2]; }
};

FrameArrays frameArrays(vtkImageData* image)
{
  FrameArrays arrays;
  arrays.rotation = mfvtk::imagePointArray(image, "Rotation", 9, kKind, "vtkMFFrameField");
  arrays.mask = mfvtk::imagePointArray(image, "Mask", 1, kKind, nullptr);
  arrays.metric = mfvtk::imagePointArray(image, "MetricSqrt", 9, kKind, nullptr);
  const char* const names[3] = {"RotationXPlus", "RotationYPlus", "RotationZPlus"};
  for (int a = 0; a < 3; ++a)
    arrays.transport[a] = mfvtk::imagePointArray(image, names[a], 4, kKind, nullptr);
  return arrays;
}

// The kernel's input, decoded from the arrays.
struct FramesInput
{
  mf::VoxelGrid grid;
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<unsigned char> mask;
  std::vector<Eigen::Quaterniond> transports; ///< 3 per voxel; empty for a flat grid
  std::vector<Eigen::Matrix3d> metric;        ///< empty without MetricSqrt
};

Eigen::Quaterniond checkedRotation(vtkDataArray* rotation, vtkIdType v)
{
  double r9[9];
  rotation->GetTuple(v, r9);
  const Eigen::Matrix3d R = mf::matrixFromRowMajor9(r9);
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      R.determinant() < 0) {
    std::ostringstream msg;
    msg << "Rotation at voxel " << v << " is not a rotation matrix: [" << R.row(0) << "; "
        << R.row(1) << "; " << R.row(2) << "]";
    throw mf::InputError(msg.str());
  }
  return mf::quaternionFromMatrix(R);
}

FramesInput decodeFrames(vtkImageData* image, mf::VoxelGrid grid, const FrameArrays& arrays)
{
  FramesInput in;
  in.grid = grid;
  const vtkIdType n = image->GetNumberOfPoints();
  const bool curved = arrays.curved();
  in.rotations.resize(static_cast<std::size_t>(n));
  in.mask.assign(static_cast<std::size_t>(n), 1);
  if (curved)
    in.transports.resize(static_cast<std::size_t>(3 * n));
  if (arrays.metric)
    in.metric.resize(static_cast<std::size_t>(n));
  for (vtkIdType v = 0; v < n; ++v) {
    if (arrays.mask)
      in.mask[v] = arrays.mask->GetComponent(v, 0) != 0 ? 1 : 0;
    if (!in.mask[v])
      continue;
    in.rotations[v] = checkedRotation(arrays.rotation, v);
    if (curved) {
      for (int a = 0; a < 3; ++a) {
        double q[4];
        arrays.transport[a]->GetTuple(v, q);
        in.transports[3 * v + a] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      }
    }
    if (arrays.metric) {
      double m9[9];
      arrays.metric->GetTuple(v, m9);
      in.metric[v] = mf::matrixFromRowMajor9(m9);
    }
  }
  return in;
}

mf::SingularityOptions extractionOptions(const FramesInput& in, double alignmentThreshold)
{
  mf::SingularityOptions options;
  options.alignmentThreshold = alignmentThreshold;
  if (!in.metric.empty()) {
    // Frame axes R_i are coordinates in the g-orthonormal basis A^-1 e_i: a world direction d
    // is A d there.
    const std::vector<Eigen::Matrix3d>& metric = in.metric;
    options.localDirection = [&metric](int v, const Eigen::Vector3d& d) {
      return Eigen::Vector3d(metric[static_cast<std::size_t>(v)] * d);
    };
  }
  return options;
}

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
void fillGraph(vtkPolyData* output,
               const mf::SingularityGraph& edges,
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
        const mf::SingularEdge& edge = edges.edges[static_cast<std::size_t>(e)];
        lines->InsertNextCell(2);
        for (int p : edge.points)
          lines->InsertCellPoint(
            points->InsertNextPoint(edges.points[static_cast<std::size_t>(p)].data()));
        arrays.addLine(c, edge.loop.type, edge.length, edge.length, false);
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

void fillFieldData(vtkFieldData* fd,
                   const mf::SingularityGraph& edges,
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
  vtkNew<vtkIntArray> edgeCounts;
  edgeCounts->SetName("SingularEdges");
  edgeCounts->SetNumberOfComponents(mf::SingularityTypeCount);
  edgeCounts->SetNumberOfTuples(1);
  for (int t = 0; t < mf::SingularityTypeCount; ++t)
    edgeCounts->SetTypedComponent(0, t, edges.edgeCounts[t]);
  fd->AddArray(edgeCounts);
}
} // namespace

int vtkMFSingularities::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkMFSingularities::RequestData(vtkInformation*,
                                    vtkInformationVector** inputVector,
                                    vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  mf::SingularityGraph edges;
  mf::SingularGraph graph;
  try {
    const mf::VoxelGrid grid = mfvtk::voxelGridOf(image, kKind);
    const FrameArrays arrays = frameArrays(image);
    if (!arrays.curved()) {
      vtkWarningMacro("the frames image has no transports (RotationXPlus/YPlus/ZPlus): the grid is "
                      "taken as flat (R_qp = I)");
    }
    const FramesInput in = decodeFrames(image, grid, arrays);
    const mf::SingularityOptions options = extractionOptions(in, this->AlignmentThreshold);
    edges = mf::extractSingularities(in.grid, in.rotations, in.mask, in.transports, options);
    this->UpdateProgress(0.5);
    mf::SingularGraphOptions graphOptions;
    graphOptions.alignmentThreshold = this->AlignmentThreshold;
    graphOptions.smoothingIterations = this->SmoothingIterations;
    graphOptions.junctionCoreLength = this->JunctionCoreLength;
    graph = mf::buildSingularGraph(edges, in.grid, in.rotations, in.mask, options, graphOptions);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  fillGraph(output, edges, graph, this->OutputRawEdges);
  fillFieldData(output->GetFieldData(), edges, graph);
  return 1;
}

void vtkMFSingularities::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AlignmentThreshold: " << this->AlignmentThreshold << "\n"
     << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n"
     << indent << "JunctionCoreLength: " << this->JunctionCoreLength << "\n"
     << indent << "OutputRawEdges: " << this->OutputRawEdges << "\n";
}
