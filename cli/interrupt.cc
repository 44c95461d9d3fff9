#include "cli/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace quadtune::cli {
namespace {

volatile std::sig_atomic_t g_signal = 0;
// 1 once a command that stops at its next batch boundary has installed the
// handlers; before that (and in commands that never poll, such as simulate,
// evaluate and bench) the first signal exits at once.
volatile std::sig_atomic_t g_graceful = 0;
std::atomic<const char*> g_remove_on_exit{nullptr};
static_assert(std::atomic<const char*>::is_always_lock_free, "read in a signal handler");

extern "C" void HandleSignal(int sig) {
  // A second signal, or a command that cannot stop at a boundary: leave
  // now, without the folder's lock (unlink is async-signal-safe).
  if (g_signal != 0 || g_graceful == 0) {
    if (const char* path = g_remove_on_exit.load()) ::unlink(path);
    _exit(128 + sig);
  }
  g_signal = sig;
  static const char kMessage[] =
      "\nquadtune: stopping at the next batch boundary (signal again to exit at once)\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
}

void InstallHandler() {
  struct sigaction sa {};
  sa.sa_handler = HandleSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace

void ExitAtOnceOnInterrupt() { InstallHandler(); }

void InstallInterruptHandlers() {
  g_graceful = 1;
  InstallHandler();
}

bool InterruptRequested() { return g_signal != 0; }
int InterruptExitCode() { return g_signal == 0 ? 0 : 128 + g_signal; }
void ResetInterrupt() { g_signal = 0; }
void RemoveOnImmediateExit(const char* path) { g_remove_on_exit.store(path); }

}  // namespace quadtune::cli
