#ifndef mfAtomicFile_h
#define mfAtomicFile_h
// Output files that appear under their final name complete or not at all. An AtomicFile writes a
// temporary file in the destination's folder (".NAME.mftmp-PID-N"), and commit() flushes it,
// fsyncs it and renames it over NAME: a full disk, an error or a signal during the write leaves
// the old NAME untouched. The temporary is removed on failure, by the destructor if commit() was
// never reached, and by removeTemporaries() from a signal handler; one left by a process that was
// killed outright is recognisable by its name and removed by removeStaleTemporaries().
//
// Every AtomicFile also refuses to replace a file registered with protectInput (compared by
// device and inode, so a symbolic or hard link to an input is refused too): a command never
// overwrites what it reads.
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>

namespace mf {
class AtomicFile
{
public:
  /// Creates the temporary beside `path`. Throws mf::InputError if `path` is a protected input
  /// or the temporary cannot be created (missing folder, no permission).
  explicit AtomicFile(const std::string& path);
  /// Removes the temporary unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return this->Path; }
  /// The temporary, for a writer that opens files by name itself (commit() then fsyncs it).
  const std::string& temporaryPath() const { return this->Temporary; }

  /// stdio on the temporary (use either file() or stream(), not both).
  std::FILE* file();
  /// A stream on the temporary that never enters a failed state: a write error (ENOSPC, EFBIG,
  /// EIO) is recorded, later output is dropped, and sync() reports it. Writers that mishandle a
  /// failing stream (ParaView 5.11's XML unstructured-grid writer frees memory twice when it sees
  /// a full disk) therefore always run to the end.
  std::ostream& stream();

  /// Flushes, fsyncs and closes the temporary. Throws mf::InputError naming the final path and
  /// the system's reason (the temporary is removed then).
  void sync();
  /// sync() unless done, then renames the temporary over the final path and (unless
  /// `syncFolder` is false: a caller committing several files fsyncs the folder once) fsyncs the
  /// folder. Throws mf::InputError on failure (the temporary is removed, the old file stays).
  void commit(bool syncFolder = true);

private:
  void fail(const std::string& what, int error);

  std::string Path;
  std::string Temporary;
  int Descriptor = -1;
  std::FILE* File = nullptr;
  class Buffer;
  std::unique_ptr<Buffer> StreamBuffer;
  std::unique_ptr<std::ostream> Stream;
  int Slot = -1;
  bool Synced = false;
  bool Failed = false;
  bool Committed = false;
};

/// Registers an input file: no AtomicFile of this process may replace it. Ignored if the file
/// cannot be opened. It stays open (one descriptor per distinct input) so that its inode cannot be
/// reused by another file while the process runs.
void protectInput(const std::string& path);
/// Throws mf::InputError if `path` is (by device and inode) a file registered with protectInput.
void checkNotProtected(const std::string& path);

/// Removes the temporaries of all live AtomicFiles. Async-signal-safe: for SIGINT/SIGTERM handlers.
void removeTemporaries() noexcept;
/// True for a name (no folder) of the form AtomicFile gives its temporaries.
bool isTemporaryName(const std::string& name);
/// Removes from `folder` the temporaries of processes that no longer run (killed by SIGKILL or a
/// power loss before they could clean up). Returns how many were removed.
int removeStaleTemporaries(const std::string& folder);
/// fsyncs a folder so that renames in it survive a crash; errors are ignored (not every file
/// system supports it).
void syncFolder(const std::string& folder) noexcept;
} // namespace mf

#endif
