#include "vtkMFThreads.h"

#include "vtkSMPTools.h"

#include <atomic>
#include <cstring>
#include <exception>
#include <mutex>
#include <string>

namespace {
vtkSMPTools::Config scopeConfig(bool useAllCores, int threadNumber)
{
  const int threads = useAllCores ? 0 : (threadNumber < 1 ? 1 : threadNumber);
  std::string backend = vtkSMPTools::GetBackend();
  if (threads != 1 && backend == "Sequential") {
    backend = "STDThread";
  }
  return vtkSMPTools::Config(threads, backend, false);
}
} // namespace

mf::ParallelFor vtkMFSMPParallelFor(bool useAllCores, int threadNumber)
{
  const vtkSMPTools::Config config = scopeConfig(useAllCores, threadNumber);
  return [config](long long n, const std::function<void(long long)>& body) {
    std::exception_ptr error;
    std::mutex mutex;
    std::atomic<bool> failed(false);
    vtkSMPTools::LocalScope(config, [&]() {
      vtkSMPTools::For(0, static_cast<vtkIdType>(n), 1, [&](vtkIdType b, vtkIdType e) {
        for (vtkIdType k = b; k < e && !failed.load(); ++k) {
          try {
            body(static_cast<long long>(k));
          } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!error)
              error = std::current_exception();
            failed.store(true);
          }
        }
      });
    });
    if (error)
      std::rethrow_exception(error);
  };
}

int vtkMFEstimatedNumberOfThreads(bool useAllCores, int threadNumber)
{
  int threads = 1;
  vtkSMPTools::LocalScope(scopeConfig(useAllCores, threadNumber),
                          [&]() { threads = vtkSMPTools::GetEstimatedNumberOfThreads(); });
  return threads;
}
