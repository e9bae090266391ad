// mfvtk::frameOptimizerOptions (vtkMFFrameOptimizerOptions.h): the MBO options vtkMFFrameField and
// vtkMFAdaptiveFrameField hand the kernel. Their defaults are the kernel's (but for the two
// documented exceptions), the same settings give the kernel the same options field by field,
// every property of the uniform filter reaches its kernel field, and the threads and the progress
// hook are the filter's.
#include "vtkMFAdaptiveFrameField.h"
#include "vtkMFFrameField.h"
#include "vtkMFFrameOptimizerOptions.h"

#include "mfFrameOptimizer.h"

#include "vtkNew.h"

#include <gtest/gtest.h>

#include <mutex>
#include <set>
#include <thread>
#include <utility>

namespace {
// Every option of mf::FrameOptimizerOptions but the two hooks (checked by their behaviour below).
void expectSameOptions(const mf::FrameOptimizerOptions& a, const mf::FrameOptimizerOptions& b)
{
  EXPECT_EQ(a.maxIterations, b.maxIterations);
  EXPECT_EQ(a.tauMult, b.tauMult);
  EXPECT_EQ(a.tauExp, b.tauExp);
  EXPECT_EQ(a.refineTau, b.refineTau);
  EXPECT_EQ(a.relativeTolerance, b.relativeTolerance);
  EXPECT_EQ(a.cgMaxIterations, b.cgMaxIterations);
  EXPECT_EQ(a.cgTolerance, b.cgTolerance);
  EXPECT_EQ(a.coarseToFine, b.coarseToFine);
  EXPECT_EQ(a.coarsestSize, b.coarsestSize);
  EXPECT_EQ(a.maxCoarseHolonomy, b.maxCoarseHolonomy);
  EXPECT_EQ(a.initialField, b.initialField);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.initialRotation.size(), b.initialRotation.size());
  EXPECT_EQ(a.projection.maxSteps, b.projection.maxSteps);
  EXPECT_EQ(a.projection.acceptGradient, b.projection.acceptGradient);
  EXPECT_EQ(a.projection.maxRotation, b.projection.maxRotation);
  EXPECT_EQ(a.projection.fallbackSeeds, b.projection.fallbackSeeds);
  EXPECT_EQ(a.projection.fallbackNewton.maxIterations, b.projection.fallbackNewton.maxIterations);
  EXPECT_EQ(a.projection.fallbackNewton.gradientTolerance,
            b.projection.fallbackNewton.gradientTolerance);
  EXPECT_EQ(a.projectionSkip, b.projectionSkip);
  EXPECT_EQ(a.identityTolerance, b.identityTolerance);
  EXPECT_EQ(a.singlePrecision, b.singlePrecision);
  EXPECT_EQ(a.threads, b.threads);
}

// The threads the hook ran 64 blocks on.
std::set<std::thread::id> threadsOf(const mf::ParallelFor& parallelFor)
{
  std::set<std::thread::id> ids;
  std::mutex mutex;
  parallelFor(64, [&](long long) {
    std::lock_guard<std::mutex> lock(mutex);
    ids.insert(std::this_thread::get_id());
  });
  return ids;
}

TEST(FrameOptimizerOptions, DefaultsAreTheKernels)
{
  const mf::FrameOptimizerOptions kernel;
  vtkNew<vtkMFFrameField> uniform;
  // The uniform filter's one exception: compact storage on (the kernel's default is double).
  mf::FrameOptimizerOptions u = mfvtk::frameOptimizerOptions(uniform, 0.0, 1.0);
  EXPECT_TRUE(u.singlePrecision);
  u.singlePrecision = false;
  expectSameOptions(u, kernel);
  // The adaptive filter's one exception: IdentityTransportTolerance 1e-14 (the kernel's is 0).
  vtkNew<vtkMFAdaptiveFrameField> adaptive;
  mf::FrameOptimizerOptions a = mfvtk::frameOptimizerOptions(adaptive, 0.0, 1.0);
  EXPECT_EQ(a.identityTolerance, 1e-14);
  a.identityTolerance = kernel.identityTolerance;
  expectSameOptions(a, kernel);
}

