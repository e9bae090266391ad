/**
 * @class   vtkMFAdaptiveFrameField
 * @brief   frame field on an adaptive octree: leaves, a resampled image and the singular graph
 *
 * Input: a vtkUnstructuredGrid of VTK_TETRA cells with the point array `MetricSqrt` (as written
 * by vtkMFMetricField; another 9-component point array with SetInputArrayToProcess(0, ...)).
 *
 * The octree covers the cube around the mesh's bounding box, so that its leaves are cubes; Depth d
 * is its finest level (2^(d+1) cells along the longest side, as the uniform Depth). Leaves are
 * refined (and 2:1 balanced) by the criteria chosen below, combined: every leaf to InteriorDepth;
 * leaves meeting the boundary to BoundaryDepth; leaves where |grad A| h / |A| > MetricThreshold to
 * MetricDepth; leaves where the loop holonomy around a face turns by more than HolonomyThreshold
 * radians to HolonomyDepth; leaves near the singular curves of a first, coarser solve to
 * SingularDepth (then the field is solved twice). A depth of -1 turns a criterion off. Coefficients
 * and MBO run coarse to fine over the tree's levels (docs/adaptive.md).
 *
 * Output 0: the leaves inside the domain as a vtkUnstructuredGrid of VTK_VOXEL cells, cell arrays
 * `Frame` (F = A^-1 R, 9, row-major), `Rotation` (R, 9), `SH` (9), `Energy`, `Constraint` (0..3 as
 * vtkMFFrameField), `Depth` (the leaf's depth, level - 1).
 * Output 1: the field resampled to the uniform grid of ResampleDepth (-1: min(Depth, 6)) over the
 * octree's cube (`Mask` marks the voxels inside the domain), a vtkImageData whose points are the
 * voxel centres with the point arrays of vtkMFFrameField
 * (`Frame`, `Rotation`, `SH`, `Energy`, `Mask`, `Constraint`) and `Depth`: each voxel takes the
 * leaf containing its centre, so glyphs, streamlines and the .fra export work on it.
 * Output 2: the singular graph (vtkPolyData as vtkMFSingularities) of the loops around the
 * octree's elementary edges.
 * Field data (all outputs): `Leaves`, `InsideLeaves`, `Iterations`, `FinalEnergy`,
 * `LevelLeaves`, `LevelIterations`, `LevelSeconds`, `LevelCoefficientSeconds`.
 *
 * Bad input (non-tet cells, a missing or non-SPD metric, depths out of range) is reported with an
 * error naming the problem and RequestData returns 0.
 *
 * @sa mfAdaptiveFrameField.h (mf::adaptiveFrameField, the kernel this filter wraps), mfOctree.h
 */
#ifndef vtkMFAdaptiveFrameField_h
#define vtkMFAdaptiveFrameField_h

#include "MetricFieldsFiltersModule.h"
#include "vtkMFConnection.h" // for the SchemeType values of Scheme
#include "vtkUnstructuredGridAlgorithm.h"

#include <memory>

class vtkImageData;
class vtkPolyData;
namespace mf {
struct AdaptiveFrameFieldOptions;
struct AdaptiveSizeEstimate;
}

