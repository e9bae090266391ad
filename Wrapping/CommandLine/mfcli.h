#ifndef mfcli_h
#define mfcli_h
// The `metricfields` command-line tool: a registry of subcommands, a small option parser and the
// shared I/O helpers. Each subcommand lives in its own file mfcli<Name>.cxx and registers itself:
//
//   static mfcli::Registrar reg({"name", "one-line summary", "usage line(s)", {options...}, run});
//
// run(args) does the work and returns the line the tool prints on success (unless --quiet).
// Exit codes: 0 success, 1 the input data or the computation failed (message on stderr),
// 2 usage error (unknown option, missing or malformed value).
#include "mfcliError.h"

#include "vtkSmartPointer.h"

#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkImageData;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace mfcli {
constexpr int ExitOk = 0;
constexpr int ExitFailure = 1;
constexpr int ExitUsage = 2;

struct Option
{
  std::string name;    ///< e.g. "--k"
  int values;          ///< number of values it takes (0 for a flag)
  std::string metavar; ///< e.g. "K"
  std::string help;
};

class Arguments
{
public:
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> values;

  bool has(const std::string& name) const { return values.count(name) > 0; }
  std::string string(const std::string& name, const std::string& fallback = "") const;
  double real(const std::string& name, double fallback) const;
  long long integer(const std::string& name, long long fallback) const;
  std::vector<double> reals(const std::string& name) const;
  /// The value of a required option (UsageError if absent).
  std::string required(const std::string& name) const;
  /// Exactly n positional arguments (UsageError otherwise).
  void expectPositional(std::size_t n, const char* what) const;
};

struct Command
{
  std::string name;
  std::string summary;
  std::string usage;
  std::vector<Option> options;
  /// Runs the subcommand and returns its one-line summary (printed unless --quiet); errors are
  /// thrown (UsageError, Failure).
  std::function<std::string(const Arguments&)> run;
};

std::vector<Command>& commands();

struct Registrar
{
  explicit Registrar(Command command);
};

/// Global settings from the common options (--quiet, --threads).
struct Settings
{
  bool quiet = false;
  int threads = 0; ///< 0 = all cores
};
Settings& settings();

// ---- I/O (by file extension) -----------------------------------------------------------------
/// Tetrahedral mesh: .vtu, .vtk (legacy) or .mesh (Medit).
vtkSmartPointer<vtkUnstructuredGrid> readMesh(const std::string& path);
/// Closed triangle surface: .stl, .obj, .ply, .off, .vtp.
vtkSmartPointer<vtkPolyData> readSurface(const std::string& path);
/// Any VTK data object as VTK XML (.vtu, .vti, .vtp by type), legacy .vtk or Medit .mesh (tets
/// only). Atomic (mf::AtomicFile): on any failure the old file stays and a Failure names the
/// reason; an input of this command (mf::protectInput) is never replaced.
void write(vtkDataObject* data, const std::string& path);
/// The bytes of `data` as the VTK format of `path`'s extension (.vtu, .vti, .vtp, .vtk), written
/// to `out`; Failure on an unsupported extension or a writer error.
void writeData(vtkDataObject* data, const std::string& path, std::ostream& out);
/// VTK's error or warning text without its "ERROR: In FILE, line N ... Class (0x...): " prefix.
std::string vtkMessageText(const char* text);
/// The Failure of a writer of `path` that reported `errors` (VTK message texts).
Failure writeFailure(const std::string& path, const std::vector<std::string>& errors);
/// Reads any VTK XML file (.vtu, .vti, .vtp).
vtkSmartPointer<vtkDataObject> readXML(const std::string& path);
/// A VTK XML image (.vti); Failure if the file holds something else.
vtkSmartPointer<vtkImageData> readImage(const std::string& path);

/// Runs algorithm->Update() with a progress bar (unless --quiet) labelled `stage`. Error
/// messages the algorithm reports are collected; throws Failure with them if it failed.
void update(vtkAlgorithm* algorithm, const std::string& stage);

/// Prints a line to stdout unless --quiet.
void info(const std::string& line);

/// Lower-case extension including the dot, e.g. ".vtu".
std::string extension(const std::string& path);

/// Failure "the output 'PATH' is a directory; WHY" if `path` is a directory (or a link to one):
/// the final rename onto it would fail only after all the work.
void refuseDirectory(const std::string& path, const std::string& why);
/// Failure "the output 'PATH' is a file; run's -o names the folder to write" if `path` exists and
/// is not a directory (`run` makes or replaces a folder there).
void refuseNonFolder(const std::string& path);
} // namespace mfcli

#endif
