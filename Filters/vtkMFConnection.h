/**
 * @class   vtkMFConnection
 * @brief   the connection W of a metric field on a tetrahedral mesh (MATH.md section 2)
 *
 * Input: a vtkUnstructuredGrid of VTK_TETRA cells (either orientation) with the point array
 * `MetricSqrt` (9 components, row-major A = g^(1/2), as written by vtkMFMetricField; another
 * 9-component point array can be chosen with SetInputArrayToProcess(0, ...)). For
 * PIECEWISE_CONSTANT a cell array `MetricSqrt` (9 components) gives the metric of each tet; it may
 * replace the point array (default per-tet metric: the mean of the tet's vertex values).
 *
 * Output: the input plus
 *  - cell array `CurlMetricSqrt` (9, row-major): the constant curl of the piecewise-linear A in the
 *    tet; column i is the curl of column i of A;
 *  - cell array `ConnectionW` (9, row-major): W at the tet's centroid under the chosen Scheme
 *    (row k of W is the coefficient of dx_k: dR R^T = [W^T dx]_x);
 *  - point array `ConnectionWRecovered` (9, row-major): the vertex-recovered W (solve at each
 *    vertex with the volume-weighted average of the surrounding tet curls), for every scheme;
 *  - field array `ConnectionScheme` (string): the scheme's name.
 *
 * Schemes (mf::ConnectionScheme; docs/discretisation.md compares them): THESIS (linear A, per-tet
 * curl, W solved pointwise), RECOVERED (vertex W interpolated linearly; the default,
 * mf::kDefaultConnectionScheme), CENTROID (the thesis W at the tet centroid, constant per tet; its
 * old name CONSTANT_METRIC is kept as an alias), PIECEWISE_CONSTANT (Fang et al.'s metric constant
 * per tet: W = 0 inside the tets, the connection is a rotation at each face, so `ConnectionW` is
 * zero). THESIS and CENTROID agree at the centroid.
 *
 * Bad input (non-tet cells, exactly degenerate tets, NaN coordinates, empty input, a missing or
 * malformed metric array, a non-SPD metric) is reported with an error naming the first bad cell or
 * point, and RequestData returns 0.
 *
 * @sa mf::Connection (mfConnection.h), the kernel this filter wraps
 */
#ifndef vtkMFConnection_h
#define vtkMFConnection_h

#include "MetricFieldsFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class METRICFIELDSFILTERS_EXPORT vtkMFConnection : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMFConnection* New();
  vtkTypeMacro(vtkMFConnection, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The values of mf::ConnectionScheme (checked at compile time in the .cxx).
  enum SchemeType
  {
    THESIS = 0,
    RECOVERED = 1,
    CENTROID = 2,
    PIECEWISE_CONSTANT = 3,
    CONSTANT_METRIC = CENTROID ///< the old name of CENTROID
  };

  ///@{
  /// Discretisation of W; decides `ConnectionW`. Default RECOVERED (mf::kDefaultConnectionScheme).
  vtkSetClampMacro(Scheme, int, THESIS, PIECEWISE_CONSTANT);
  vtkGetMacro(Scheme, int);
  void SetSchemeToThesis() { this->SetScheme(THESIS); }
  void SetSchemeToRecovered() { this->SetScheme(RECOVERED); }
  void SetSchemeToCentroid() { this->SetScheme(CENTROID); }
  void SetSchemeToPiecewiseConstant() { this->SetScheme(PIECEWISE_CONSTANT); }
  /// The old name of SetSchemeToCentroid.
  void SetSchemeToConstantMetric() { this->SetScheme(CENTROID); }
  ///@}

protected:
  vtkMFConnection();
  ~vtkMFConnection() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scheme; ///< set from mf::kDefaultConnectionScheme by the constructor

private:
  vtkMFConnection(const vtkMFConnection&) = delete;
  void operator=(const vtkMFConnection&) = delete;
};

#endif
