#include "mfTransporterPool.h"

namespace mf {
std::unique_ptr<MeshTransporter> MeshTransporterPool::take()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    if (!this->Free.empty()) {
      std::unique_ptr<MeshTransporter> t = std::move(this->Free.back());
      this->Free.pop_back();
      return t;
    }
  }
  return std::unique_ptr<MeshTransporter>(
    new MeshTransporter(this->Mesh, this->Conn, this->Settings));
}

void MeshTransporterPool::give(std::unique_ptr<MeshTransporter> t)
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  this->Free.push_back(std::move(t));
}

void MeshTransporterPool::addStatistics(TransportStats& stats, long long& tetsVisited) const
{
  for (const auto& t : this->Free) {
    stats += t->statistics();
    tetsVisited += static_cast<long long>(t->tetsVisited());
  }
}
} // namespace mf
