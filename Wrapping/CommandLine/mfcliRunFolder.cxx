#include "mfcliRunFolder.h"
#include "mfcli.h"
#include "mfcliSignals.h"
#include "mfcliXMLWriter.h"

#include "mfError.h"
#include "mfHash.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mfcli {
namespace {
std::string quoted(const std::string& s)
{
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string list(const std::vector<std::string>& items)
{
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += (i ? ", " : "") + quoted(items[i]);
  }
  return out + "]";
}

long long sizeOf(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0 ? static_cast<long long>(s.st_size) : -1;
}

std::string fileEntry(const std::string& key,
                      const std::string& name,
                      long long bytes,
                      const std::string& hash)
{
  return "{\"" + key + "\": " + quoted(name) + ", \"bytes\": " + std::to_string(bytes) +
         ", \"blake2b-256\": " + quoted(hash) + "}";
}

// The pid the lock holder wrote into the lock file ("?" if unreadable).
std::string holderOf(int fd)
{
  char buffer[32] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  std::string pid = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : "";
  pid.erase(std::remove_if(pid.begin(), pid.end(), [](char c) { return c < '0' || c > '9'; }),
            pid.end());
  return pid.empty() ? "?" : pid;
}

// An image with `image`'s structure and (copied) field data whose point and cell arrays are new
// array objects on the same memory: a writer on another thread caches ranges in, and updates
// the pipeline information of, these objects only.
vtkSmartPointer<vtkImageData> aliasOf(vtkImageData* image)
{
  auto alias = vtkSmartPointer<vtkImageData>::New();
  alias->CopyStructure(image);
  alias->GetFieldData()->DeepCopy(image->GetFieldData());
  const std::pair<vtkDataSetAttributes*, vtkDataSetAttributes*> parts[] = {
    {image->GetPointData(), alias->GetPointData()}, {image->GetCellData(), alias->GetCellData()}};
  for (const auto& [from, to] : parts) {
    for (int i = 0; i < from->GetNumberOfArrays(); ++i) {
      vtkAbstractArray* a = from->GetAbstractArray(i);
      vtkSmartPointer<vtkAbstractArray> b = vtk::TakeSmartPointer(a->NewInstance());
      auto* values = vtkDataArray::SafeDownCast(a);
      if (values && values->HasStandardMemoryLayout()) {
        b->SetNumberOfComponents(a->GetNumberOfComponents());
        b->SetName(a->GetName());
        b->CopyComponentNames(a);
        b->SetVoidArray(a->GetVoidPointer(0), a->GetNumberOfValues(), /*save: not ours*/ 1);
      } else {
        b->DeepCopy(a); // string arrays and the like: small
      }
      if (a->HasInformation()) {
        b->CopyInformation(a->GetInformation(), /*deep*/ 1);
      }
      to->AddArray(b);
    }
    for (int t = 0; t < vtkDataSetAttributes::NUM_ATTRIBUTES; ++t) {
      if (vtkAbstractArray* active = from->GetAbstractAttribute(t)) {
        to->SetActiveAttribute(active->GetName(), t);
      }
    }
  }
  return alias;
}

// Collects a background writer's error texts (ErrorEvent) and drops its warnings: an object
// with such observers reports to them instead of the process-wide output window.
void collectError(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  if (event == vtkCommand::ErrorEvent && callData) {
    static_cast<std::vector<std::string>*>(clientData)
      ->push_back(vtkMessageText(static_cast<const char*>(callData)));
  }
}

double threadCpuSeconds()
{
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
} // namespace

const std::vector<std::string>& RunFolder::outputNames()
{
  static const std::vector<std::string> names = {"mesh.vtu",
                                                 "coefficients.vti",
                                                 "frames.vti",
                                                 "features.vtp",
                                                 "singularities.vtp",
                                                 "leaves.vtu", // run --adaptive
                                                 kManifest};
  return names;
}

void RunFolder::checkName(const std::string& name)
{
  const std::vector<std::string>& names = outputNames();
  // A name outside the list would never be removed by a later run that does not write it.
  if (name == kManifest || std::find(names.begin(), names.end(), name) == names.end()) {
    throw Failure("internal error: '" + name + "' is not one of a run folder's output names");
  }
}

FolderLock::FolderLock(const std::string& folder)
{
  const std::string lock = folder + "/" + RunFolder::kLock;
  this->Descriptor = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (this->Descriptor < 0) {
    throw Failure("cannot lock the output folder '" + folder + "': " + std::strerror(errno));
  }
  if (::flock(this->Descriptor, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = holderOf(this->Descriptor);
    ::close(this->Descriptor);
    if (error == EWOULDBLOCK) {
      throw Failure("the output folder '" + folder + "' is in use by pid " + holder +
                    " (another metricfields command is writing it); wait for it or choose "
                    "another -o");
    }
    throw Failure("cannot lock the output folder '" + folder + "': " + std::strerror(error));
  }
  const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
  if (::ftruncate(this->Descriptor, 0) != 0 ||
      ::pwrite(this->Descriptor, pid.data(), pid.size(), 0) < 0) {
    // Only the message of a refused second writer would lack the pid; the lock itself holds.
  }
}

FolderLock::~FolderLock()
{
  ::close(this->Descriptor);
}

std::unique_ptr<FolderLock> FolderLock::ofFolderOf(const std::string& path)
{
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  std::error_code ec;
  if (!std::filesystem::exists(folder + "/" + RunFolder::kLock, ec) &&
      !std::filesystem::exists(folder + "/" + RunFolder::kManifest, ec)) {
    return nullptr;
  }
  return std::make_unique<FolderLock>(folder);
}

bool FolderLock::isHeld(const std::string& folder, std::string& pid)
{
  const std::string lock = folder + "/" + RunFolder::kLock;
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    return false;
  }
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  pid = held ? holderOf(fd) : "";
  ::close(fd); // releases the shared lock if it was taken
  return held;
}

RunFolder::RunFolder(const std::string& folder) : Folder(folder)
{
  std::error_code ec;
  this->Created = !std::filesystem::exists(folder, ec);
  // Registered for the signal handler before the folder exists: a signal between its creation
  // and the lock's would leave the folder behind with only the lock file in it.
  if (this->Created) {
    setNewFolder(folder, folder + "/" + kLock);
  }
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    clearNewFolder();
    throw Failure("cannot create the output folder '" + folder + "': " + ec.message());
  }
  try {
    this->Lock = std::make_unique<FolderLock>(folder);
  } catch (...) {
    clearNewFolder();
    throw;
  }
  mf::removeStaleTemporaries(folder);
}

