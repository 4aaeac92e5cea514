#include "src/cli/slurm_submit.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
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

}  // namespace

std::string FindSbatch() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/sbatch";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string SubmitBatchScript(const std::string& sbatch, const std::vector<std::string>& options,
                              const std::string& script, const std::string& what) {
  // sbatch --parsable OPTIONS SCRIPT, its output and errors on two pipes
  std::vector<std::string> words = {sbatch, "--parsable"};
  words.insert(words.end(), options.begin(), options.end());
  words.push_back(script);
  int out[2], err[2];
  if (::pipe(out) != 0 || ::pipe(err) != 0)
    throw std::runtime_error(std::string("cannot run sbatch: ") + std::strerror(errno));
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(out[1], 1);
    ::dup2(err[1], 2);
    ::close(out[0]);
    ::close(err[0]);
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    ::execv(sbatch.c_str(), argv.data());
    std::_Exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  // sbatch writes a line or two: reading one pipe to its end, then the other, cannot block
  const std::string printed = ReadAll(out[0]);
  const std::string errors = ReadAll(err[0]);
  ::close(out[0]);
  ::close(err[0]);
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) < 0)
    throw std::runtime_error(std::string("cannot run sbatch: ") + std::strerror(errno));
  // "12345" or "12345;cluster"
  const std::string line = FirstLine(printed);
  const std::string id = line.substr(0, line.find(';'));
  const bool numeric = !id.empty() && id.find_first_not_of("0123456789") == std::string::npos;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !numeric)
    throw InputError("sbatch refused " + what + " (" + script + "): " +
                     CappedText(FirstLine(errors).empty() ? FirstLine(printed) : FirstLine(errors)) +
                     (WIFEXITED(status) ? "" : " (sbatch ended by a signal)"));
  return id;
}

}  // namespace swarmsense
