#ifndef mfFuzzInput_h
#define mfFuzzInput_h
// The readers under fuzzing take a path: each input is written to one scratch file per process
// (in TMPDIR, else /dev/shm, which keeps the many small writes off the disk), which the reader then
// opens like a user's file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace mffuzz {
inline const std::string& scratchPath(const char* suffix)
{
  static const std::string path = [suffix] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/mffuzz-" + std::to_string(getpid()) + suffix;
  }();
  return path;
}

/// Writes data to the scratch file and returns its path; aborts if it cannot (a harness error,
/// not a finding).
inline const std::string& writeInput(const std::uint8_t* data, std::size_t size, const char* suffix)
{
  const std::string& path = scratchPath(suffix);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

/// A violated invariant: print what and abort, which libFuzzer reports as a crash with the input.
[[noreturn]] inline void fail(const char* what)
{
  std::fprintf(stderr, "invariant violated: %s\n", what);
  std::abort();
}
} // namespace mffuzz

#endif
