// An exclusive lock on a run or campaign folder, held for as long as the process works in it.
//
//   DIR/.lock   flock(2)-locked by the process working in DIR; holds who that is:
//               "pid 1234\nhost node7\nstarted 2026-12-16 10:11:12\ncommand swarmsense ...\n"
//
// The kernel releases the lock when the process ends in any way (kill -9 included), so a lock
// left behind never blocks the next run; its text only tells a second process who holds it.
// A second process that finds the folder locked gets an InputError (exit 2) naming the holder.
#pragma once

#include <string>

namespace swarmsense {

class FolderLock {
 public:
  // Locks DIR/.lock (created if needed; DIR must exist) and writes this process into it;
  // throws InputError naming the holder if another process holds it.
  explicit FolderLock(const std::string& dir);
  // Empties DIR/.lock and releases it.
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  // DIR/.lock of a folder.
  static std::string PathIn(const std::string& dir) { return dir + "/.lock"; }

 private:
  int fd_ = -1;
};

}  // namespace swarmsense
