/**
 * @class   vtkMFFrameStreamlines
 * @brief   streamlines of one direction of a frame field, octahedral ambiguity resolved locally
 *
 * A frame field has no global "first vector": at each voxel the three frame vectors (and their
 * negatives) are interchangeable. The streamline therefore follows, at every step, the frame
 * vector (of the 6 candidates +-F_i/|F_i|) best aligned with its current direction, interpolated
 * trilinearly from the 8 surrounding voxels after each voxel's candidate has been matched to that
 * direction. The seed's starting direction is frame vector Direction (0, 1, 2) of its voxel.
 * Integration is second-order Runge-Kutta (midpoint), forward and backward from each seed, and
 * stops on leaving the valid (Mask != 0) voxels, after MaximumNumberOfSteps, or at a sharp turn
 * (a singular curve).
 *
 * Input 0: the frames image (a 9-component array, default `Frame`, and optionally `Mask`).
 * Input 1 (optional): seed points (any vtkDataSet); without it, every SeedStride-th valid voxel
 * along each axis seeds a line.
 * Output: vtkPolyData polylines with cell data `SeedId` and `Length`.
 *
 * @sa mf::frameStreamlines, mf::gridSeeds (mfFrameStreamlines.h), the kernel this filter wraps
 */
#ifndef vtkMFFrameStreamlines_h
#define vtkMFFrameStreamlines_h

#include "MetricFieldsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class METRICFIELDSFILTERS_EXPORT vtkMFFrameStreamlines : public vtkPolyDataAlgorithm
{
public:
  static vtkMFFrameStreamlines* New();
  vtkTypeMacro(vtkMFFrameStreamlines, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Seeds (optional): the points of any vtkDataSet.
  void SetSourceConnection(vtkAlgorithmOutput* algOutput);

  ///@{
  /// Which frame vector the seeds start along (0, 1 or 2; default 0).
  vtkSetClampMacro(Direction, int, 0, 2);
  vtkGetMacro(Direction, int);
  ///@}

  ///@{
  /// Step length as a fraction of the smallest voxel spacing (default 0.25).
  vtkSetClampMacro(StepLength, double, 1e-3, 10.0);
  vtkGetMacro(StepLength, double);
  ///@}

  ///@{
  /// Maximum number of steps in each direction from a seed (default 1000).
  vtkSetClampMacro(MaximumNumberOfSteps, int, 1, 1000000);
  vtkGetMacro(MaximumNumberOfSteps, int);
  ///@}

  ///@{
  /// Seed every SeedStride-th valid voxel when no seeds are connected (default 4).
  vtkSetClampMacro(SeedStride, int, 1, 1024);
  vtkGetMacro(SeedStride, int);
  ///@}

protected:
  vtkMFFrameStreamlines();
  ~vtkMFFrameStreamlines() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Direction = 0;
  double StepLength = 0.25;
  int MaximumNumberOfSteps = 1000;
  int SeedStride = 4;

private:
  vtkMFFrameStreamlines(const vtkMFFrameStreamlines&) = delete;
  void operator=(const vtkMFFrameStreamlines&) = delete;
};

#endif
