// Stepping a task's trials: the part of the Scenario contract (src/eval/scenario.h) that the
// evaluator, the thread pool's trials and outside controllers use.
//
// An Episode is everything that changes in one trial (mjData, controller state, task objects,
// fitness accumulators, the trial's random streams); each worker thread owns one and reuses it
// from trial to trial. Stepping never touches the scenario's own state, so trials are
// independent of which thread runs them.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace swarmsense {

// Which trial to run: its seed and the index of the sample it was drawn for. A scenario with
// several conditions (e.g. (robots, preys) combinations) runs condition sample % Conditions().
struct TrialId {
  explicit TrialId(uint64_t trial_seed, int sample_index = 0)
      : seed(trial_seed), sample(sample_index) {}
  uint64_t seed;
  int sample;
};

// The outcome of one trial.
struct TrialResult {
  uint64_t seed = 0;          // the trial's seed: replaying it gives the same result
  int sample = 0;             // its sample index (and so its condition)
  double fitness = 0;         // the task's fitness (worst fitness if the trial failed)
  std::vector<double> terms;  // fitness terms and task counts, named by Scenario::TermNames()
  bool failed = false;        // the simulation went bad (NaN, MuJoCo warning)
  std::string failure;        // what went bad
};

// Per-trial state; scenarios derive their own.
class Episode {
 public:
  virtual ~Episode() = default;
  int step = 0;  // control steps done
};

class ScenarioStepping {
 public:
  virtual ~ScenarioStepping() = default;

  // A fresh episode (allocates its mjData).
  virtual std::unique_ptr<Episode> NewEpisode() const = 0;
  // Starts trial `trial` of `genome` (resets everything in the episode).
  virtual void Begin(Episode& episode, std::span<const double> genome,
                     const TrialId& trial) const = 0;
  // One control step: sense, think, act, simulate, score, each robot on its own network.
  void Step(Episode& episode) const {
    Sense(episode);
    Act(episode, {});
  }
  // The same step in two halves, for a controller outside the episode (the Python module's
  // environments): Sense() does everything up to the networks' inputs, which Inputs() then
  // holds; Act() does the rest. Act() with `outputs` empty steps every robot's network on its
  // inputs; else the robots act on `outputs` (robot-major, StateLayout's output_names.size()
  // per robot, each in [0, 1]) in place of their networks', which are left as they were.
  virtual void Sense(Episode& episode) const = 0;
  virtual void Act(Episode& episode, std::span<const double> outputs) const = 0;
  // The network inputs of the last Sense(), robot-major (input_names.size() per robot).
  virtual std::span<const double> Inputs(const Episode& episode) const = 0;
  // Empty while sound; else what went wrong.
  virtual std::string Problem(const Episode& episode) const = 0;
  // The trial's result so far (at the end: its final result).
  virtual TrialResult Result(const Episode& episode) const = 0;
};

}  // namespace swarmsense
