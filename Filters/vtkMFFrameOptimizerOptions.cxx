#include "vtkMFFrameOptimizerOptions.h"

#include "vtkMFAdaptiveFrameField.h"
#include "vtkMFFrameField.h"
#include "vtkMFProgress.h"
#include "vtkMFThreads.h"

namespace {
// The properties both filters have; every other option keeps the kernel's default.
template<class Filter>
mf::FrameOptimizerOptions sharedOptions(Filter* filter,
                                        double progressFrom,
                                        double progressTo,
                                        mfvtk::OnAbort onAbort)
{
  mf::FrameOptimizerOptions opt;
  opt.maxIterations = filter->GetMaximumIterations();
  opt.identityTolerance = filter->GetIdentityTransportTolerance();
  opt.parallelFor = vtkMFSMPParallelFor(filter->GetUseAllCores(), filter->GetThreadNumber());
  opt.progress = mfvtk::kernelProgress(filter, progressFrom, progressTo, onAbort);
  return opt;
}
} // namespace

namespace mfvtk {
mf::FrameOptimizerOptions frameOptimizerOptions(vtkMFFrameField* filter,
                                                double progressFrom,
                                                double progressTo)
{
  // An aborted run's output is the field reached so far.
  mf::FrameOptimizerOptions opt =
    sharedOptions(filter, progressFrom, progressTo, mfvtk::OnAbort::KeepOutput);
  opt.tauMult = filter->GetTauMultiplier();
  opt.tauExp = filter->GetTauExponent();
  opt.refineTau = filter->GetRefineTau();
  opt.relativeTolerance = filter->GetRelativeTolerance();
  opt.cgMaxIterations = filter->GetCGMaximumIterations();
  opt.cgTolerance = filter->GetCGTolerance();
  opt.singlePrecision = filter->GetSinglePrecision();
  opt.coarseToFine = filter->GetCoarseToFine();
  opt.coarsestSize = filter->GetCoarsestSize();
  opt.maxCoarseHolonomy = filter->GetMaximumCoarseHolonomy();
  opt.initialField = static_cast<mf::InitialField>(filter->GetInitialField());
  opt.seed = static_cast<unsigned long long>(filter->GetSeed());
  return opt;
}

mf::FrameOptimizerOptions frameOptimizerOptions(vtkMFAdaptiveFrameField* filter,
                                                double progressFrom,
                                                double progressTo)
{
  // As vtkMFRotationCoefficients: an aborted run leaves the outputs empty.
  return sharedOptions(filter, progressFrom, progressTo, mfvtk::OnAbort::DiscardOutput);
}
} // namespace mfvtk
