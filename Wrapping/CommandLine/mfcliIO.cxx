// Shared I/O of the CLI: readers and writers chosen by file extension, and Update() with a
// progress bar and error collection.
#include "mfcli.h"
#include "mfcliXMLWriter.h"

#include "mfAtomicFile.h"
#include "mfError.h"
#include "mfInputFile.h"
#include "mfMedit.h"
#include "vtkMFMeditReader.h"
#include "vtkMFTetMeshConversion.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataSetWriter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace mfcli {
std::string vtkMessageText(const char* text)
{
  std::string s = text ? text : "";
  const auto newline = s.find('\n');
  if (s.compare(0, 3, "ERR") == 0 || s.compare(0, 4, "Warn") == 0) {
    const auto close = s.find("): ", newline == std::string::npos ? 0 : newline);
    if (close != std::string::npos) {
      s = s.substr(close + 3);
    }
  }
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) {
    s.pop_back();
  }
  return s;
}

Failure writeFailure(const std::string& path, const std::vector<std::string>& errors)
{
  std::string msg = "cannot write '" + path + "'";
  for (const auto& e : errors) {
    // The executive's follow-up dump carries no information beyond the writer's own message.
    if (e.find("returned failure for request") == std::string::npos) {
      msg += "\n" + e;
    }
  }
  return Failure(msg);
}

namespace {
// Collects VTK's error and warning text during one update so that the CLI can print just the
// message (without VTK's file/line/pointer prefix) and decide the exit status.
class CollectingOutputWindow : public vtkOutputWindow
{
public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override { Errors.push_back(strip(text)); }
  void DisplayWarningText(const char* text) override { Warnings.push_back(strip(text)); }
  void DisplayGenericWarningText(const char* text) override { Warnings.push_back(strip(text)); }
  void DisplayText(const char* text) override { std::cerr << text; }

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

private:
  static std::string strip(const char* text) { return vtkMessageText(text); }
};
vtkStandardNewMacro(CollectingOutputWindow);

// Routes VTK's error and warning text to a CollectingOutputWindow while it lives, and restores
// the previous window even when the guarded call throws.
class ScopedCollector
{
public:
  ScopedCollector() : Previous(vtkOutputWindow::GetInstance())
  {
    vtkOutputWindow::SetInstance(this->Window);
  }
  ~ScopedCollector() { vtkOutputWindow::SetInstance(this->Previous); }
  ScopedCollector(const ScopedCollector&) = delete;
  ScopedCollector& operator=(const ScopedCollector&) = delete;
  CollectingOutputWindow* operator->() { return this->Window; }

private:
  vtkNew<CollectingOutputWindow> Window;
  vtkSmartPointer<vtkOutputWindow> Previous;
};

// Runs a VTK writer's Write(). The writers report a file they cannot open only as error text:
// Write() still returns 1, and vtkXMLDataObjectWriter / vtkDataSetWriter leave their error code at
// 0 (checked with ParaView 5.11's VTK), so the collected text decides.
template<typename Writer>
void runWriter(Writer* writer, const std::string& path)
{
  std::vector<std::string> errors;
  int ok = 0;
  {
    ScopedCollector collector;
    ok = writer->Write();
    errors = collector->Errors;
  }
  if (!ok || !errors.empty()) {
    throw writeFailure(path, errors);
  }
}

struct ProgressState
{
  std::string stage;
  int lastPercent = -1;
};

void onProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* state = static_cast<ProgressState*>(clientData);
  const double progress = *static_cast<double*>(callData);
  const int percent = static_cast<int>(progress * 100.0 + 0.5);
  if (percent == state->lastPercent) {
    return;
  }
  state->lastPercent = percent;
  const int width = 30;
  const int filled = percent * width / 100;
  std::fprintf(stderr,
               "\r%-16s [%s%s] %3d%%",
               state->stage.c_str(),
               std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(),
               percent);
  std::fflush(stderr);
}

// Every reader entry point: a regular file whose declared sizes fit the file and the memory,
// checked before a VTK reader allocates what the header claims (mfInputFile.h).
void requireReadable(const std::string& path)
{
  try {
    mf::checkInputFile(path);
  } catch (const mf::InputError& e) {
    throw Failure(e.what());
  }
  mf::protectInput(path); // no output of this command may replace it
}

