#ifndef mfcliSignals_h
#define mfcliSignals_h
// SIGINT, SIGTERM and SIGHUP end the tool without leaving a half-written file: the handler
// removes the temporaries of the files being written (mf::removeTemporaries) and then lets the
// signal end the process as usual (exit status 128 + signal). Inside a CommitSection the signal
// waits until the section ends, so that a group of renames (a run folder's commit) is never cut
// in half.
namespace mfcli {
/// Installs the handlers; main() calls it once.
void installSignalCleanup();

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
