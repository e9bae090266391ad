// Internal (not wrapped): the MBO options (mf::FrameOptimizerOptions) of the two frame filters
// from their properties, in one place. vtkMFFrameField exposes every option the voxel optimiser
// reads; vtkMFAdaptiveFrameField exposes MaximumIterations and IdentityTransportTolerance (its
// octree solve keeps the kernel's defaults for the rest, and has no compact storage). Both take
// the shared properties, the threads (vtkMFThreads.h) and the progress (vtkMFProgress.h; an
// aborted vtkMFFrameField keeps the field reached so far, an aborted vtkMFAdaptiveFrameField
// leaves its outputs empty) through the same code, so that the same settings give the kernel the
// same options (TestFrameOptimizerOptions checks it field by field).
#ifndef vtkMFFrameOptimizerOptions_h
#define vtkMFFrameOptimizerOptions_h

#include "MetricFieldsFiltersModule.h"

#include "mfFrameOptimizer.h"

class vtkMFAdaptiveFrameField;
class vtkMFFrameField;

namespace mfvtk {
/// The options RequestData hands the kernel; its progress is reported over [progressFrom,
/// progressTo] of the filter's.
METRICFIELDSFILTERS_EXPORT mf::FrameOptimizerOptions frameOptimizerOptions(vtkMFFrameField* filter,
                                                                           double progressFrom,
                                                                           double progressTo);
METRICFIELDSFILTERS_EXPORT mf::FrameOptimizerOptions
frameOptimizerOptions(vtkMFAdaptiveFrameField* filter, double progressFrom, double progressTo);
} // namespace mfvtk

#endif
