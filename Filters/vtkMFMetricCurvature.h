/**
 * @class   vtkMFMetricCurvature
 * @brief   the curvature map of a metric: the holonomy of small loops in every tet
 *
 * Input: a vtkUnstructuredGrid of VTK_TETRA cells with the metric square root A (point array
 * chosen with SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name),
 * default `MetricSqrt`). Output: the input with the cell arrays
 *  - `CurvatureTensor` (9 components, row-major 3x3): column k is the rotation vector of a small
 *    loop in the plane normal to e_k divided by the loop's area (radians per unit area);
 *  - `Curvature`: its Frobenius norm, the scalar to colour by;
 * and the field data `IntegratedCurvature` (the sum of Curvature times tet volume). Where the
 * curvature is large the frame field has to twist or place singular curves, so this shows before
 * optimising where a metric will force them. A flat metric (constant, or g = J^T J of a map)
 * gives zero up to its discretisation error. The connection is the recovered one (continuous
 * across faces, so all of its curvature lies inside the tets; see mfMetricCurvature.h).
 *
 * @sa mf::tetCurvature (mfMetricCurvature.h), the kernel function this filter calls
 */
#ifndef vtkMFMetricCurvature_h
#define vtkMFMetricCurvature_h

#include "MetricFieldsFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class METRICFIELDSFILTERS_EXPORT vtkMFMetricCurvature : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMFMetricCurvature* New();
  vtkTypeMacro(vtkMFMetricCurvature, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Threads (vtkMFThreads.h): all cores (default), or ThreadNumber when UseAllCores is off.
  vtkSetMacro(UseAllCores, bool);
  vtkGetMacro(UseAllCores, bool);
  vtkBooleanMacro(UseAllCores, bool);
  vtkSetClampMacro(ThreadNumber, int, 1, 1024);
  vtkGetMacro(ThreadNumber, int);
  ///@}

protected:
  vtkMFMetricCurvature();
  ~vtkMFMetricCurvature() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool UseAllCores = true;
  int ThreadNumber = 1;

private:
  vtkMFMetricCurvature(const vtkMFMetricCurvature&) = delete;
  void operator=(const vtkMFMetricCurvature&) = delete;
};

#endif
