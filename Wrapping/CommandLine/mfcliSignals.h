#ifndef mfcliSignals_h
#define mfcliSignals_h
// SIGINT, SIGTERM and SIGHUP end the tool without leaving a half-written file: the handler
// removes the temporaries of the files being written (mf::removeTemporaries) and then lets the
// signal end the process as usual (exit status 128 + signal). Inside a CommitSection the signal
// waits until the section ends, so that a group of renames (a run folder's commit) is never cut
// in half.
#include <string>

namespace mfcli {
/// Installs the handlers; main() calls it once.
void installSignalCleanup();
/// A run folder this process created and has not committed yet: a signal then also removes its
/// lock file and the folder itself if it is empty, as a failed run does, rather than leave an
/// empty folder behind. One at a time; clearNewFolder() once the run is committed.
void setNewFolder(const std::string& folder, const std::string& lockFile);
void clearNewFolder();

/// Holds SIGINT/SIGTERM/SIGHUP back while it lives, in whichever thread they arrive; one that
/// came meanwhile is acted on by the destructor.
class CommitSection
{
public:
  CommitSection();
  ~CommitSection();
  CommitSection(const CommitSection&) = delete;
  CommitSection& operator=(const CommitSection&) = delete;
};
} // namespace mfcli

#endif
