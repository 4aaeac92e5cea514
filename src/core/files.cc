#include "src/core/files.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "src/core/input_error.h"

namespace swarmsense {

namespace {

namespace fs = std::filesystem;

// What a file that is not a regular file is, for messages.
std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "a regular file";
}

// "16 MiB (16777216 bytes)".
std::string SizeLimitText(size_t bytes) {
  return std::to_string(bytes >> 20) + " MiB (" + std::to_string(bytes) + " bytes)";
}

// Throws InputError unless `st` is a regular file of at most `max_bytes`.
void CheckReadable(const struct stat& st, const std::string& path, const std::string& what,
                   size_t max_bytes) {
  const std::string prefix = path + ": cannot read " + what + ": ";
  if (!S_ISREG(st.st_mode))
    throw InputError(prefix + "it is " + KindOf(st.st_mode) + ", not a regular file");
  if (static_cast<uint64_t>(st.st_size) > max_bytes)
    throw InputError(prefix + "it holds " + std::to_string(st.st_size) +
                     " bytes, over the size "
                     "limit of " +
                     SizeLimitText(max_bytes));
}

// The InputError for a failed stat() or open() of a file to read.
InputError CannotRead(const std::string& path, const std::string& what, int err) {
  return InputError(path + ": cannot read " + what + " (" + std::strerror(err) + ")");
}

// Closes a file descriptor at the end of a scope.
struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

// `path` shortened to what it names in a message: "it" for the whole argument.
std::string Part(const fs::path& part, const std::string& whole) {
  return part.string() == whole ? std::string("it") : part.string();
}

}  // namespace

void RequireRegularFile(const std::string& path, const std::string& what, size_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw CannotRead(path, what, errno);
  CheckReadable(st, path, what, max_bytes);
}

std::string ReadFileOrThrow(const std::string& path, const std::string& what, size_t max_bytes) {
  // a regular file of bounded size, checked before opening (a FIFO must not block)
  RequireRegularFile(path, what, max_bytes);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw CannotRead(path, what, errno);
  const FdCloser closer{fd};
  // the file opened may not be the one checked: check it again
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw CannotRead(path, what, errno);
  CheckReadable(st, path, what, max_bytes);
  // read at most one byte more than allowed (a file may grow, /proc files claim size 0)
  std::string content;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw CannotRead(path, what, errno);
    if (n == 0) return content;
    content.append(buffer, static_cast<size_t>(n));
    if (content.size() > max_bytes)
      throw InputError(path + ": cannot read " + what +
                       ": it holds more than the size limit "
                       "of " +
                       SizeLimitText(max_bytes));
  }
}

void RequireFolderPath(const std::string& path, const std::string& flag) {
  if (path.empty()) throw InputError(flag + ": the path is empty; give a folder");
  const std::string where = flag + " " + path + ": ";
  // every existing prefix must be a folder (or a link to one); the rest will be created
  fs::path prefix, nearest = ".";
  bool complete = true;
  for (const fs::path& part : fs::path(path)) {
    if (part.empty()) continue;
    prefix /= part;
    struct stat st {};
    if (::lstat(prefix.c_str(), &st) != 0) {
      if (errno != ENOENT)
        throw InputError(where + "cannot use " + prefix.string() + " (" + std::strerror(errno) +
                         ")");
      complete = false;
      break;
    }
    if (S_ISLNK(st.st_mode) && ::stat(prefix.c_str(), &st) != 0) {
      std::error_code ignored;
      throw InputError(where + Part(prefix, path) + " is a symbolic link to '" +
                       fs::read_symlink(prefix, ignored).string() + "', which does not exist (" +
                       std::strerror(errno) + ")");
    }
    if (!S_ISDIR(st.st_mode))
      throw InputError(where + Part(prefix, path) + " is " + KindOf(st.st_mode) + ", not a folder");
    nearest = prefix;
  }
  // folders will be created in the nearest existing one
  if (!complete && ::access(nearest.c_str(), W_OK | X_OK) != 0)
    throw InputError(where + "cannot create a folder in " + nearest.string() + " (" +
                     std::strerror(errno) + ")");
}

void RequireOutputFilePath(const std::string& path, const std::string& flag) {
  if (path.empty()) throw InputError(flag + ": the path is empty; give a file");
  const std::string where = flag + " " + path + ": ";
  // the file itself: absent, or a regular file that will be replaced
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw InputError(where + "it is " + KindOf(st.st_mode) + ", not a regular file");
  // its folder: present and writable
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  if (::stat(folder.c_str(), &st) != 0)
    throw InputError(where + "cannot write it: folder " + folder.string() + " does not exist (" +
                     std::strerror(errno) + ")");
  if (!S_ISDIR(st.st_mode))
    throw InputError(where + "cannot write it: " + folder.string() + " is " + KindOf(st.st_mode) +
                     ", not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError(where + "cannot write it: folder " + folder.string() + " is not writable (" +
                     std::strerror(errno) + ")");
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  // write everything to a temporary sibling first
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error(path + ": write failed (" + std::strerror(err) + ")");
    }
    written += static_cast<size_t>(n);
  }
  // make it durable (a full disk may only say so now: NFS, delayed allocation), then swap it in
  const bool synced = ::fsync(fd) == 0;
  const int sync_error = errno;
  if (::close(fd) != 0 || !synced) {
    const int err = synced ? errno : sync_error;
    ::unlink(tmp.c_str());
    throw std::runtime_error(path + ": write failed (" + std::strerror(err) + ")");
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error(path + ": rename failed (" + std::strerror(err) + ")");
  }
}

void RemoveStalePartialFiles(const std::string& path) {
  // siblings "<name>.part-<digits>" of a process that is gone
  const fs::path target(path);
  const std::string prefix = target.filename().string() + ".part-";
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size() ||
        name.size() > prefix.size() + 9)
      continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid() || pid <= 0) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

bool PathExists(const std::string& path) {
  std::error_code ignored;  // a path too long or behind a closed folder does not exist for us
  return std::filesystem::exists(path, ignored);
}

void MakeDirectories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw std::runtime_error(path + ": cannot create folder (" + ec.message() + ")");
}

std::string ResolveDataPath(const std::string& path) {
  return !path.empty() && path[0] == '/' ? path : std::string(SWARMSENSE_SOURCE_DIR) + "/" + path;
}

bool SameFolder(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  return fs::weakly_canonical(fs::absolute(a), ec) == fs::weakly_canonical(fs::absolute(b), ec);
}

std::string ExactDouble(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace swarmsense