RunFolder::~RunFolder()
{
  for (Pending& f : this->Files) {
    if (f.done.valid()) {
      f.done.wait(); // a failed run: its error, if any, is not the one being reported
    }
  }
  this->Files.clear(); // removes the temporaries of an uncommitted run
  clearNewFolder();
  if (this->Created && !this->Committed) {
    ::unlink((this->Folder + "/" + kLock).c_str());
    ::rmdir(this->Folder.c_str()); // only if empty: nothing else of value is removed
  }
}

void RunFolder::write(vtkDataObject* data, const std::string& name)
{
  checkName(name);
  this->checkBackground();
  const std::string path = this->Folder + "/" + name;
  try {
    auto file = std::make_unique<mf::AtomicFile>(path);
    writeData(data, path, file->stream());
    file->sync();
    Pending& f = this->Files.emplace_back();
    f.name = name;
    f.bytes = sizeOf(file->temporaryPath());
    f.hash = mf::hashFile(file->temporaryPath());
    f.file = std::move(file);
  } catch (const mf::InputError& e) {
    throw Failure(e.what());
  }
}

void RunFolder::writeInBackground(vtkImageData* image, const std::string& name)
{
  checkName(name);
  this->checkBackground();
  const std::string path = this->Folder + "/" + name;
  auto file = std::unique_ptr<mf::AtomicFile>();
  try {
    file = std::make_unique<mf::AtomicFile>(path);
  } catch (const mf::InputError& e) {
    throw Failure(e.what());
  }
  Pending& f = this->Files.emplace_back();
  f.name = name;
  f.file = std::move(file);
  f.source = image;
  f.writer = newXMLWriter(aliasOf(image), f.file->stream());
  vtkNew<vtkCallbackCommand> collect;
  collect->SetCallback(collectError);
  collect->SetClientData(&f.errors);
  for (vtkObject* o : {static_cast<vtkObject*>(f.writer.Get()),
                       static_cast<vtkObject*>(f.writer->GetExecutive())}) {
    o->AddObserver(vtkCommand::ErrorEvent, collect);
    o->AddObserver(vtkCommand::WarningEvent, collect);
  }
  // Only the writer's own objects are touched on the worker; they are released on this thread.
  f.done = std::async(std::launch::async, [&f, path] {
    const auto start = std::chrono::steady_clock::now();
    const double cpu = threadCpuSeconds();
    const int ok = f.writer->Write();
    if (!ok || !f.errors.empty()) {
      throw writeFailure(path, f.errors);
    }
    try {
      f.file->sync();
      f.bytes = sizeOf(f.file->temporaryPath());
      f.hash = mf::hashFile(f.file->temporaryPath());
    } catch (const mf::InputError& e) {
      throw Failure(e.what());
    }
    f.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    f.cpu = threadCpuSeconds() - cpu;
  });
}