TEST(FrameOptimizerOptions, SameSettingsSameKernelOptions)
{
  // The adaptive filter's properties, set alike on both (the uniform filter's others at their
  // defaults, SinglePrecision off: the octree solve has no compact storage).
  for (const auto& [iterations, identity] :
       {std::pair<int, double>{300, 0.0}, {37, 3e-13}, {1, 1e-6}, {1000000, 1e-14}}) {
    SCOPED_TRACE(iterations);
    vtkNew<vtkMFFrameField> uniform;
    vtkNew<vtkMFAdaptiveFrameField> adaptive;
    uniform->SetSinglePrecision(false);
    uniform->SetMaximumIterations(iterations);
    adaptive->SetMaximumIterations(iterations);
    uniform->SetIdentityTransportTolerance(identity);
    adaptive->SetIdentityTransportTolerance(identity);
    const mf::FrameOptimizerOptions u = mfvtk::frameOptimizerOptions(uniform, 0.0, 1.0);
    const mf::FrameOptimizerOptions a = mfvtk::frameOptimizerOptions(adaptive, 0.0, 1.0);
    EXPECT_EQ(u.maxIterations, iterations);
    EXPECT_EQ(u.identityTolerance, identity);
    expectSameOptions(u, a);
  }
}

TEST(FrameOptimizerOptions, EveryUniformPropertyReachesTheKernel)
{
  vtkNew<vtkMFFrameField> f;
  f->SetMaximumIterations(17);
  f->SetTauMultiplier(12.5);
  f->SetTauExponent(2.5);
  f->SetRefineTau(3.25);
  f->SetRelativeTolerance(2e-3);
  f->SetCGMaximumIterations(9);
  f->SetCGTolerance(5e-3);
  f->SetIdentityTransportTolerance(1e-12);
  f->SetSinglePrecision(false);
  f->SetCoarseToFine(false);
  f->SetCoarsestSize(5);
  f->SetMaximumCoarseHolonomy(0.375);
  f->SetInitialField(vtkMFFrameField::INITIAL_RANDOM);
  f->SetSeed(42);
  const mf::FrameOptimizerOptions o = mfvtk::frameOptimizerOptions(f, 0.0, 1.0);
  EXPECT_EQ(o.maxIterations, 17);
  EXPECT_EQ(o.tauMult, 12.5);
  EXPECT_EQ(o.tauExp, 2.5);
  EXPECT_EQ(o.refineTau, 3.25);
  EXPECT_EQ(o.relativeTolerance, 2e-3);
  EXPECT_EQ(o.cgMaxIterations, 9);
  EXPECT_EQ(o.cgTolerance, 5e-3);
  EXPECT_EQ(o.identityTolerance, 1e-12);
  EXPECT_FALSE(o.singlePrecision);
  EXPECT_FALSE(o.coarseToFine);
  EXPECT_EQ(o.coarsestSize, 5);
  EXPECT_EQ(o.maxCoarseHolonomy, 0.375);
  EXPECT_EQ(o.initialField, mf::InitialField::Random);
  EXPECT_EQ(o.seed, 42u);
}

// The hooks of both filters: one thread when UseAllCores is off and ThreadNumber is 1 (every block
// on the calling thread), the progress mapped to [from, to] of the filter's, and false once the
// filter is aborted.
template<class Filter>
void expectFilterHooks()
{
  vtkNew<Filter> f;
  f->SetUseAllCores(false);
  f->SetThreadNumber(1);
  const mf::FrameOptimizerOptions o = mfvtk::frameOptimizerOptions(f, 0.25, 0.75);
  ASSERT_TRUE(o.parallelFor);
  const std::set<std::thread::id> ids = threadsOf(o.parallelFor);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(*ids.begin(), std::this_thread::get_id());
  ASSERT_TRUE(o.progress);
  EXPECT_TRUE(o.progress(0.5));
  EXPECT_DOUBLE_EQ(f->GetProgress(), 0.5);
  EXPECT_TRUE(o.progress(1.0));
  EXPECT_DOUBLE_EQ(f->GetProgress(), 0.75);
  f->SetAbortExecute(1);
  EXPECT_FALSE(o.progress(0.0));
}

TEST(FrameOptimizerOptions, ThreadsAndProgressAreTheFilters)
{
  expectFilterHooks<vtkMFFrameField>();
  expectFilterHooks<vtkMFAdaptiveFrameField>();
}
} // namespace
