// Internal (not wrapped): the progress hook a filter hands its kernel (the kernel options'
// `progress`), one policy for every filter: the kernel's fraction p in [0, 1] is reported as the
// filter's progress from + (to - from) p, and the hook returns false (the kernel stops) once the
// filter is aborted.
#ifndef vtkMFProgress_h
#define vtkMFProgress_h

#include "MetricFieldsFiltersModule.h"

#include <functional>

class vtkAlgorithm;

namespace mfvtk {
/// What an abort leaves in the output.
enum class OnAbort
{
  /// The kernel's partial result (vtkMFFrameField: the field reached so far, `Aborted` = 1): the
  /// hook reads the filter's AbortExecute flag only.
  KeepOutput,
  /// Nothing: the hook asks vtkAlgorithm::CheckAbort (VTK 9.2), which also sees an aborted
  /// upstream filter and makes the executive empty the output (AbortExecute before VTK 9.2).
  DiscardOutput
};

/// The hook; `self` must outlive it (the filter's RequestData).
METRICFIELDSFILTERS_EXPORT std::function<bool(double)> kernelProgress(vtkAlgorithm* self,
                                                                      double from,
                                                                      double to,
                                                                      OnAbort onAbort);
} // namespace mfvtk

#endif
