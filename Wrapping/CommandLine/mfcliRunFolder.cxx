#include "mfcliRunFolder.h"
#include "mfcli.h"
#include "mfcliSignals.h"

#include "mfError.h"
#include "mfHash.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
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
} // namespace

const std::vector<std::string>& RunFolder::outputNames()
{
  static const std::vector<std::string> names = {
    "mesh.vtu", "coefficients.vti", "frames.vti", "singularities.vtp", kManifest};
  return names;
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
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    throw Failure("cannot create the output folder '" + folder + "': " + ec.message());
  }
  this->Lock = std::make_unique<FolderLock>(folder);
  mf::removeStaleTemporaries(folder);
}

RunFolder::~RunFolder()
{
  this->Files.clear(); // removes the temporaries of an uncommitted run
  if (this->Created && !this->Committed) {
    ::unlink((this->Folder + "/" + kLock).c_str());
    ::rmdir(this->Folder.c_str()); // only if empty: nothing else of value is removed
  }
}

void RunFolder::write(vtkDataObject* data, const std::string& name)
{
  const std::string path = this->Folder + "/" + name;
  try {
    auto file = std::make_unique<mf::AtomicFile>(path);
    writeData(data, path, file->stream());
    file->sync();
    const long long bytes = sizeOf(file->temporaryPath());
    std::string hash = mf::hashFile(file->temporaryPath());
    this->Files.push_back({name, std::move(file), bytes, std::move(hash)});
  } catch (const mf::InputError& e) {
    throw Failure(e.what());
  }
}

void RunFolder::commit(const std::string& command, const Arguments& args, const MeshStamp& mesh)
{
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
  } catch (const mf::InputError& e) {
    throw Failure(std::string(e.what()) + " (the folder '" + this->Folder +
                  "' has no valid manifest.json now)");
  }
}
} // namespace mfcli