vtkSmartPointer<vtkDataObject> readOFF(const std::string& path)
{
  std::ifstream in(path);
  std::string header;
  in >> header;
  if (header != "OFF") {
    throw Failure("'" + path + "' is not an OFF file (first token '" + header + "')");
  }
  long long numVertices = -1, numFaces = -1, numEdges = -1;
  in >> numVertices >> numFaces >> numEdges;
  if (!in || numVertices < 0 || numFaces < 0) {
    throw Failure("'" + path + "': malformed OFF header");
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  // The counts are only claims of the file: allocating 10^12 points up front aborted the program
  // inside VTK. Grow with what is read; a corrupt count then fails as a truncated list.
  for (long long i = 0; i < numVertices; ++i) {
    double x[3];
    if (!(in >> x[0] >> x[1] >> x[2])) {
      throw Failure("'" + path + "': truncated vertex list at vertex " + std::to_string(i));
    }
    points->InsertNextPoint(x);
  }
  vtkNew<vtkCellArray> polys;
  for (long long f = 0; f < numFaces; ++f) {
    long long n = 0;
    if (!(in >> n) || n < 3 || n > numVertices) {
      throw Failure("'" + path + "': malformed face " + std::to_string(f));
    }
    std::vector<vtkIdType> ids;
    for (long long k = 0; k < n; ++k) {
      long long v;
      if (!(in >> v) || v < 0 || v >= numVertices) {
        throw Failure("'" + path + "': face " + std::to_string(f) + " has an invalid vertex index");
      }
      ids.push_back(v);
    }
    std::string rest;
    std::getline(in, rest); // optional colour
    polys->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return surface;
}

template<typename Reader>
vtkSmartPointer<vtkDataObject> runReader(const std::string& path)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  update(reader, "reading");
  vtkSmartPointer<vtkDataObject> output = reader->GetOutputDataObject(0);
  return output;
}

// The data read from `path` as a T (the smart pointer keeps the reader's output alive), or a
// Failure saying the file does not hold `what`.
template<typename T>
vtkSmartPointer<T> holding(const vtkSmartPointer<vtkDataObject>& data,
                           const std::string& path,
                           const char* what)
{
  vtkSmartPointer<T> result = T::SafeDownCast(data);
  if (!result) {
    throw Failure("'" + path + "' does not hold " + what);
  }
  return result;
}

// The readers by file extension: tet meshes, then closed surfaces.
struct Format
{
  const char* extension;
  bool surface;
  vtkSmartPointer<vtkDataObject> (*read)(const std::string& path);
};
const Format kFormats[] = {
  {".vtu", false, runReader<vtkXMLUnstructuredGridReader>},
  {".vtk", false, runReader<vtkUnstructuredGridReader>},
  {".mesh", false, runReader<vtkMFMeditReader>},
  {".stl", true, runReader<vtkSTLReader>},
  {".obj", true, runReader<vtkOBJReader>},
  {".ply", true, runReader<vtkPLYReader>},
  {".off", true, readOFF},
  {".vtp", true, runReader<vtkXMLPolyDataReader>},
};

// Reads a mesh (surface = false) or a surface with the reader of the file's extension; Failure
// naming the expected extensions if it has none of them, or if the file holds no T.
template<typename T>
vtkSmartPointer<T> readByExtension(const std::string& path, bool surface, const char* what)
{
  requireReadable(path);
  const std::string ext = extension(path);
  std::vector<std::string> expected;
  for (const Format& f : kFormats) {
    if (f.surface == surface && ext == f.extension) {
      return holding<T>(f.read(path), path, what);
    }
    if (f.surface == surface) {
      expected.emplace_back(f.extension);
    }
  }
  std::string list;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == expected.size() ? " or " : ", ") + expected[i];
  }
  throw Failure("unsupported " + std::string(surface ? "surface" : "mesh") + " format '" + ext +
                "' for '" + path + "' (expected " + list + ")");
}
} // namespace

void refuseDirectory(const std::string& path, const std::string& why)
{
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw Failure("the output '" + path + "' is a directory; " + why);
  }
}

void refuseNonFolder(const std::string& path)
{
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status)) {
    throw Failure("the output '" + path + "' is a file; run's -o names the folder to write");
  }
}

std::string extension(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return "";
  }
  std::string ext = path.substr(dot);
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void info(const std::string& line)
{
  if (!settings().quiet) {
    std::cout << line << "\n";
  }
}

