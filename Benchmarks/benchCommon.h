// What the benchmark programs share: the command line, the threads, the input mesh, the clocks
// and the peak memory. Benchmarks print numbers; they never fail on timing.
#ifndef benchCommon_h
#define benchCommon_h

#include "vtkMFMeditReader.h"

#include "mfConnection.h"
#include "mfError.h"

#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>

namespace bench {

/// The default input: Testing/Data/cubeM.mesh (TetGen -pq1.4a0.0001 on the unit cube, 21,877
/// tets).
inline std::string defaultMesh()
{
  return std::string(METRICFIELDS_DATA_DIR) + "/cubeM.mesh";
}

/// Walks argv: `next()` gives the value of the current option (nullptr when missing).
struct Arguments
{
  int argc;
  char** argv;
  int i = 0;

  bool more() { return ++this->i < this->argc; }
  std::string option() const { return this->argv[this->i]; }
  const char* next() { return this->i + 1 < this->argc ? this->argv[++this->i] : nullptr; }
};

/// The connection scheme by its CLI name (mf::connectionSchemeFromName); -1 if unknown.
inline int schemeFromName(const char* name)
{
  try {
    return static_cast<int>(mf::connectionSchemeFromName(name));
  } catch (const mf::InputError&) {
    return -1;
  }
}

inline const char* schemeName(int scheme)
{
  return mf::connectionSchemeName(static_cast<mf::ConnectionScheme>(scheme));
}

/// The options every benchmark takes: --mesh FILE, --depths D0 D1, --threads N (0: all cores),
/// --scheme NAME (default mf::kDefaultConnectionScheme).
struct CommonOptions
{
  std::string mesh = defaultMesh();
  int firstDepth;
  int lastDepth;
  int threads = 0;
  int scheme = static_cast<int>(mf::kDefaultConnectionScheme);

  CommonOptions(int first, int last) : firstDepth(first), lastDepth(last) {}

  /// Reads argv; an option that is not a common one goes to own(option, args), which reads its
  /// values with args.next() and returns false for an unknown or malformed option. False if any
  /// option was refused (print the usage then).
  bool parse(int argc,
             char** argv,
             const std::function<bool(const std::string& option, Arguments& args)>& own)
  {
    Arguments args{argc, argv};
    while (args.more()) {
      const std::string a = args.option();
      const char* v = nullptr;
      if (a == "--mesh") {
        if (!(v = args.next()))
          return false;
        this->mesh = v;
      } else if (a == "--depths") {
        if (!(v = args.next()))
          return false;
        this->firstDepth = std::atoi(v);
        if (!(v = args.next()))
          return false;
        this->lastDepth = std::atoi(v);
      } else if (a == "--threads") {
        if (!(v = args.next()))
          return false;
        this->threads = std::atoi(v);
      } else if (a == "--scheme") {
        if (!(v = args.next()) || (this->scheme = schemeFromName(v)) < 0)
          return false;
      } else if (!own(a, args)) {
        return false;
      }
    }
    return true;
  }
};

/// The application's threads: vtkSMPTools' STDThread backend with `threads` threads (0: all
/// cores). Returns the number of threads it will use.
inline int setUpThreads(int threads)
{
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(threads);
  return vtkSMPTools::GetEstimatedNumberOfThreads();
}

/// The same thread count for a MetricFields filter (it runs its loops in its own scope).
template<class Filter>
void applyThreads(Filter* filter, int threads)
{
  filter->SetUseAllCores(threads <= 0);
  if (threads > 0)
    filter->SetThreadNumber(threads);
}

/// The mesh of a .mesh (Medit) file; null, with a message, if it cannot be read.
inline vtkSmartPointer<vtkUnstructuredGrid> readMesh(const std::string& path)
{
  vtkNew<vtkMFMeditReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> mesh = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || mesh->GetNumberOfCells() == 0) {
    std::fprintf(stderr, "could not read %s\n", path.c_str());
    return nullptr;
  }
  return mesh;
}

/// A memory line of /proc/self/status ("VmHWM:", "VmRSS:") in MiB; -1 if missing.
inline double statusMiB(const char* key)
{
  std::ifstream status("/proc/self/status");
  const std::string k = key;
  std::string line;
  while (std::getline(status, line)) {
    if (line.compare(0, k.size(), k) == 0)
      return std::atof(line.c_str() + k.size()) / 1024.0;
  }
  return -1;
}

/// Peak resident set size (VmHWM) of the process in MiB.
inline double peakMiB()
{
  return statusMiB("VmHWM:");
}

/// Current resident set size (VmRSS) of the process in MiB.
inline double residentMiB()
{
  return statusMiB("VmRSS:");
}

/// Resets the high-water mark (Linux), so that peakMiB() measures from here on.
inline void resetPeak()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
}

/// CPU time of the process (all threads): on a loaded shared machine the wall time measures the
/// other jobs too.
inline double cpuSeconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Wall seconds since t0.
inline double seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace bench

#endif
