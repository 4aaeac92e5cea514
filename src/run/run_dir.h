// The folder of one evolutionary run, and its log.
//
//   RUN_DIR/.lock                who works in the folder now (src/run/run_lock.h)
//   RUN_DIR/config.yaml          effective config (every default filled in), written first;
//                                --resume reads it
//   RUN_DIR/generations.csv      generation,best,mean,worst,sd,evaluations,failed,seconds
//   RUN_DIR/genomes/gen_NNNNNN.txt  best genome of each generation (text, see genome.h)
//   RUN_DIR/best.txt             best genome of the run (highest generation-best fitness)
//   RUN_DIR/checkpoint.txt       written atomically after every generation
//   RUN_DIR/log.txt              what happened, with times (appended)
//   RUN_DIR/evaluation.csv, evaluation_summary.yaml   written by `swarmsense evaluate`
#pragma once

#include <fstream>
#include <string>

namespace swarmsense {

struct RunPaths {
  explicit RunPaths(std::string run_dir) : dir(std::move(run_dir)) {}
  std::string dir;
  std::string config() const { return dir + "/config.yaml"; }
  std::string generations_csv() const { return dir + "/generations.csv"; }
  std::string genomes_dir() const { return dir + "/genomes"; }
  std::string generation_genome(int generation) const;
  std::string best_genome() const { return dir + "/best.txt"; }
  std::string checkpoint() const { return dir + "/checkpoint.txt"; }
  std::string archive_csv() const { return dir + "/archive.csv"; }  // MAP-Elites' archive
  std::string log() const { return dir + "/log.txt"; }
  std::string evaluation_csv() const { return dir + "/evaluation.csv"; }
  std::string evaluation_summary() const { return dir + "/evaluation_summary.yaml"; }
};

// Makes the folder of a new run (and its parents), or accepts an existing empty one or one
// with a lock file; throws InputError if `dir` is a file or holds something else. Nothing
// that existed before is ever overwritten.
void CreateRunDir(const RunPaths& paths);

// With the folder's lock held (src/run/run_lock.h): throws InputError unless the folder holds
// nothing but its lock file and what a start killed before writing config.yaml left (removed).
void RequireNewRunDir(const RunPaths& paths);

// Throws InputError unless `dir` is a run folder: config.yaml and checkpoint.txt or best.txt
// present (a run published without its checkpoint can still be replayed and evaluated).
void RequireRunDir(const RunPaths& paths);

// Throws InputError unless `dir` is a run folder that --resume can continue: config.yaml
// present (checkpoint.txt is missing when the run stopped before its first generation ended).
void RequireResumableRunDir(const RunPaths& paths);

// Appends timestamped lines to a run's log.txt.
class RunLog {
 public:
  explicit RunLog(const std::string& path);
  void Line(const std::string& text);

 private:
  std::ofstream out_;
};

}  // namespace swarmsense
