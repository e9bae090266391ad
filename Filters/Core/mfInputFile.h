#ifndef mfInputFile_h
#define mfInputFile_h
// What an input file claims about itself, checked before a reader trusts it. VTK's readers
// allocate whatever a header declares (a 6-line legacy file with "POINTS 1000000000000 float"
// aborted the program inside vtkPoints), and echo whatever they could not parse. These checks
// read only the header text of a file (never its data) and refuse, naming the declaration:
//  - a path that is not a regular, readable file (a directory, say);
//  - a file that does not start the way its format must (binary garbage);
//  - a declared size whose data cannot fit in the file (truncated or corrupt) or whose arrays
//    would need more than the memory limit.
// A check passes whenever it cannot decide (an unknown section, an unusual header): it only
// refuses what is provably wrong, so that valid files are never refused.
#include <cstdint>
#include <string>

namespace mf {
/// Text that is safe to print: bytes outside printable ASCII, except newline and tab, are written
/// as \xNN, and the result is cut to about maxLength characters ("...").
std::string printable(const std::string& text, std::size_t maxLength = 120);

/// The default memory limit of the readers, in bytes: three quarters of the physical memory (as
/// vtkMFFrameField's MaximumMemory), 4 GiB where it cannot be found.
double defaultMemoryLimit();

/// Throws InputError unless `path` names a regular file that can be opened for reading.
void requireRegularFile(const std::string& path);

/// requireRegularFile, then, by the file's extension, the header checks above: VTK XML (.vtu,
/// .vti, .vtp, .vtr, .vts), legacy VTK (.vtk), PLY (.ply) and STL (.stl). Other extensions get
/// the regular-file check only (their readers grow with what they read). Throws InputError.
void checkInputFile(const std::string& path, double memoryLimit = defaultMemoryLimit());
} // namespace mf

#endif
