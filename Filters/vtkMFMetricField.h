/**
 * @class   vtkMFMetricField
 * @brief   assigns the metric square root A = g^(1/2) to every point of a tetrahedral mesh
 *
 * Input: a vtkUnstructuredGrid of VTK_TETRA cells (either orientation). Output: the input with
 * the point array `MetricSqrt` added (9 components, row-major A, symmetric positive definite).
 *
 * Sources (SetSource...):
 *  - Preset: one of the thesis's experiments (SetPreset, SetK; see MATH.md section 7), with the
 *    coordinates normalised to the input's bounding box, so the unit cube gives the thesis values.
 *  - Constant: ConstantMatrix (9 doubles, row-major) at every point.
 *  - Array: a point array chosen with SetInputArrayToProcess(0, 0, 0,
 *    vtkDataObject::FIELD_ASSOCIATION_POINTS, name), with 6 symmetric components in VTK tensor
 *    order (XX, YY, ZZ, XY, YZ, XZ) or 9 (row-major). It is symmetrised (after the round-off
 * check).
 *  - SizeField: a 1-component point array h chosen the same way; A = I / h.
 * IsMetric: the constant matrix or the array holds g itself (its square root is taken by
 * eigen-decomposition) instead of A = g^(1/2).
 *
 * Input that is not finite, not symmetric beyond round-off (relative 1e-10) or not positive
 * definite is rejected with an error naming the first bad point and its value; so are non-tet
 * cells, exactly degenerate tets, NaN coordinates, empty input and a missing array (RequestData
 * returns 0).
 *
 * @sa mf::presetMetricSqrt, mf::metricSqrtFromTuple (arrays and size fields),
 *     mf::userMetricSqrt (the constant matrix) (mfMetric.h), the kernel functions this
 *     filter evaluates per point
 */
#ifndef vtkMFMetricField_h
#define vtkMFMetricField_h

#include "MetricFieldsFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class vtkDataArray;
class vtkDataSet;

class METRICFIELDSFILTERS_EXPORT vtkMFMetricField : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMFMetricField* New();
  vtkTypeMacro(vtkMFMetricField, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SourceType
  {
    PRESET = 0,
    CONSTANT = 1,
    ARRAY = 2,
    SIZE_FIELD = 3
  };

  /// The thesis's experiments: the values of mf::MetricPreset (checked at compile time in the
  /// .cxx).
  enum PresetType
  {
    PRESET_CONSTANT = 0,
    PRESET_LAYERS_2D = 1,
    PRESET_LAYERS_ISOTROPIC = 2,
    PRESET_RADIAL = 3
  };

  ///@{
  /// Where A comes from. Default PRESET.
  vtkSetClampMacro(Source, int, PRESET, SIZE_FIELD);
  vtkGetMacro(Source, int);
  void SetSourceToPreset() { this->SetSource(PRESET); }
  void SetSourceToConstant() { this->SetSource(CONSTANT); }
  void SetSourceToArray() { this->SetSource(ARRAY); }
  void SetSourceToSizeField() { this->SetSource(SIZE_FIELD); }
  ///@}

  ///@{
  /// The preset used by the PRESET source. Default PRESET_LAYERS_2D (the thesis's main example).
  vtkSetClampMacro(Preset, int, PRESET_CONSTANT, PRESET_RADIAL);
  vtkGetMacro(Preset, int);
  ///@}

  ///@{
  /// Layer contrast k of the presets (A goes from I to k I, or diag(k, 1, k)); > 0. Default 10
  /// (mf::kDefaultPresetK).
  vtkSetMacro(K, double);
  vtkGetMacro(K, double);
  ///@}

  ///@{
  /// The matrix of the CONSTANT source, row-major. Default: the identity.
  vtkSetVectorMacro(ConstantMatrix, double, 9);
  vtkGetVectorMacro(ConstantMatrix, double, 9);
  ///@}

  ///@{
  /// Whether the constant matrix or the array holds the metric g (true) or A = g^(1/2) (false,
  /// the default).
  vtkSetMacro(IsMetric, bool);
  vtkGetMacro(IsMetric, bool);
  vtkBooleanMacro(IsMetric, bool);
  ///@}

protected:
  vtkMFMetricField();
  ~vtkMFMetricField() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The point array chosen with SetInputArrayToProcess(0, ...), checked to exist and to have one
  /// tuple per point; mf::InputError naming `use` (the metric, the size field) otherwise.
  vtkDataArray* ChosenPointArray(vtkDataSet* input, const char* use);

  int Source = PRESET;
  int Preset = PRESET_LAYERS_2D;
  double K; ///< set from mf::kDefaultPresetK by the constructor
  double ConstantMatrix[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  bool IsMetric = false;

private:
  vtkMFMetricField(const vtkMFMetricField&) = delete;
  void operator=(const vtkMFMetricField&) = delete;
};

#endif
