#include "src/run/run_progress.h"

#include <cmath>
#include <cstdio>

#include "src/core/counted.h"

namespace swarmsense {

std::string FormatDuration(double seconds) {
  char text[32];
  const long s = std::lround(seconds);
  std::snprintf(text, sizeof(text), "%ldh%02ldm%02lds", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

RunProgress::RunProgress(const EvolutionConfig& evolution, int trial_steps, std::ostream* out,
                         RunLog& log, std::string resume)
    : evolution_(evolution),
      trial_steps_(trial_steps),
      out_(out),
      log_(log),
      resume_(std::move(resume)) {}

double RunProgress::Since(Clock::time_point t) const {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void RunProgress::Say(const std::string& line, bool log) {
  if (log) log_.Line(line);
  if (out_) *out_ << line << std::endl;
}

void RunProgress::Start(int generations_done) {
  session_start_ = last_line_ = Clock::now();
  // a finished run: nothing to do, and how to get more
  if (generations_done >= evolution_.generations) {
    Say("run finished: all " + std::to_string(evolution_.generations) + " generations are done; `" +
            resume_ + " --generations N` with N > " + std::to_string(evolution_.generations) +
            " extends it",
        false);
    return;
  }
  // generations x genomes x samples trials of so many control steps
  const long trials = static_cast<long>(evolution_.population) * evolution_.samples;
  const double steps = static_cast<double>(trials) * evolution_.generations * trial_steps_;
  char line[320];
  std::snprintf(line, sizeof(line),
                "run size: generations 0-%d, %s x %s = %s of %d "
                "control steps each per generation (%.*g control steps in all)%s",
                evolution_.generations - 1, Counted(evolution_.population, "genome").c_str(),
                Counted(evolution_.samples, "sample").c_str(), Counted(trials, "trial").c_str(),
                trial_steps_, steps < 1e6 ? 6 : 3, steps,
                generations_done > 0
                    ? ("; continuing at generation " + std::to_string(generations_done)).c_str()
                    : "");
  Say(line, true);
}

void RunProgress::Trials(int generation, int done, int total) {
  // the first few seconds of trials give the estimate of the whole run
  const long trials_done = trials_this_session_ + done;
  const double elapsed = Since(session_start_);
  if (!estimated_ && elapsed >= kEstimateSeconds) {
    estimated_ = true;
    const long per_generation = static_cast<long>(evolution_.population) * evolution_.samples;
    const long left = per_generation * (evolution_.generations - generation) - done;
    const double rate = trials_done / elapsed;
    const double seconds = left / rate;
    std::string line = "estimated time left: " + FormatDuration(seconds) + " at " +
                       std::to_string(std::lround(rate)) + " trials/s (measured on the first " +
                       std::to_string(trials_done) + " trials)";
    if (seconds > 3600)
      line +=
          "; warning: more than an hour. Ctrl-C stops it with the last complete generation "
          "kept; `" +
          resume_ + "` continues it";
    Say(line, true);
    last_line_ = Clock::now();
  }
  // a long generation shows where it is
  if (done < total && Since(last_line_) >= kLineSeconds) {
    char line[160];
    std::snprintf(line, sizeof(line), "gen %d of 0-%d: %d of %d trials, %.0f trials/s", generation,
                  evolution_.generations - 1, done, total, trials_done / elapsed);
    Say(line, false);
    last_line_ = Clock::now();
  }
}

void RunProgress::Generation(const GenerationStats& stats, int trials, int generations_done) {
  // generation, fitness, speed, time left at this session's speed
  ++generations_this_session_;
  trials_this_session_ += trials;
  const double eta = Since(session_start_) / generations_this_session_ *
                     (evolution_.generations - generations_done);
  char line[256];
  std::snprintf(line, sizeof(line), "gen %d of 0-%d  best %.4f  mean %.4f  %.0f trials/s  ETA %s%s",
                stats.generation, evolution_.generations - 1, stats.best, stats.mean,
                trials / stats.seconds, FormatDuration(eta).c_str(),
                stats.failed ? ("  failed " + std::to_string(stats.failed)).c_str() : "");
  Say(line, true);
  last_line_ = Clock::now();
}

}  // namespace swarmsense
