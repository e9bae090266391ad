/**
 * @class   vtkMFFrameGlyphs
 * @brief   small boxes showing the frames F of a frame field, on a subsampled voxel grid
 *
 * Input: a vtkImageData whose points or cells carry a 9-component frame array (row-major F, its
 * columns the three frame vectors; default: the array `Frame` that vtkMFFrameField writes, chosen
 * with SetInputArrayToProcess(0, ...)) and optionally the unsigned char array `Mask`
 * (voxels with Mask == 0 get no glyph).
 *
 * Output: vtkPolyData of parallelepipeds, one per sampled voxel, with edges ScaleFactor * F_i *
 * (Stride * spacing) / max |F_i|, so that the longest frame vector of the field spans
 * ScaleFactor of the sample distance and relative sizes (the metric's hex sizes) stay visible.
 * Cell data `FrameAxis` (0, 1, 2): the frame vector normal to each face, for colouring.
 *
 * @sa mf::frameGlyphs (mfFrameGlyphs.h), the kernel this filter wraps
 */
#ifndef vtkMFFrameGlyphs_h
#define vtkMFFrameGlyphs_h

#include "MetricFieldsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class METRICFIELDSFILTERS_EXPORT vtkMFFrameGlyphs : public vtkPolyDataAlgorithm
{
public:
  static vtkMFFrameGlyphs* New();
  vtkTypeMacro(vtkMFFrameGlyphs, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Glyph every Stride-th voxel along each axis (>= 1, default 2).
  vtkSetClampMacro(Stride, int, 1, 1024);
  vtkGetMacro(Stride, int);
  ///@}

  ///@{
  /// Size of the largest glyph relative to the sample distance (default 0.6).
  vtkSetClampMacro(ScaleFactor, double, 1e-6, 100.0);
  vtkGetMacro(ScaleFactor, double);
  ///@}

protected:
  vtkMFFrameGlyphs();
  ~vtkMFFrameGlyphs() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Stride = 2;
  double ScaleFactor = 0.6;

private:
  vtkMFFrameGlyphs(const vtkMFFrameGlyphs&) = delete;
  void operator=(const vtkMFFrameGlyphs&) = delete;
};

#endif