class METRICFIELDSFILTERS_EXPORT vtkMFAdaptiveFrameField : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMFAdaptiveFrameField* New();
  vtkTypeMacro(vtkMFAdaptiveFrameField, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The finest depth, in [0, 12]. Default 6.
  vtkSetMacro(Depth, int);
  vtkGetMacro(Depth, int);
  ///@}

  ///@{
  /// The criteria's depths (-1: off; capped at Depth). Defaults: interior 3, boundary = Depth
  /// (-2 means Depth), metric and singular curves off.
  vtkSetMacro(InteriorDepth, int);
  vtkGetMacro(InteriorDepth, int);
  vtkSetMacro(BoundaryDepth, int);
  vtkGetMacro(BoundaryDepth, int);
  vtkSetMacro(MetricDepth, int);
  vtkGetMacro(MetricDepth, int);
  vtkSetMacro(HolonomyDepth, int);
  vtkGetMacro(HolonomyDepth, int);
  vtkSetMacro(SingularDepth, int);
  vtkGetMacro(SingularDepth, int);
  ///@}

  ///@{
  /// Extra distance (in cube sizes) of the boundary and singular criteria; the metric threshold
  /// on |grad A| h / |A|. Defaults 0, 1, 0.1.
  vtkSetClampMacro(BoundaryBand, double, 0.0, 100.0);
  vtkGetMacro(BoundaryBand, double);
  vtkSetClampMacro(SingularBand, double, 0.0, 100.0);
  vtkGetMacro(SingularBand, double);
  vtkSetClampMacro(MetricThreshold, double, 0.0, 1e6);
  vtkGetMacro(MetricThreshold, double);
  /// Radians: leaves where a face's loop holonomy turns by more than this, to HolonomyDepth.
  vtkSetClampMacro(HolonomyThreshold, double, 0.0, 3.2);
  vtkGetMacro(HolonomyThreshold, double);
  ///@}

  ///@{
  /// Degrees, in [0, 90]: off the sharp features a boundary leaf is aligned with the area-weighted
  /// mean normal of the surface inside its cube where that is at most this far from the normal of
  /// the triangle nearest to its centre, else with that triangle's normal, as the voxels of
  /// vtkMFFrameField (mf::BoundaryVoxelOptions::maxBlend). Default 10.
  vtkSetClampMacro(MaximumNormalBlend, double, 0.0, 90.0);
  vtkGetMacro(MaximumNormalBlend, double);
  ///@}

  ///@{
  /// The depth of output 1 (-1: min(Depth, 6)), in [0, 10].
  vtkSetMacro(ResampleDepth, int);
  vtkGetMacro(ResampleDepth, int);
  ///@}

  ///@{
  /// Connection scheme (vtkMFRotationCoefficients::SchemeType), transport tolerance, MBO steps
  /// per level. Defaults the kernel's: RECOVERED (mf::kDefaultConnectionScheme), 1e-6
  /// (mf::kDefaultTransportEpsilon), 300 (mf::FrameOptimizerOptions::maxIterations).
  vtkSetClampMacro(Scheme, int, vtkMFConnection::THESIS, vtkMFConnection::PIECEWISE_CONSTANT);
  vtkGetMacro(Scheme, int);
  /// PIECEWISE_CONSTANT without a cell array MetricSqrt: each tet's metric from the point values
  /// (vtkMFRotationCoefficients::CellMetricType: 0 their mean, the default, 1 their edge
  /// lengths); other values are refused.
  vtkSetMacro(CellMetric, int);
  vtkGetMacro(CellMetric, int);
  vtkSetClampMacro(Epsilon, double, 1e-300, 1.0);
  vtkGetMacro(Epsilon, double);
  vtkSetClampMacro(MaximumIterations, int, 1, 1000000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /// Transports within this of the identity (|vec q|) are applied as the identity
  /// (mf::FrameOptimizerOptions::identityTolerance). Default 1e-14: the segment walk leaves a
  /// flat metric's identities at 1e-17 .. 1e-15, and skipping them about halves the MBO time
  /// (here no rendered baseline pins the last bits, unlike vtkMFFrameField's default 0).
  vtkSetClampMacro(IdentityTransportTolerance, double, 0.0, 1e-6);
  vtkGetMacro(IdentityTransportTolerance, double);
  ///@}

  ///@{
  /// Threads (vtkMFThreads.h). Defaults on, 1.
  vtkSetMacro(UseAllCores, bool);
  vtkGetMacro(UseAllCores, bool);
  vtkSetClampMacro(ThreadNumber, int, 1, 1024);
  vtkGetMacro(ThreadNumber, int);
  ///@}

  ///@{
  /// Refuse, before any tree is allocated, a run whose estimated peak memory exceeds this many
  /// MiB (0, the default: 3/4 of the physical memory). The estimate counts the tree on coarse
  /// levels and extrapolates the finer ones (mf::estimateAdaptiveFrameField).
  vtkSetClampMacro(MaximumMemory, double, 0.0, 1e12);
  vtkGetMacro(MaximumMemory, double);
  ///@}

  /// The size of a run on `mesh` (a tet mesh with its metric, as the input) with the current
  /// settings, without running it: the Estimated* values below. Returns 0 (error reported) on bad
  /// input or settings.
  int EstimateSize(vtkUnstructuredGrid* mesh);
  ///@{
  /// Set by EstimateSize: leaves of the final tree and of the first pass (0 without the
  /// singular-curve criterion), whether the final tree lacks the singular criterion's band (it
  /// is known only after the first pass), the voxels of output 1 and the peak memory in MiB.
  vtkGetMacro(EstimatedLeaves, double);
  vtkGetMacro(EstimatedFirstPassLeaves, double);
  vtkGetMacro(EstimateLacksSingularBand, bool);
  vtkGetMacro(EstimatedResampledVoxels, double);
  vtkGetMacro(EstimatedMemory, double);
  ///@}

  vtkImageData* GetResampledOutput();
  vtkPolyData* GetSingularGraphOutput();

protected:
  vtkMFAdaptiveFrameField();
  ~vtkMFAdaptiveFrameField() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Depth = 6;
  int InteriorDepth = 3;
  int BoundaryDepth = -2;
  int MetricDepth = -1;
  int HolonomyDepth = -1;
  int SingularDepth = -1;
  double BoundaryBand = 0;
  double SingularBand = 1;
  double MetricThreshold = 0.1;
  double HolonomyThreshold = 0.1;
  int ResampleDepth = -1;
  // The constructor sets these from the kernel's defaults.
  double MaximumNormalBlend;
  int Scheme;
  int CellMetric = 0;
  double Epsilon;
  int MaximumIterations;
  double IdentityTransportTolerance = 1e-14;
  bool UseAllCores = true;
  int ThreadNumber = 1;
  double MaximumMemory = 0;
  double EstimatedLeaves = 0;
  double EstimatedFirstPassLeaves = 0;
  bool EstimateLacksSingularBand = false;
  double EstimatedResampledVoxels = 0;
  double EstimatedMemory = 0;

private:
  // The last EstimateSize, reused by RequestData for the same input and settings.
  std::shared_ptr<const mf::AdaptiveSizeEstimate> Estimate;
  vtkUnstructuredGrid* EstimateInput = nullptr;
  vtkMTimeType EstimateTime = 0;

  vtkMFAdaptiveFrameField(const vtkMFAdaptiveFrameField&) = delete;
  void operator=(const vtkMFAdaptiveFrameField&) = delete;
  int EffectiveResampleDepth() const;
  /// The kernel's options from the properties; false (error reported) for invalid ones.
  bool KernelOptions(mf::AdaptiveFrameFieldOptions& o);
};

#endif