void update(vtkAlgorithm* algorithm, const std::string& stage)
{
  ScopedCollector window;
  ProgressState state;
  state.stage = stage;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(onProgress);
  progress->SetClientData(&state);
  const bool showProgress = !settings().quiet && isatty(STDERR_FILENO);
  unsigned long tag = 0;
  if (showProgress) {
    tag = algorithm->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  algorithm->Update();
  if (showProgress) {
    algorithm->RemoveObserver(tag);
    if (state.lastPercent >= 0) {
      std::fprintf(stderr, "\r%s\r", std::string(56, ' ').c_str());
    }
  }

  for (const auto& w : window->Warnings) {
    std::cerr << "warning: " << mf::printable(w, 4000) << "\n";
  }
  std::vector<std::string> errors;
  for (const auto& e : window->Errors) {
    // The executive's follow-up message carries no information beyond the filter's own.
    if (e.find("returned failure for request") == std::string::npos) {
      errors.push_back(e);
    }
  }
  if (!errors.empty() || algorithm->GetErrorCode() != 0 || !window->Errors.empty()) {
    std::ostringstream msg;
    for (std::size_t i = 0; i < errors.size(); ++i) {
      msg << (i ? "\n" : "") << errors[i];
    }
    if (errors.empty()) {
      msg << stage << " failed";
    }
    throw Failure(msg.str());
  }
}

vtkSmartPointer<vtkUnstructuredGrid> readMesh(const std::string& path)
{
  return readByExtension<vtkUnstructuredGrid>(path, false, "an unstructured grid");
}

vtkSmartPointer<vtkPolyData> readSurface(const std::string& path)
{
  return readByExtension<vtkPolyData>(path, true, "a surface");
}

vtkSmartPointer<vtkDataObject> readXML(const std::string& path)
{
  requireReadable(path);
  return runReader<vtkXMLGenericDataObjectReader>(path);
}

vtkSmartPointer<vtkImageData> readImage(const std::string& path)
{
  return holding<vtkImageData>(readXML(path), path, "an image");
}

void writeData(vtkDataObject* data, const std::string& path, std::ostream& out)
{
  const std::string ext = extension(path);
  if (ext == ".vtk") {
    // The legacy writer cannot take a stream: it writes to a string that is copied to `out`.
    vtkNew<vtkDataSetWriter> writer;
    writer->SetInputData(data);
    writer->SetFileTypeToBinary();
    writer->WriteToOutputStringOn();
    runWriter(writer.GetPointer(), path);
    out.write(writer->GetOutputString(), writer->GetOutputStringLength());
    return;
  }
  const char* expected = vtkUnstructuredGrid::SafeDownCast(data) ? ".vtu"
                         : vtkImageData::SafeDownCast(data)      ? ".vti"
                         : vtkPolyData::SafeDownCast(data)       ? ".vtp"
                                                                 : nullptr;
  if (!expected || ext != expected) {
    throw Failure("output '" + path + "' should have the extension " +
                  std::string(expected ? expected : "?") + " (VTK XML) or .vtk");
  }
  runWriter(newXMLWriter(data, out).GetPointer(), path);
}

void write(vtkDataObject* data, const std::string& path)
{
  if (extension(path) == ".mesh" && vtkUnstructuredGrid::SafeDownCast(data)) {
    // Medit holds only the geometry: refuse rather than silently drop what a subcommand computed
    // (MetricSqrt, ConnectionW, ...). Medit's own tet references are not data we would lose.
    auto* grid = vtkUnstructuredGrid::SafeDownCast(data);
    std::string dropped;
    for (vtkDataSetAttributes* attributes :
         {static_cast<vtkDataSetAttributes*>(grid->GetPointData()),
          static_cast<vtkDataSetAttributes*>(grid->GetCellData())}) {
      for (int a = 0; a < attributes->GetNumberOfArrays(); ++a) {
        const char* name = attributes->GetArrayName(a);
        if (!name || std::string(name) != "MeditReference") {
          dropped += std::string(dropped.empty() ? "" : ", ") + (name ? name : "(unnamed)");
        }
      }
    }
    if (!dropped.empty()) {
      throw Failure("'" + path + "': a Medit .mesh file cannot hold the arrays " + dropped +
                    "; write .vtu or .vtk instead");
    }
    try {
      const mf::TetMesh mesh = mfvtk::toTetMesh(grid);
      mf::MeditMesh medit;
      medit.vertices = mesh.points;
      medit.tetrahedra = mesh.tets;
      mf::writeMedit(path, medit); // atomic itself
    } catch (const mf::InputError& e) {
      throw Failure(e.what());
    }
    return;
  }
  try {
    mf::AtomicFile file(path);
    writeData(data, path, file.stream());
    file.commit();
  } catch (const mf::InputError& e) {
    throw Failure(e.what());
  }
}
} // namespace mfcli
