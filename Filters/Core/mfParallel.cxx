#include "mfParallel.h"

#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

namespace mf {
namespace {
// A persistent pool: the optimiser runs thousands of short parallel phases (several per CG
// iteration), so threads are started once and woken per phase instead of spawned per phase.
class ThreadPool
{
public:
  explicit ThreadPool(int threads)
  {
    for (int k = 1; k < threads; ++k)
      this->Workers.emplace_back([this]() { this->workerLoop(); });
  }
  ~ThreadPool()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Stop = true;
    }
    this->Wake.notify_all();
    for (auto& t : this->Workers)
      t.join();
  }
  int size() const { return static_cast<int>(this->Workers.size()) + 1; }

  void run(long long n, const std::function<void(long long)>& body)
  {
    std::lock_guard<std::mutex> serial(this->RunMutex); // one job at a time per pool
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Body = &body;
      this->N = n;
      this->Next.store(0);
      this->Error = nullptr;
      this->Active = static_cast<int>(this->Workers.size());
      ++this->Generation;
    }
    this->Wake.notify_all();
    this->work();
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Done.wait(lock, [this]() { return this->Active == 0; });
    this->Body = nullptr;
    if (this->Error)
      std::rethrow_exception(this->Error);
  }

private:
  void work()
  {
    for (;;) {
      const long long b = this->Next.fetch_add(1);
      if (b >= this->N)
        return;
      try {
        (*this->Body)(b);
      } catch (...) {
        std::lock_guard<std::mutex> lock(this->Mutex);
        if (!this->Error)
          this->Error = std::current_exception();
        this->Next.store(this->N); // stop handing out blocks
      }
    }
  }
  void workerLoop()
  {
    unsigned long long seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(this->Mutex);
        this->Wake.wait(lock, [&]() { return this->Stop || this->Generation != seen; });
        if (this->Stop)
          return;
        seen = this->Generation;
      }
      this->work();
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        if (--this->Active == 0)
          this->Done.notify_one();
      }
    }
  }

  std::vector<std::thread> Workers;
  std::mutex Mutex, RunMutex;
  std::condition_variable Wake, Done;
  const std::function<void(long long)>* Body = nullptr;
  long long N = 0;
  std::atomic<long long> Next{0};
  std::exception_ptr Error;
  int Active = 0;
  unsigned long long Generation = 0;
  bool Stop = false;
};
} // namespace

ParallelFor threadParallelFor(int threads)
{
  int t = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  if (t < 1)
    t = 1;
  if (t == 1) {
    return [](long long n, const std::function<void(long long)>& body) {
      for (long long b = 0; b < n; ++b)
        body(b);
    };
  }
  auto pool = std::make_shared<ThreadPool>(t);
  return [pool](long long n, const std::function<void(long long)>& body) { pool->run(n, body); };
}

} // namespace mf
