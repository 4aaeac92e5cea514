#include "src/run/run_dir.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <system_error>

#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/run/run_lock.h"

namespace swarmsense {

namespace fs = std::filesystem;

namespace {

std::string NotEmpty(const RunPaths& paths) {
  return paths.dir +
         ": output folder already exists and is not empty; choose another --out, or continue "
         "that run with `swarmsense evolve --resume " +
         paths.dir + "`";
}

// What a start leaves before config.yaml is complete: the lock file, a partial config.
bool IsStartLeftover(const fs::path& entry, const RunPaths& paths) {
  return entry == fs::path(FolderLock::PathIn(paths.dir)) ||
         entry == fs::path(paths.config() + ".tmp");
}

}  // namespace

std::string RunPaths::generation_genome(int generation) const {
  char name[32];
  std::snprintf(name, sizeof(name), "/gen_%06d.txt", generation);
  return genomes_dir() + name;
}

void CreateRunDir(const RunPaths& paths) {
  // a file, a dangling link, or a folder of something else: refused before anything is made
  if (fs::is_symlink(paths.dir) && !fs::exists(paths.dir))
    throw InputError(paths.dir +
                     ": is a symbolic link to something that does not exist; "
                     "choose another --out");
  if (fs::exists(paths.dir) && !fs::is_directory(paths.dir))
    throw InputError(paths.dir + ": exists and is not a folder; choose another --out");
  if (fs::is_directory(paths.dir) && !fs::is_empty(paths.dir) &&
      !fs::exists(FolderLock::PathIn(paths.dir)))
    throw InputError(NotEmpty(paths));
  // mkdir is atomic: of two starts, both may pass here, and the lock then decides
  MakeDirectories(paths.dir);
}

void RequireNewRunDir(const RunPaths& paths) {
  // anything but the leftovers of a start that recorded nothing is another run's
  for (const auto& entry : fs::directory_iterator(paths.dir))
    if (!IsStartLeftover(entry.path(), paths)) throw InputError(NotEmpty(paths));
  fs::remove(paths.config() + ".tmp");
}

namespace {

// Throws InputError unless `paths.dir` is a folder this process may read and enter (a folder
// on the way that it may not search, or the folder itself, is said so, not thrown as a
// filesystem error).
void RequireReadableRunFolder(const RunPaths& paths) {
  std::error_code error;
  const bool folder = fs::is_directory(paths.dir, error);
  if (error && error != std::errc::no_such_file_or_directory && error != std::errc::not_a_directory)
    throw InputError(paths.dir + ": cannot reach the run folder (" + error.message() +
                     "); check the permissions of the folders on its path");
  if (!folder) throw InputError(paths.dir + ": no such run folder");
  if (::access(paths.dir.c_str(), R_OK | X_OK) != 0)
    throw InputError(paths.dir + ": cannot read the run folder (" + std::strerror(errno) +
                     "); check its permissions");
}

}  // namespace

void RequireRunDir(const RunPaths& paths) {
  RequireReadableRunFolder(paths);
  if (!PathExists(paths.config()))
    throw InputError(paths.dir + ": not a swarmsense run folder (" + paths.config() +
                     " is missing)");
  // a published run (results/) keeps its best genome without the checkpoint
  if (!PathExists(paths.checkpoint()) && !PathExists(paths.best_genome()))
    throw InputError(paths.dir + ": not a swarmsense run folder (" + paths.best_genome() + " and " +
                     paths.checkpoint() + " are missing)");
}

void RequireResumableRunDir(const RunPaths& paths) {
  RequireReadableRunFolder(paths);
  if (PathExists(paths.config())) return;
  // a start stopped before its config was recorded: nothing to resume, nothing lost
  bool only_leftovers = true;
  for (const auto& entry : fs::directory_iterator(paths.dir))
    only_leftovers = only_leftovers && IsStartLeftover(entry.path(), paths);
  if (only_leftovers && fs::exists(FolderLock::PathIn(paths.dir)))
    throw InputError(paths.dir + ": this run stopped before it recorded its config (" +
                     paths.config() +
                     " is missing), so there is nothing to resume; start it again with "
                     "`swarmsense evolve CONFIG --out " +
                     paths.dir + "`");
  throw InputError(paths.dir + ": not a swarmsense run folder (" + paths.config() + " is missing)");
}

RunLog::RunLog(const std::string& path) : out_(path, std::ios::app) {}

void RunLog::Line(const std::string& text) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  out_ << stamp << "  " << text << "\n";
  out_.flush();
}

}  // namespace swarmsense
