#include "src/cli/slurm_submit.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "src/core/input_error.h"
#include "src/core/quoted_value.h"

namespace swarmsense {

namespace {

// Everything a file descriptor gives until its end.
std::string ReadAll(int fd) {
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof(buffer))) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    text.append(buffer, n);
  }
  return text;
}

// The first line of `text` that is not empty, without its line break.
std::string FirstLine(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) return line;
  return "";
}

// What a program printed, and whether it exited with 0.
struct ProgramOutput {
  bool ok = false;
  std::string out, err;
};

// Runs `words` (words[0] a path) with its output and errors on two pipes.
ProgramOutput RunProgram(std::vector<std::string> words) {
  int out[2], err[2];
  if (::pipe(out) != 0 || ::pipe(err) != 0)
    throw std::runtime_error("cannot run " + words[0] + ": " + std::strerror(errno));
  std::cout.flush();
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(out[1], 1);
    ::dup2(err[1], 2);
    ::close(out[0]);
    ::close(err[0]);
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  // SLURM's commands print a few lines: reading one pipe to its end, then the other, is safe
  ProgramOutput result;
  result.out = ReadAll(out[0]);
  result.err = ReadAll(err[0]);
  ::close(out[0]);
  ::close(err[0]);
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) < 0)
    throw std::runtime_error("cannot run " + words[0] + ": " + std::strerror(errno));
  result.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return result;
}

}  // namespace

std::string FindProgram(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string SubmitBatchScript(const std::string& sbatch, const std::vector<std::string>& options,
                              const std::string& script, const std::string& what) {
  // sbatch --parsable OPTIONS SCRIPT; it prints "12345" or "12345;cluster"
  std::vector<std::string> words = {sbatch, "--parsable"};
  words.insert(words.end(), options.begin(), options.end());
  words.push_back(script);
  const ProgramOutput run = RunProgram(words);
  const std::string line = FirstLine(run.out);
  const std::string id = line.substr(0, line.find(';'));
  const bool numeric = !id.empty() && id.find_first_not_of("0123456789") == std::string::npos;
  if (!run.ok || !numeric)
    throw InputError("sbatch refused " + what + " (" + script +
                     "): " + CappedText(FirstLine(run.err).empty() ? line : FirstLine(run.err)));
  return id;
}

std::vector<std::string> QueuedJobs(const std::string& squeue,
                                    const std::vector<std::string>& jobs) {
  // every queued job's own id (an array task's is its array's: %F)
  const ProgramOutput run = RunProgram({squeue, "--noheader", "--format=%F"});
  if (!run.ok)
    throw InputError(
        "squeue failed, so whether the campaign's earlier jobs still run is not "
        "known: " +
        CappedText(FirstLine(run.err)));
  std::vector<std::string> queued;
  std::istringstream lines(run.out);
  for (std::string line; std::getline(lines, line);) {
    line.erase(line.find_last_not_of(" \t\r") + 1);
    for (const std::string& job : jobs)
      if (line == job && std::find(queued.begin(), queued.end(), job) == queued.end())
        queued.push_back(job);
  }
  return queued;
}

}  // namespace swarmsense
