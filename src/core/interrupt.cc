#include "src/core/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace swarmsense {

namespace {

// The one piece of process-wide state a signal handler needs: the signal received.
std::atomic<int> g_pending_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free atomic");

struct sigaction g_previous_int, g_previous_term;

// First signal: remember it. Second: leave now, with the exit code a shell expects.
extern "C" void OnInterrupt(int signal) {
  int none = 0;
  if (!g_pending_signal.compare_exchange_strong(none, signal)) ::_exit(128 + signal);
}

// Handles `signal` unless it was ignored when the process started (as a shell's background
// job ignores SIGINT): then it stays ignored.
void Handle(int signal, struct sigaction* previous) {
  sigaction(signal, nullptr, previous);
  if (previous->sa_handler == SIG_IGN) return;
  struct sigaction action = {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and writes in progress go on; the flag is polled
  sigaction(signal, &action, nullptr);
}

}  // namespace

InterruptHandlers::InterruptHandlers() {
  g_pending_signal.store(0);
  Handle(SIGINT, &g_previous_int);
  Handle(SIGTERM, &g_previous_term);
}

InterruptHandlers::~InterruptHandlers() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
  g_pending_signal.store(0);  // what it recorded was for the work it guarded
}

int PendingInterrupt() { return g_pending_signal.load(); }

void ThrowIfInterrupted() {
  if (const int signal = PendingInterrupt()) throw Interrupted(signal);
}

std::string SignalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace swarmsense
