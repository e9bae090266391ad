/**
 * @class   vtkMFRotationCoefficients
 * @brief   rotation coefficients (parallel transport of frames) between neighbouring voxels
 *
 * Input: a vtkUnstructuredGrid of VTK_TETRA cells (either orientation) with the point array
 * `MetricSqrt` (9 components, row-major A = g^(1/2), as written by vtkMFMetricField; another
 * 9-component point array can be chosen with SetInputArrayToProcess(0, ...)). For
 * PIECEWISE_CONSTANT a cell array `MetricSqrt` (9 components) gives the metric of each tet and
 * may replace the point array; without one, CellMetric derives it from the point values (the mean
 * of the tet's vertex values, or the metric with their edge lengths).
 *
 * Output: a vtkImageData whose POINTS ARE THE VOXEL CENTRES (point data; voxel (i, j, k) is point
 * i + nx (j + ny k)). The voxel grid covers the mesh's bounding box, or Bounds when
 * UseCustomBounds is on (the box; MATH.md section 5), with cubic voxels by default
 * (mfVoxelLayout.h): the voxel size h is VoxelSize, or from Depth d the longest side of the box
 * over 2^(d+1); every axis gets the voxels it needs to cover the box, padded for the optimiser's
 * coarse-to-fine levels, the padding split evenly on both sides (on a cube: 2^(d+1) voxels per
 * axis, exactly the box). With StretchedVoxels (2^(d+1) voxels along every axis) or Dimensions
 * (when all three are > 0) the voxels are stretched to fit the box: origin = box minimum + half a
 * voxel, spacing = box extent / voxels. Point arrays:
 *  - `RotationXPlus`, `RotationYPlus`, `RotationZPlus` (double, 4 components, unit quaternion
 *    w, x, y, z with w >= 0): R_qp from this voxel q to its +x / +y / +z neighbour p, so that
 *    parallel frames satisfy R(p) = R_qp R(q). The reverse is the transpose (the conjugate
 *    quaternion). Identity (1, 0, 0, 0) where the pair is not valid.
 *  - `PairValid` (unsigned char, 3 components, for +x, +y, +z): 1 where the neighbour exists, both
 *    centres are in the domain and the whole segment between them lies in the domain; 0 otherwise
 *    (the last voxel of a row, a centre outside, or a segment leaving a non-convex domain: the
 *    transport through the void is undefined and is not invented).
 *  - `Mask` (unsigned char): 1 where the voxel centre lies in the closed domain (exact location).
 *  - `MetricSqrt` (double, 9, row-major): A at the voxel centre as the chosen Scheme sees it (the
 *    linear interpolant, the tet's centroid value for CENTROID, the tet's own value for
 *    PIECEWISE_CONSTANT: the metric each R is expressed in); zero outside the domain.
 * Field data: `VoxelBounds` (6: the box the voxels cover, VTK order; with cubic voxels it
 * includes the padding), `Depth` (-1 when Dimensions or VoxelSize were given), `Epsilon`,
 * `ConnectionScheme` (string), for PIECEWISE_CONSTANT `CellMetric` (string: `cell-array`, `mean`
 * or `edge-lengths`) and `CellMetricFallbacks` (tets whose edge lengths fit no metric and that kept
 * the mean; also a warning), `InvalidPairs` (neighbour pairs inside the grid that are not valid),
 * and the diagnostics `SubdivisionCapHits`, `WEvaluations`, `TetsVisited` (summed over all
 * transports).
 *
 * Each transport runs the exact segment walk through the mesh and integrates every piece with
 * the trapezoid + Rodrigues rule and recursive midpoint subdivision to tolerance Epsilon
 * (mfTransport.h; later pieces compose on the left); for PIECEWISE_CONSTANT it is the product of
 * the rotations at the crossed faces (mfPiecewiseConstant.h), Epsilon is not used. Multi-threaded
 * through vtkMFThreads.h (UseAllCores, ThreadNumber; the result does not depend on the thread
 * count). Progress is reported and the filter can be aborted (the output is then empty).
 *
 * Bad input (non-tet cells, degenerate tets, NaN coordinates, a missing, malformed, non-finite or
 * non-SPD metric, Epsilon <= 0, an absurd Depth or voxel count) is reported with an error naming
 * the problem, before anything large is allocated, and RequestData returns 0.
 *
 * @sa mfRotationCoefficients.h (mf::computeRotationCoefficients, the kernel this filter wraps)
 */
#ifndef vtkMFRotationCoefficients_h
#define vtkMFRotationCoefficients_h

#include "MetricFieldsFiltersModule.h"
#include "vtkImageAlgorithm.h"

class METRICFIELDSFILTERS_EXPORT vtkMFRotationCoefficients : public vtkImageAlgorithm
{
public:
  static vtkMFRotationCoefficients* New();
  vtkTypeMacro(vtkMFRotationCoefficients, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The values of mf::ConnectionScheme (static_asserts in the .cxx).
  enum SchemeType
  {
    THESIS = 0,
    RECOVERED = 1,
    CENTROID = 2,
    PIECEWISE_CONSTANT = 3,
    CONSTANT_METRIC = CENTROID ///< the old name of CENTROID
  };

  ///@{
  /// Grid depth d: 2^(d+1) voxels along the longest side of the box (along every axis with
  /// StretchedVoxels; depth 0: the box split once). Used when neither VoxelSize nor Dimensions is
  /// set. Values outside [0, 10] are refused (not silently clamped). Default 4 (32^3 voxels on a
  /// cube).
  vtkSetMacro(Depth, int);
  vtkGetMacro(Depth, int);
  ///@}

  ///@{
  /// The edge length of the cubic voxels; > 0 overrides Depth. Default 0 (from Depth).
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /// 2^(Depth+1) voxels along every axis, stretched to the box (the grids before cubic voxels;
  /// on a non-cubic box the voxels are then non-cubic). Default off.
  vtkSetMacro(StretchedVoxels, bool);
  vtkGetMacro(StretchedVoxels, bool);
  vtkBooleanMacro(StretchedVoxels, bool);
  ///@}

  ///@{
  /// Explicit voxel counts per axis, stretched to the box; used instead of Depth when all three
  /// are > 0. Default 0 0 0.
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// Use Bounds instead of the mesh's bounding box. Default off.
  vtkSetMacro(UseCustomBounds, bool);
  vtkGetMacro(UseCustomBounds, bool);
  vtkBooleanMacro(UseCustomBounds, bool);
  /// The voxel box (xmin, xmax, ymin, ymax, zmin, zmax) when UseCustomBounds is on.
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}

