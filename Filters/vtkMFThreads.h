/**
 * @file   vtkMFThreads.h
 * @brief  The filters' one threading policy: kernel loops (mf::ParallelFor) run on vtkSMPTools.
 *
 * Every threaded MetricFields filter has the two properties TTK's filters have, UseAllCores
 * (default on) and ThreadNumber (used when UseAllCores is off), and hands the kernel the
 * ParallelFor made here. The process-wide vtkSMPTools state (backend, thread count) is never
 * changed: each parallel phase runs inside a vtkSMPTools::LocalScope that caps the thread count.
 * ParaView 5.11's VTK (Debian) defaults to the Sequential backend and ParaView offers no setting
 * for it, so when the application's backend is Sequential and the filter is asked for more than
 * one thread, that scope selects STDThread (always compiled in) for the filter's own loops only.
 * With ThreadNumber = 1 (UseAllCores off) everything runs on the calling thread.
 *
 * Exceptions thrown by a block are caught on the worker, the remaining blocks are skipped, and
 * the first exception is rethrown on the calling thread after the loop (vtkSMPTools does not
 * carry exceptions across threads).
 *
 * @sa mfParallel.h (the kernel side of the hook)
 */
#ifndef vtkMFThreads_h
#define vtkMFThreads_h

#include "mfParallel.h"

/// The ParallelFor a filter hands to the kernel. threadNumber is used when useAllCores is false
/// (values below 1 count as 1).
mf::ParallelFor vtkMFSMPParallelFor(bool useAllCores, int threadNumber);

/// The number of threads vtkMFSMPParallelFor(useAllCores, threadNumber) will use (for reports).
int vtkMFEstimatedNumberOfThreads(bool useAllCores, int threadNumber);

#endif
