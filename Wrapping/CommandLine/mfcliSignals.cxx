#include "mfcliSignals.h"

#include "mfAtomicFile.h"

#include <atomic>
#include <csignal>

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

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

[[noreturn]] void endBySignal(int sig)
{
  mf::removeTemporaries();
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