  ///@{
  /// Subdivision tolerance eps of the transport: a step a -> b is accepted when
  /// ||R_ab - R_mb R_am||_F^2 < eps |b - a|^2; the error is about 0.1 sqrt(eps) per unit length.
  /// Units 1/length^2. Default 1e-6.
  vtkSetMacro(Epsilon, double);
  vtkGetMacro(Epsilon, double);
  ///@}

  ///@{
  /// Cap on the subdivision depth of one straight piece (2^cap sub-steps); hits are counted in
  /// `SubdivisionCapHits` and reported as a warning. Default 16, accepted range [1, 40].
  vtkSetMacro(MaximumSubdivisionDepth, int);
  vtkGetMacro(MaximumSubdivisionDepth, int);
  ///@}

  ///@{
  /// Discretisation of the connection (mf::ConnectionScheme, docs/discretisation.md). Default
  /// mf::kDefaultConnectionScheme (RECOVERED).
  vtkSetClampMacro(Scheme, int, THESIS, PIECEWISE_CONSTANT);
  vtkGetMacro(Scheme, int);
  void SetSchemeToThesis() { this->SetScheme(THESIS); }
  void SetSchemeToRecovered() { this->SetScheme(RECOVERED); }
  void SetSchemeToCentroid() { this->SetScheme(CENTROID); }
  void SetSchemeToPiecewiseConstant() { this->SetScheme(PIECEWISE_CONSTANT); }
  /// The old name of SetSchemeToCentroid.
  void SetSchemeToConstantMetric() { this->SetScheme(CENTROID); }
  ///@}

  /// The values of mf::CellMetric (static_asserts in the .cxx).
  enum CellMetricType
  {
    CELL_METRIC_MEAN = 0,        ///< the mean of the tet's four vertex values
    CELL_METRIC_EDGE_LENGTHS = 1 ///< the metric with the vertex metric's six edge lengths
  };

  ///@{
  /// PIECEWISE_CONSTANT without a cell array MetricSqrt: how each tet's metric comes from the point
  /// values (mf::CellMetric; docs/discretisation.md: edge lengths make neighbours agree on their
  /// shared faces and converge at first order, the mean does not converge). Other schemes ignore
  /// it; EDGE_LENGTHS with a cell array MetricSqrt is an error (that array is the per-tet metric).
  /// Values other than 0 and 1 are refused. Default CELL_METRIC_MEAN.
  vtkSetMacro(CellMetric, int);
  vtkGetMacro(CellMetric, int);
  void SetCellMetricToMean() { this->SetCellMetric(CELL_METRIC_MEAN); }
  void SetCellMetricToEdgeLengths() { this->SetCellMetric(CELL_METRIC_EDGE_LENGTHS); }
  ///@}

  ///@{
  /// Refuse grids with more voxels than this (the output needs about 170 bytes per voxel).
  /// Default 256^3 = 16777216 (depth 7, about 2.9 GB).
  vtkSetMacro(MaximumNumberOfVoxels, vtkIdType);
  vtkGetMacro(MaximumNumberOfVoxels, vtkIdType);
  ///@}

  ///@{
  /// Threads (vtkMFThreads.h): all cores (default), or ThreadNumber when UseAllCores is off. The
  /// result does not depend on the thread count. The process-wide vtkSMPTools state is not changed.
  vtkSetMacro(UseAllCores, bool);
  vtkGetMacro(UseAllCores, bool);
  vtkBooleanMacro(UseAllCores, bool);
  vtkSetClampMacro(ThreadNumber, int, 1, 1024);
  vtkGetMacro(ThreadNumber, int);
  ///@}

protected:
  vtkMFRotationCoefficients();
  ~vtkMFRotationCoefficients() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The layout, Epsilon, MaximumSubdivisionDepth and Bounds; false (with an error) if any is
  /// unusable.
  bool ValidateParameters();

  int Depth = 4;
  double VoxelSize = 0.0;
  bool StretchedVoxels = false;
  int CellMetric = CELL_METRIC_MEAN;
  int Dimensions[3] = {0, 0, 0};
  bool UseCustomBounds = false;
  double Bounds[6] = {0.0, 1.0, 0.0, 1.0, 0.0, 1.0};
  double Epsilon = 1e-6;
  int MaximumSubdivisionDepth = 16;
  int Scheme = RECOVERED; // mf::kDefaultConnectionScheme, set in the constructor
  vtkIdType MaximumNumberOfVoxels = 16777216;
  bool UseAllCores = true;
  int ThreadNumber = 1;

private:
  vtkMFRotationCoefficients(const vtkMFRotationCoefficients&) = delete;
  void operator=(const vtkMFRotationCoefficients&) = delete;
};

#endif
