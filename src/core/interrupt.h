// SIGINT (Ctrl-C) and SIGTERM as a request to stop at the next safe point.
//
// While an InterruptHandlers object lives, the first SIGINT or SIGTERM only records the signal
// (async-signal-safe: one atomic store); long work checks it between trials and generations
// with ThrowIfInterrupted(), so every file stays whole and the last checkpoint intact. A second
// signal ends the process at once with the same exit code. Exit code: 128 + signal (130
// for SIGINT, 143 for SIGTERM), as a shell reports a process killed by it. A signal ignored
// when the process started (SIGINT in a script's background job, nohup) stays ignored.
#pragma once

#include <exception>
#include <string>
#include <utility>

namespace swarmsense {

// Installs the handlers for its lifetime (restores the previous ones after).
class InterruptHandlers {
 public:
  InterruptHandlers();
  ~InterruptHandlers();
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;
};

// Thrown at a safe point after SIGINT or SIGTERM; `message` is the one line to print (filled in
// by whoever knows how to resume, e.g. "interrupted by SIGINT; resume with `...`").
class Interrupted : public std::exception {
 public:
  explicit Interrupted(int signal) : signal_(signal) {}
  const char* what() const noexcept override { return message_.c_str(); }
  int signal() const { return signal_; }
  int ExitCode() const { return 128 + signal_; }
  void set_message(std::string message) { message_ = std::move(message); }

 private:
  int signal_;
  std::string message_ = "interrupted";
};

// The signal received (SIGINT or SIGTERM), or 0.
int PendingInterrupt();

// Throws Interrupted if a signal is pending.
void ThrowIfInterrupted();

// "SIGINT", "SIGTERM", or "signal N".
std::string SignalName(int signal);

}  // namespace swarmsense
