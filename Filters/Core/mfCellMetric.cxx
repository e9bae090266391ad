#include "mfCellMetric.h"

#include "mfError.h"
#include "mfPiecewiseConstant.h"

namespace mf {
CellMetric cellMetricFromName(const std::string& name)
{
  if (name == "mean") {
    return CellMetric::VertexMean;
  }
  if (name == "edge-lengths") {
    return CellMetric::EdgeLengths;
  }
  throw InputError("unknown cell metric '" + name + "' (expected mean or edge-lengths)");
}

const char* cellMetricName(CellMetric rule)
{
  return rule == CellMetric::EdgeLengths ? "edge-lengths" : "mean";
}

std::vector<Eigen::Matrix3d> cellMetricSqrt(const TetMesh& mesh,
                                            const std::vector<Eigen::Matrix3d>& vertexA,
                                            CellMetric rule,
                                            int* fallbacks)
{
  if (rule == CellMetric::EdgeLengths) {
    return tetEdgeLengthMetricSqrt(mesh, vertexA, fallbacks);
  }
  if (fallbacks) {
    *fallbacks = 0;
  }
  return tetMeanMetricSqrt(mesh, vertexA);
}
} // namespace mf
