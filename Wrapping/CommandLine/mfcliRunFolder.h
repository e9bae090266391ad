#ifndef mfcliRunFolder_h
#define mfcliRunFolder_h
// The output folder of `run`, written as one transaction so that it always holds one complete run:
//
// - .metricfields.lock: flock()ed while a run writes the folder (a second run is refused with the
//   pid of the first); the file itself stays, the lock goes with the process. Every other
//   command whose -o lies in a run folder takes the same lock (FolderLock::ofFolderOf), so that
//   a stage cannot replace one of the files while a run commits, nor two stages race.
// - Each output is written to a temporary in the folder (mf::AtomicFile) and fsynced; nothing
//   under a final name changes until commit().
// - commit() removes manifest.json, renames every new file over its final name, deletes the
//   outputs of an earlier run that this one did not write (coefficients.vti after
//   --no-intermediates) and writes manifest.json last: program version, command, parameters,
//   inputs and the size and BLAKE2b-256 of every file. SIGINT/SIGTERM wait until it is done.
//
// The two large images (coefficients.vti, frames.vti) are encoded and written on a worker thread
// while the next stage computes (writeInBackground); commit() waits for them first, and a failed
// background write fails the run like any other.
//
// An interrupted or failed run leaves the previous run (its files and manifest) as it was. Only a
// crash inside commit() itself (power loss, SIGKILL; a few milliseconds) can leave a mix, and
// then manifest.json is missing or its hashes do not match.
#include "mfAtomicFile.h"
#include "mfcliProvenance.h"

#include "vtkSmartPointer.h"

#include <future>
#include <list>
#include <memory>
#include <string>
#include <vector>

class vtkDataObject;
class vtkImageData;
class vtkXMLWriter;

namespace mfcli {
class Arguments;

/// An exclusive flock() on FOLDER/.metricfields.lock that holds the writer's pid (for the message
/// that refuses a second writer); released by the destructor.
class FolderLock
{
public:
  /// Creates the lock file if needed and locks it; Failure "the output folder 'F' is in use by
  /// pid N" if another process holds it.
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  /// The lock of the folder `path` lies in if that folder is a run folder (it has a lock file or
  /// a manifest), else null: other folders get no lock file.
  static std::unique_ptr<FolderLock> ofFolderOf(const std::string& path);
  /// Whether a run folder's lock is held by a process now, and that process's pid if so.
  static bool isHeld(const std::string& folder, std::string& pid);

private:
  int Descriptor = -1;
};

class RunFolder
{
public:
  /// Every file name a run may write (the manifest included); write() refuses any other, so that
  /// commit() removes each output an earlier run left and this one did not write.
  static const std::vector<std::string>& outputNames();
  static constexpr const char* kManifest = "manifest.json";
  static constexpr const char* kLock = ".metricfields.lock";

  /// Creates the folder if needed and locks it (Failure "in use by pid N" if another run holds
  /// it); removes temporaries that killed runs left behind.
  explicit RunFolder(const std::string& folder);
  /// Removes the temporaries of an uncommitted run, and the folder if this run created it and
  /// committed nothing.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  /// Writes `data` as `name` (one of outputNames()) to a temporary; it replaces `name` at commit.
  void write(vtkDataObject* data, const std::string& name);
  /// As write(), but only the setup runs on the caller's thread; encoding, writing, fsync and hash
  /// run on a worker thread. `image`'s arrays must stay unchanged until finish(): the writer gets
  /// an image of its own whose array objects alias their memory, so that its range caching and
  /// pipeline bookkeeping never touch an object the caller's filters use meanwhile, and its
  /// errors go to its own observers, not to the process-wide window mfcli::update collects from.
  void writeInBackground(vtkImageData* image, const std::string& name);
  /// Waits for the background writes; Failure with the first failed one's message.
  void finish();
  struct BackgroundTime
  {
    std::string name;
    double wall, cpu; ///< of the worker thread
  };
  /// The background writes that finish() has waited for.
  std::vector<BackgroundTime> backgroundTimes() const;
  /// Makes the written files the folder's content, manifest last (see above); finish() first.
  void commit(const std::string& command, const Arguments& args, const MeshStamp& mesh);

private:
  struct Pending
  {
    std::string name;
    std::unique_ptr<mf::AtomicFile> file;
    long long bytes = 0;
    std::string hash;
    // Background writes only: the caller's image (its memory), the writer and its errors, until
    // done has been waited for; then the worker's wall and CPU seconds.
    vtkSmartPointer<vtkDataObject> source;
    vtkSmartPointer<vtkXMLWriter> writer;
    std::vector<std::string> errors;
    std::future<void> done;
    double wall = -1, cpu = 0;
  };
  /// Failure (an internal error) unless `name` is one of outputNames() other than the manifest.
  static void checkName(const std::string& name);
  /// Failure if a background write has already failed (does not wait).
  void checkBackground();
  /// Waits for f's background write and releases its writer and source; rethrows its Failure.
  static void join(Pending& f);
  std::string Folder;
  std::unique_ptr<FolderLock> Lock;
  bool Created = false;
  bool Committed = false;
  std::list<Pending> Files; // a list: the workers hold references to their entries
};
} // namespace mfcli

#endif
