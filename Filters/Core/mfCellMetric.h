#ifndef mfCellMetric_h
#define mfCellMetric_h
// Where the PiecewiseConstant scheme's per-tet metric comes from when only vertex values are
// given (mfPiecewiseConstant.h, MATH.md section 3): their mean (tetMeanMetricSqrt, the default,
// what Fang et al. do) or the metric with their edge lengths (tetEdgeLengthMetricSqrt: neighbours
// agree on their shared faces, a Regge metric; first order under refinement where the mean does
// not converge, docs/discretisation.md).
#include "mfTetMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mf {
enum class CellMetric
{
  VertexMean,
  EdgeLengths
};

/// The CLI spelling, "mean" or "edge-lengths"; throws InputError naming any other value.
CellMetric cellMetricFromName(const std::string& name);
const char* cellMetricName(CellMetric rule);

/// The per-tet metric of `rule` from the vertex values; `fallbacks` (if given) counts the tets
/// whose edge lengths fit no metric and keep the mean (tetEdgeLengthMetricSqrt; 0 for VertexMean).
std::vector<Eigen::Matrix3d> cellMetricSqrt(const TetMesh& mesh,
                                            const std::vector<Eigen::Matrix3d>& vertexA,
                                            CellMetric rule,
                                            int* fallbacks = nullptr);
} // namespace mf

#endif
