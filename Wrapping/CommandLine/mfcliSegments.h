#ifndef mfcliSegments_h
#define mfcliSegments_h
// The inputs of the `walk` and `transport` subcommands (a mesh and a segment file), and their
// text output.
#include "mfcli.h"
#include "mfcliSegmentFile.h"

#include "mfAtomicFile.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace mfcli {
/// The inputs of `walk` and `transport`: the mesh (the one positional argument) and the segments
/// of --segments.
struct SegmentInput
{
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  std::vector<Segment> segments;
};
SegmentInput readSegmentInput(const Arguments& args);

/// A text result file, written atomically (mf::AtomicFile): the constructor opens a temporary
/// beside the path (Failure if it cannot), close() renames it over the path, and the destructor
/// removes it if close() was not reached, so that a failed command leaves no half-written result
/// and the old file untouched.
class TextOutput
{
public:
  explicit TextOutput(const std::string& path);
  ~TextOutput();
  TextOutput(const TextOutput&) = delete;
  TextOutput& operator=(const TextOutput&) = delete;
  std::FILE* get() const;
  /// Finishes the file; Failure if the data did not all reach it.
  void close();

private:
  std::unique_ptr<mf::AtomicFile> File;
};
} // namespace mfcli

#endif
