#include "mfAtomicFile.h"

#include "mfError.h"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <mutex>
#include <streambuf>
#include <utility>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mf {
namespace {
// The temporaries a signal handler must remove, in fixed storage because a handler may neither
// allocate nor lock. A slot is 0 (free), 1 (being filled) or 2 (holds a live temporary). More
// live files than slots is harmless: the extra ones are only cleaned as stale temporaries later.
constexpr int kSlots = 32;
struct Slot
{
  std::atomic<int> state{0};
  char path[PATH_MAX];
};
Slot gSlots[kSlots];

int registerTemporary(const std::string& path)
{
  if (path.size() >= PATH_MAX) {
    return -1;
  }
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (gSlots[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(gSlots[i].path, path.c_str(), path.size() + 1);
      gSlots[i].state.store(2);
      return i;
    }
  }
  return -1;
}

void unregisterTemporary(int slot)
{
  if (slot >= 0) {
    gSlots[slot].state.store(0);
  }
}

struct Protected
{
  dev_t device;
  ino_t inode;
  std::string path;
};
std::mutex gProtectedMutex;
std::vector<Protected> gProtected;

std::string folderOf(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

std::string nameOf(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

const char kMarker[] = ".mftmp-";

// Writes the whole buffer, retrying on EINTR and short writes; returns 0 or the errno.
int writeAll(int fd, const char* data, std::size_t size)
{
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      return errno;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}
} // namespace

// A buffered streambuf on a file descriptor that never reports failure (see stream()).
class AtomicFile::Buffer : public std::streambuf
{
public:
  explicit Buffer(int fd) : Descriptor(fd), Data(1 << 18)
  {
    this->setp(this->Data.data(), this->Data.data() + this->Data.size());
  }
  int error() const { return this->Error; }
  int flushAll()
  {
    this->drain();
    return this->Error;
  }

protected:
  int_type overflow(int_type c) override
  {
    this->drain();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *this->pptr() = traits_type::to_char_type(c);
      this->pbump(1);
    }
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override
  {
    if (n >= static_cast<std::streamsize>(this->Data.size())) {
      this->drain();
      this->put(s, static_cast<std::size_t>(n));
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }
  int sync() override
  {
    this->drain();
    return 0;
  }
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override
  {
    if (off == 0 && dir == std::ios_base::cur) {
      return pos_type(this->Position + (this->pptr() - this->pbase()));
    }
    this->drain();
    const int whence = dir == std::ios_base::beg   ? SEEK_SET
                       : dir == std::ios_base::cur ? SEEK_CUR
                                                   : SEEK_END;
    const off_t at = ::lseek(this->Descriptor, static_cast<off_t>(off), whence);
    if (at < 0) {
      this->record(errno);
      return pos_type(off_type(-1));
    }
    this->Position = static_cast<long long>(at);
    return pos_type(static_cast<off_type>(at));
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode which) override
  {
    return this->seekoff(off_type(pos), std::ios_base::beg, which);
  }

private:
  void drain()
  {
    const std::size_t n = static_cast<std::size_t>(this->pptr() - this->pbase());
    this->put(this->pbase(), n);
    this->setp(this->Data.data(), this->Data.data() + this->Data.size());
  }
  void put(const char* data, std::size_t n)
  {
    if (this->Error == 0) {
      this->record(writeAll(this->Descriptor, data, n));
    }
    this->Position += static_cast<long long>(n);
  }
  void record(int error)
  {
    if (this->Error == 0) {
      this->Error = error;
    }
  }

  int Descriptor;
  std::vector<char> Data;
  long long Position = 0;
  int Error = 0;
};

AtomicFile::AtomicFile(const std::string& path) : Path(path)
{
  checkNotProtected(path);
  const std::string prefix =
    folderOf(path) + "/." + nameOf(path) + kMarker + std::to_string(::getpid()) + "-";
  // The pid makes the name unique among live processes; the counter steps over a stale file of
  // an earlier process that had the same pid.
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100 && this->Descriptor < 0; ++attempt) {
    this->Temporary = prefix + std::to_string(counter++);
    this->Slot = registerTemporary(this->Temporary);
    this->Descriptor =
      ::open(this->Temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (this->Descriptor < 0) {
      const int error = errno;
      unregisterTemporary(this->Slot);
      this->Slot = -1;
      if (error != EEXIST) {
        throw InputError("cannot write '" + path + "': " + std::strerror(error));
      }
    }
  }
  if (this->Descriptor < 0) {
    throw InputError("cannot write '" + path + "': no free temporary name beside it");
  }
  // A replaced file keeps its permissions.
  struct stat old;
  if (::stat(path.c_str(), &old) == 0 && S_ISREG(old.st_mode)) {
    (void)::fchmod(this->Descriptor, old.st_mode & 07777);
  }
}

AtomicFile::~AtomicFile()
{
  if (this->File) {
    std::fclose(this->File);
  } else if (this->Descriptor >= 0) {
    ::close(this->Descriptor);
  }
  if (!this->Committed) {
    ::unlink(this->Temporary.c_str());
  }
  unregisterTemporary(this->Slot);
}

std::FILE* AtomicFile::file()
{
  if (!this->File) {
    this->File = ::fdopen(this->Descriptor, "w");
    if (!this->File) {
      this->fail("cannot open the temporary", errno);
    }
  }
  return this->File;
}

std::ostream& AtomicFile::stream()
{
  if (!this->Stream) {
    this->StreamBuffer = std::make_unique<Buffer>(this->Descriptor);
    this->Stream = std::make_unique<std::ostream>(this->StreamBuffer.get());
  }
  return *this->Stream;
}

void AtomicFile::fail(const std::string& what, int error)
{
  if (this->File) {
    std::fclose(this->File);
    this->File = nullptr;
  } else if (this->Descriptor >= 0) {
    ::close(this->Descriptor);
  }
  this->Descriptor = -1;
  ::unlink(this->Temporary.c_str());
  unregisterTemporary(this->Slot);
  this->Slot = -1;
  this->Failed = true; // commit() must not retry
  throw InputError("cannot write '" + this->Path + "': " + what +
                   (error ? std::string(": ") + std::strerror(error) : std::string()));
}

void AtomicFile::sync()
{
  if (this->Failed) {
    throw InputError("cannot write '" + this->Path + "': an earlier write failed");
  }
  if (this->Synced) {
    return;
  }
  int error = 0;
  if (this->StreamBuffer) {
    error = this->StreamBuffer->flushAll();
  }
  if (this->File) {
    if (std::fflush(this->File) != 0 || std::ferror(this->File)) {
      error = error ? error : (errno ? errno : EIO);
    }
  }
  if (error) {
    this->fail("write failed", error);
  }
  if (::fsync(this->Descriptor) != 0) {
    this->fail("fsync failed", errno);
  }
  const int closed = this->File ? std::fclose(this->File) : ::close(this->Descriptor);
  const int closeError = errno;
  this->File = nullptr;
  this->Descriptor = -1;
  this->Synced = true;
  if (closed != 0) {
    this->fail("close failed", closeError);
  }
}

void AtomicFile::commit(bool syncFolder)
{
  this->sync();
  if (this->Committed) {
    return;
  }
  try {
    checkNotProtected(this->Path);
  } catch (const InputError&) {
    ::unlink(this->Temporary.c_str());
    throw;
  }
  if (::rename(this->Temporary.c_str(), this->Path.c_str()) != 0) {
    const int error = errno;
    ::unlink(this->Temporary.c_str());
    throw InputError("cannot write '" + this->Path + "': rename failed: " + std::strerror(error));
  }
  this->Committed = true;
  unregisterTemporary(this->Slot);
  this->Slot = -1;
  if (syncFolder) {
    mf::syncFolder(folderOf(this->Path));
  }
}

void protectInput(const std::string& path)
{
  // The descriptor stays open for the life of the process: it keeps the inode from being reused
  // by a new file (which would then be refused) if the input is deleted meanwhile.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat s;
  if (fd < 0 || ::fstat(fd, &s) != 0) {
    if (fd >= 0) {
      ::close(fd);
    }
    return;
  }
  std::lock_guard<std::mutex> lock(gProtectedMutex);
  for (const Protected& p : gProtected) {
    if (p.device == s.st_dev && p.inode == s.st_ino) {
      ::close(fd);
      return;
    }
  }
  gProtected.push_back({s.st_dev, s.st_ino, path});
}

void checkNotProtected(const std::string& path)
{
  struct stat s;
  if (::stat(path.c_str(), &s) != 0) {
    return;
  }
  std::lock_guard<std::mutex> lock(gProtectedMutex);
  for (const Protected& p : gProtected) {
    if (p.device == s.st_dev && p.inode == s.st_ino) {
      throw InputError("refusing to write '" + path + "': it is the input '" + p.path +
                       "' of this command (choose another output name)");
    }
  }
}

void removeTemporaries() noexcept
{
  for (Slot& slot : gSlots) {
    if (slot.state.load() == 2) {
      ::unlink(slot.path);
    }
  }
}

bool isTemporaryName(const std::string& name)
{
  const auto marker = name.rfind(kMarker);
  if (name.empty() || name[0] != '.' || marker == std::string::npos || marker < 2) {
    return false;
  }
  const std::string tail = name.substr(marker + sizeof(kMarker) - 1);
  const auto dash = tail.find('-');
  auto digits = [](const std::string& s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  };
  return dash != std::string::npos && digits(tail.substr(0, dash)) && digits(tail.substr(dash + 1));
}

int removeStaleTemporaries(const std::string& folder)
{
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) {
    return 0;
  }
  int removed = 0;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (!isTemporaryName(name)) {
      continue;
    }
    const std::string tail = name.substr(name.rfind(kMarker) + sizeof(kMarker) - 1);
    const long pid = std::strtol(tail.c_str(), nullptr, 10);
    const bool alive = pid == static_cast<long>(::getpid()) ||
                       ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
    if (!alive && ::unlink((folder + "/" + name).c_str()) == 0) {
      ++removed;
    }
  }
  ::closedir(dir);
  return removed;
}

void syncFolder(const std::string& folder) noexcept
{
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
}
} // namespace mf
