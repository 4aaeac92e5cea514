// What an evolutionary run tells its user while it works.
//
// Generations are numbered from 0, as in generations.csv and genomes/gen_NNNNNN.txt. Before
// the first trial: the run's size. After the first few seconds of trials: the time the run
// will take at that speed, with a warning when it is above an hour. Within a generation that
// takes long: a line every kLineSeconds. After each generation: its line (also in log.txt).
#pragma once

#include <chrono>
#include <ostream>
#include <string>

#include "src/evolution/checkpoint.h"
#include "src/evolution/ga.h"
#include "src/run/run_dir.h"

namespace swarmsense {

class RunProgress {
 public:
  static constexpr double kEstimateSeconds = 3;  // trials timed before the estimate
  static constexpr double kLineSeconds = 10;     // at most one line within a generation per

  // `out` may be null (no console); `resume` is the command that continues the run.
  RunProgress(const EvolutionConfig& evolution, int trial_steps, std::ostream* out, RunLog& log,
              std::string resume);

  // Before the first trial of this session: the run's size and where it starts (a finished
  // run: how to extend it).
  void Start(int generations_done);
  // After each slice of generation `generation`'s trials: `done` of `total`.
  void Trials(int generation, int done, int total);
  // After generation stats.generation: its line, with the speed and the time left.
  void Generation(const GenerationStats& stats, int trials, int generations_done);

 private:
  using Clock = std::chrono::steady_clock;
  double Since(Clock::time_point t) const;
  void Say(const std::string& line, bool log);

  EvolutionConfig evolution_;
  int trial_steps_;
  std::ostream* out_;
  RunLog& log_;
  std::string resume_;
  Clock::time_point session_start_ = Clock::now(), last_line_ = Clock::now();
  long trials_this_session_ = 0;  // trials of finished generations since Start
  int generations_this_session_ = 0;
  bool estimated_ = false;
};

// "1h02m03s".
std::string FormatDuration(double seconds);

}  // namespace swarmsense
