#include "mfcliSignals.h"

#include "mfAtomicFile.h"

#include <atomic>
#include <csignal>
#include <cstring>

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

namespace mfcli {
namespace {
// 0: running, 1: in a commit section, 2: a handler is ending the process. Signals may arrive in
// any thread (the worker threads do not block them), so the state is one atomic word that the
// handler and the commit section claim with compare-and-swap.
std::atomic<int> gState{0};
std::atomic<int> gPending{0};

// The new folder for the handler: fixed buffers, as it may not allocate.
char gNewFolder[4096];
char gNewFolderLock[4096];
std::atomic<bool> gHasNewFolder{false};

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

[[noreturn]] void endBySignal(int sig)
{
  mf::removeTemporaries();
  if (gHasNewFolder.load()) {
    ::unlink(gNewFolderLock);
    ::rmdir(gNewFolder); // only if empty
  }
  std::signal(sig, SIG_DFL);
  // Inside its handler the signal is blocked: unblock it so that raise() ends the process now.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, sig);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  std::raise(sig);
  _exit(128 + sig); // not reached: the default action of these signals ends the process
}

extern "C" void onSignal(int sig)
{
  int expected = 0;
  if (gState.compare_exchange_strong(expected, 2)) {
    endBySignal(sig);
  }
  if (expected == 1) {
    gPending.store(sig);
    return;
  }
  // Another thread's handler is ending the process.
  for (;;) {
    pause();
  }
}
} // namespace

void setNewFolder(const std::string& folder, const std::string& lockFile)
{
  if (folder.size() >= sizeof(gNewFolder) || lockFile.size() >= sizeof(gNewFolderLock)) {
    return; // a path that long keeps the folder after a signal, as before
  }
  gHasNewFolder.store(false);
  std::memcpy(gNewFolder, folder.c_str(), folder.size() + 1);
  std::memcpy(gNewFolderLock, lockFile.c_str(), lockFile.size() + 1);
  gHasNewFolder.store(true);
}

void clearNewFolder()
{
  gHasNewFolder.store(false);
}

void installSignalCleanup()
{
  for (int sig : kSignals) {
    struct sigaction action = {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(sig, &action, nullptr);
  }
}

CommitSection::CommitSection()
{
  int expected = 0;
  if (!gState.compare_exchange_strong(expected, 1)) {
    for (;;) {
      pause(); // a handler is already ending the process
    }
  }
}

CommitSection::~CommitSection()
{
  gState.store(0);
  const int sig = gPending.exchange(0);
  if (sig != 0) {
    int expected = 0;
    if (gState.compare_exchange_strong(expected, 2)) {
      endBySignal(sig);
    }
  }
}
} // namespace mfcli
