#include "renderers/partial_files.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "src/core/interrupt.h"

namespace swarmsense {

namespace {

// Fixed storage the signal handler can read without allocating or locking.
constexpr int kSlots = 16;
constexpr size_t kMaxPath = 4096;
struct Slot {
  std::atomic<bool> used{false};
  char path[kMaxPath] = {};
};
Slot g_slots[kSlots];

// Signals that end a process by default, and what they did before swarmsense's handler.
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};
constexpr int kSignalCount = sizeof(kSignals) / sizeof(kSignals[0]);
struct sigaction g_previous[kSignalCount];
bool g_installed[kSignalCount] = {};

std::mutex g_mutex;  // registration, not the handler
int g_registered = 0;

int IndexOf(int signal) {
  for (int i = 0; i < kSignalCount; ++i)
    if (kSignals[i] == signal) return i;
  return -1;
}

// Calls the handler that was installed before ours, as it asked to be called.
void CallPrevious(const struct sigaction& previous, int signal, siginfo_t* info, void* context) {
  if (previous.sa_flags & SA_SIGINFO)
    previous.sa_sigaction(signal, info, context);
  else
    previous.sa_handler(signal);
}

extern "C" void OnFatalSignal(int signal, siginfo_t* info, void* context) {
  const int index = IndexOf(signal);
  const struct sigaction& previous = g_previous[index];
  // default action: the process ends here; remove the files, then die of the same signal
  if (previous.sa_handler == SIG_DFL && !(previous.sa_flags & SA_SIGINFO)) {
    RemoveRegisteredPartialFiles();
    ::signal(signal, SIG_DFL);
    ::raise(signal);
    return;
  }
  // swarmsense's InterruptHandlers: a second signal exits at once, a first one only records
  if (PendingInterrupt() != 0) RemoveRegisteredPartialFiles();
  CallPrevious(previous, signal, info, context);
}

// Installs OnFatalSignal for every signal not ignored (with g_mutex held).
void InstallHandlers() {
  struct sigaction action = {};
  action.sa_sigaction = OnFatalSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_SIGINFO | SA_RESTART;
  for (int i = 0; i < kSignalCount; ++i) {
    sigaction(kSignals[i], nullptr, &g_previous[i]);
    g_installed[i] = g_previous[i].sa_handler != SIG_IGN || (g_previous[i].sa_flags & SA_SIGINFO);
    if (g_installed[i]) sigaction(kSignals[i], &action, nullptr);
  }
}

// Puts the previous handlers back where ours is still the one installed (with g_mutex held).
void RestoreHandlers() {
  for (int i = 0; i < kSignalCount; ++i) {
    if (!g_installed[i]) continue;
    struct sigaction current = {};
    sigaction(kSignals[i], nullptr, &current);
    if ((current.sa_flags & SA_SIGINFO) && current.sa_sigaction == OnFatalSignal)
      sigaction(kSignals[i], &g_previous[i], nullptr);
    g_installed[i] = false;
  }
}

}  // namespace

int RegisterPartialFile(const std::string& path) {
  if (path.size() >= kMaxPath) return -1;
  std::lock_guard<std::mutex> lock(g_mutex);
  // exit() (a MuJoCo error ends the process that way) removes them too
  static const bool at_exit = std::atexit(RemoveRegisteredPartialFiles) == 0;
  (void)at_exit;
  for (int i = 0; i < kSlots; ++i) {
    if (g_slots[i].used.load()) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].used.store(true);
    if (g_registered++ == 0) InstallHandlers();
    return i;
  }
  return -1;
}

void UnregisterPartialFile(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_slots[slot].used.exchange(false)) return;
  if (--g_registered == 0) RestoreHandlers();
}

void RemoveRegisteredPartialFiles() {
  // unlink() is async-signal-safe; the paths are fixed storage
  for (Slot& slot : g_slots)
    if (slot.used.load()) ::unlink(slot.path);
}

std::string PartialFileName(const std::string& path) {
  return path + ".part-" + std::to_string(::getpid());
}

}  // namespace swarmsense