void RunFolder::join(Pending& f)
{
  f.done.get(); // waits; rethrows the worker's Failure
  f.writer = nullptr;
  f.source = nullptr;
}

void RunFolder::checkBackground()
{
  for (Pending& f : this->Files) {
    if (f.done.valid() && f.done.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      this->join(f);
    }
  }
}

void RunFolder::finish()
{
  for (Pending& f : this->Files) {
    if (f.done.valid()) {
      this->join(f);
    }
  }
}

std::vector<RunFolder::BackgroundTime> RunFolder::backgroundTimes() const
{
  std::vector<BackgroundTime> times;
  for (const Pending& f : this->Files) {
    if (f.wall >= 0) {
      times.push_back({f.name, f.wall, f.cpu});
    }
  }
  return times;
}

void RunFolder::commit(const std::string& command, const Arguments& args, const MeshStamp& mesh)
{
  this->finish();
  std::vector<std::string> words = {command};
  words.insert(words.end(), args.positional.begin(), args.positional.end());
  std::string parameters;
  for (const auto& [name, values] : args.values) {
    words.push_back(name);
    words.insert(words.end(), values.begin(), values.end());
    parameters +=
      std::string(parameters.empty() ? "" : ",\n    ") + quoted(name) + ": " + list(values);
  }
  std::string inputs;
  for (const std::string& input : args.positional) {
    try {
      inputs += std::string(inputs.empty() ? "" : ",\n    ") +
                fileEntry("path", input, sizeOf(input), mf::hashFile(input));
    } catch (const mf::InputError& e) {
      throw Failure(e.what());
    }
  }
  std::string files;
  for (const Pending& f : this->Files) {
    files +=
      std::string(files.empty() ? "" : ",\n    ") + fileEntry("name", f.name, f.bytes, f.hash);
  }
  std::ostringstream manifest;
  manifest << "{\n  \"format\": \"metricfields run folder 1\",\n"
           << "  \"program\": " << quoted(std::string("metricfields ") + METRICFIELDS_VERSION)
           << ",\n  \"command\": " << list(words) << ",\n  \"parameters\": {\n    " << parameters
           << "\n  },\n  \"inputs\": [" << (inputs.empty() ? "" : "\n    " + inputs + "\n  ")
           << "],\n  \"mesh\": {\"geometry\": " << quoted(mesh.geometry)
           << ", \"metric\": " << quoted(mesh.metric) << "},\n  \"files\": [\n    " << files
           << "\n  ]\n}\n";
  const std::string text = manifest.str();

  // The manifest's own temporary is written and fsynced before the section, so that the section
  // itself only renames and unlinks.
  mf::AtomicFile manifestFile(this->Folder + "/" + kManifest);
  manifestFile.stream() << text;
  try {
    manifestFile.sync();
  } catch (const mf::InputError& e) {
    throw Failure(e.what());
  }
  try {
    CommitSection section;
    ::unlink((this->Folder + "/" + kManifest).c_str());
    for (Pending& f : this->Files) {
      f.file->commit(false);
    }
    for (const std::string& name : outputNames()) {
      const bool written = std::any_of(
        this->Files.begin(), this->Files.end(), [&](const Pending& f) { return f.name == name; });
      if (!written && name != kManifest) {
        ::unlink((this->Folder + "/" + name).c_str()); // an earlier run's, not this one's
      }
    }
    manifestFile.commit(); // and fsyncs the folder: every rename above is durable now
    this->Committed = true;
    clearNewFolder(); // inside the section: no signal between the commit and this
  } catch (const mf::InputError& e) {
    throw Failure(std::string(e.what()) + " (the folder '" + this->Folder +
                  "' has no valid manifest.json now)");
  }
}
} // namespace mfcli
