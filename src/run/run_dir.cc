#include "src/run/run_dir.h"

#include <cstdio>
#include <ctime>
#include <filesystem>

#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

std::string RunPaths::generation_genome(int generation) const {
  char name[32];
  std::snprintf(name, sizeof(name), "/gen_%06d.txt", generation);
  return genomes_dir() + name;
}

void CreateRunDir(const RunPaths& paths) {
  namespace fs = std::filesystem;
  if (fs::exists(paths.dir) && !(fs::is_directory(paths.dir) && fs::is_empty(paths.dir)))
    throw InputError(paths.dir + ": output folder already exists and is not empty; choose another "
                     "--out, or continue that run with `swarmsense evolve --resume " +
                     paths.dir + "`");
  MakeDirectories(paths.genomes_dir());
}

void RequireRunDir(const RunPaths& paths) {
  if (!std::filesystem::is_directory(paths.dir))
    throw InputError(paths.dir + ": no such run folder");
  for (const std::string& file : {paths.config(), paths.checkpoint()})
    if (!PathExists(file))
      throw InputError(paths.dir + ": not a swarmsense run folder (" + file + " is missing)");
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
