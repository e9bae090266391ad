#ifndef vtkMFTetMeshConversion_h
#define vtkMFTetMeshConversion_h
// Internal (not wrapped, not installed): conversions between VTK data and the mf kernel, shared
// by the filters, the CLI and the tests. Every function validates its input and throws
// mf::InputError with a message naming the first bad cell, point or array.
#include "MetricFieldsFiltersModule.h"
#include "mfCellMetric.h"
#include "mfConnection.h"
#include "mfTetMesh.h"
#include "vtkType.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkInformation;
class vtkUnstructuredGrid;

namespace mfvtk {
/// Converts a vtkUnstructuredGrid (or any vtkDataSet) of VTK_TETRA cells into a validated,
/// positively oriented mf::TetMesh (cell i stays cell i). Rejects: null or empty input, cells of
/// other types, non-finite coordinates, exactly degenerate tets.
METRICFIELDSFILTERS_EXPORT mf::TetMesh toTetMesh(vtkDataSet* input);

/// Reads a 9-component row-major 3x3 matrix per tuple. Throws if the array is missing (null),
/// has the wrong number of components or tuples, or holds a non-finite value.
METRICFIELDSFILTERS_EXPORT std::vector<Eigen::Matrix3d> toMatrices(vtkDataArray* array,
                                                                   vtkIdType expectedTuples,
                                                                   const char* description);

/// The metric square root A chosen by a filter: `array` and `association` are what
/// GetInputArrayToProcess(0, ...) returned, `arrayInfo` is GetInputArrayInformation(0) (for the
/// name in messages; default name `MetricSqrt`). An empty name means the point array `MetricSqrt`
/// of `input` (ParaView's array list leaves the name empty when the input has not run yet).
/// Throws unless the array is present, a point array, has 9 components (row-major) and one tuple
/// per point of `input`. Finiteness, symmetry and definiteness are left to mf::Connection, whose
/// messages name the point and show the matrix, except for an array not named MetricSqrt: its
/// values are checked here, so that the messages name the array.
METRICFIELDSFILTERS_EXPORT std::vector<Eigen::Matrix3d> metricSqrtFromArray(
  vtkInformation* arrayInfo,
  vtkDataArray* array,
  int association,
  vtkDataSet* input);

/// A filter's CellMetric property (the values of mf::CellMetric: 0 the mean of the vertex values,
/// 1 their edge lengths) as the rule; mf::InputError naming the accepted values for another.
METRICFIELDSFILTERS_EXPORT mf::CellMetric cellMetricOf(int value);

/// The connection of a filter's input under `scheme`: the point metric as metricSqrtFromArray
/// reads it and, for PiecewiseConstant, the per-tet metric of a cell array `MetricSqrt` (9
/// components, one tuple per cell) when the input has one, else the one `cellMetric` derives from
/// the point values (mf::cellMetricSqrt; `fallbacks`, if given, counts its tets that kept the
/// mean). EdgeLengths together with a cell array is an InputError (that array is the per-tet
/// metric). A cell array alone suffices for that scheme: the point values are then the
/// volume-weighted means of the tets around each point.
METRICFIELDSFILTERS_EXPORT std::unique_ptr<mf::Connection> meshConnection(
  vtkInformation* arrayInfo,
  vtkDataArray* pointArray,
  int association,
  vtkDataSet* input,
  const mf::TetMesh& mesh,
  mf::ConnectionScheme scheme,
  mf::CellMetric cellMetric = mf::CellMetric::VertexMean,
  int* fallbacks = nullptr);

/// Builds a vtkUnstructuredGrid of VTK_TETRA cells (double points) from a kernel mesh; the tets
/// are written with their normalised (positive) orientation.
METRICFIELDSFILTERS_EXPORT void fromTetMesh(const mf::TetMesh& mesh, vtkUnstructuredGrid* output);
} // namespace mfvtk

#endif
