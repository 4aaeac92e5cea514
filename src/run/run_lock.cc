#include "src/run/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>

#include "src/core/input_error.h"

namespace swarmsense {

namespace {

// This process's command line, arguments with spaces quoted (from /proc/self/cmdline).
std::string CommandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string command;
  for (std::string arg; std::getline(in, arg, '\0');) {
    if (!command.empty()) command += ' ';
    command +=
        arg.find_first_of(" \t'\"") == std::string::npos || arg.empty() ? arg : "'" + arg + "'";
  }
  return command.empty() ? "swarmsense" : command;
}

// "pid N\nhost H\nstarted T\ncommand C\n" for this process.
std::string HolderText() {
  char host[256] = "unknown";
  ::gethostname(host, sizeof(host) - 1);
  char started[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(started, sizeof(started), "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  return "pid " + std::to_string(::getpid()) + "\nhost " + host + "\nstarted " + started +
         "\ncommand " + CommandLine() + "\n";
}

// The holder recorded in a lock file, as "pid N on host H since T: C".
std::string DescribeHolder(int fd) {
  std::string text(4096, '\0');
  const ssize_t n = ::pread(fd, text.data(), text.size(), 0);
  text.resize(n > 0 ? static_cast<size_t>(n) : 0);
  std::map<std::string, std::string> fields;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const size_t space = line.find(' ');
    if (space != std::string::npos) fields[line.substr(0, space)] = line.substr(space + 1);
  }
  if (!fields.count("pid")) return "which has not recorded itself yet";
  return "pid " + fields["pid"] + " on host " + fields["host"] + " since " + fields["started"] +
         ": " + fields["command"];
}

}  // namespace

FolderLock::FolderLock(const std::string& dir) {
  // the lock file, created on first use and kept (removing it would race with a new holder)
  const std::string path = PathIn(dir);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(dir + ": cannot create the lock file " + path + " (" + std::strerror(errno) +
                     ")");
  // exclusive and non-blocking: a second process learns at once who works here
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string holder = err == EWOULDBLOCK ? DescribeHolder(fd_) : "";
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw InputError(dir + ": cannot lock " + path + " (" + std::strerror(err) + ")");
    throw InputError(dir + ": in use by another swarmsense process (" + holder +
                     "); wait until it ends or stop it, then try again");
  }
  // who holds it now, for the next one to read
  const std::string text = HolderText();
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) < 0) {
    // the lock holds without the text; a second process is told the holder is unrecorded
  }
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  // an empty file: nobody holds it (closing releases the lock)
  if (::ftruncate(fd_, 0) != 0) {
    // closing releases the lock anyway; the stale text names a process that has ended
  }
  ::close(fd_);
}

}  // namespace swarmsense
