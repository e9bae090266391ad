#include "vtkMFProgress.h"

#include "vtkAlgorithm.h"
#include "vtkVersionMacros.h"

namespace mfvtk {
std::function<bool(double)> kernelProgress(vtkAlgorithm* self,
                                           double from,
                                           double to,
                                           OnAbort onAbort)
{
  return [self, from, to, onAbort](double p) {
    self->UpdateProgress(from + (to - from) * p);
#if VTK_MAJOR_VERSION > 9 || (VTK_MAJOR_VERSION == 9 && VTK_MINOR_VERSION >= 2)
    if (onAbort == OnAbort::DiscardOutput)
      return !self->CheckAbort();
#endif
    return !self->GetAbortExecute();
  };
}
} // namespace mfvtk
