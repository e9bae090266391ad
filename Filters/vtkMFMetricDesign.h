/**
 * @class   vtkMFMetricDesign
 * @brief   designs the metric A = g^(1/2) at every point of a tet mesh from a few constraints
 *
 * Input 0: a vtkUnstructuredGrid of VTK_TETRA cells. Input 1 (optional): any vtkDataSet whose
 * points carry constraints, for example points placed with ParaView's sources, a selection, or
 * the vertices of a boundary region. Each constraint point is snapped to the nearest vertex of
 * the tet that contains it (to the nearest vertex of the mesh if it lies outside): the value is
 * then reproduced exactly there, which imposing it on a whole tet's vertices would not do. The
 * constraint array is chosen with SetInputArrayToProcess(0, 1, 0,
 * vtkDataObject::FIELD_ASSOCIATION_POINTS, name) (default name `Size`) and read according to
 * ConstraintType:
 *  - SIZE: one component, a target edge length h (A = I / h). With the optional point arrays
 *    `StretchDirection` (3 components) and `StretchRatio` (1) on the constraint points, the hexes
 *    are `ratio` times longer along the direction (mf::stretchedMetricSqrt).
 *  - METRIC_SQRT: 9 components, A itself (row-major).
 *  - METRIC: g, with 6 components (XX, YY, ZZ, XY, YZ, XZ) or 9 (row-major).
 * BoundarySize > 0 adds the constraint A = I / BoundarySize at every boundary vertex;
 * InteriorSize > 0 pulls every vertex towards I / InteriorSize over TransitionLength.
 *
 * Output: the input with the point arrays `MetricSqrt` (double, 9, row-major, SPD) and
 * `Constrained` (unsigned char, 1 at constrained vertices), and the field data
 * `ConstrainedVertices`, `GradedVertices`, `TransitionLength`, `MetricDesign` (the mode's name).
 * Bad input (no constraint at all, non-positive sizes, matrices that are not SPD, a part of the
 * mesh without constraints, non-tet cells) is an error naming the problem; RequestData returns 0.
 *
 * @sa mf::designMetric (mfMetricDesign.h), the kernel function this filter calls
 */
#ifndef vtkMFMetricDesign_h
#define vtkMFMetricDesign_h

#include "MetricFieldsFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class METRICFIELDSFILTERS_EXPORT vtkMFMetricDesign : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMFMetricDesign* New();
  vtkTypeMacro(vtkMFMetricDesign, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The values of mf::MetricDesignMode (static_assert in the .cxx).
  enum ModeType
  {
    HARMONIC = 0,
    LOW_CURVATURE = 1
  };

  enum ConstraintTypes
  {
    SIZE = 0,
    METRIC_SQRT = 1,
    METRIC = 2
  };

  /// The constraint points (input port 1, optional).
  void SetConstraintsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetConstraintsData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /// Harmonic (default; log-eigenvalues stay within the constraints' range) or LowCurvature
  /// (squared Laplacian of log g: smoother, lower curvature, may overshoot). See mfMetricDesign.h.
  vtkSetClampMacro(Mode, int, HARMONIC, LOW_CURVATURE);
  vtkGetMacro(Mode, int);
  void SetModeToHarmonic() { this->SetMode(HARMONIC); }
  void SetModeToLowCurvature() { this->SetMode(LOW_CURVATURE); }
  ///@}

  ///@{
  /// How the constraint array on input 1 is read. Default SIZE.
  vtkSetClampMacro(ConstraintType, int, SIZE, METRIC);
  vtkGetMacro(ConstraintType, int);
  ///@}

  ///@{
  /// Target edge length at every boundary vertex; 0 (default): none.
  vtkSetMacro(BoundarySize, double);
  vtkGetMacro(BoundarySize, double);
  ///@}

  ///@{
  /// Target edge length far from the constraints; 0 (default): none.
  vtkSetMacro(InteriorSize, double);
  vtkGetMacro(InteriorSize, double);
  ///@}

  ///@{
  /// Distance over which the constraints blend into the interior size; 0 (default): a tenth of
  /// the bounding-box diagonal.
  vtkSetMacro(TransitionLength, double);
  vtkGetMacro(TransitionLength, double);
  ///@}

  ///@{
  /// Largest growth of the size per unit length (0.2: the size may grow by 0.2 per unit of
  /// distance); 0 (default): no grading limit.
  vtkSetMacro(Grading, double);
  vtkGetMacro(Grading, double);
  ///@}

protected:
  vtkMFMetricDesign();
  ~vtkMFMetricDesign() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = HARMONIC;
  int ConstraintType = SIZE;
  double BoundarySize = 0.0;
  double InteriorSize = 0.0;
  double TransitionLength = 0.0;
  double Grading = 0.0;

private:
  vtkMFMetricDesign(const vtkMFMetricDesign&) = delete;
  void operator=(const vtkMFMetricDesign&) = delete;
};

#endif
