// The contract between a task (scenarios/<task>/) and the machinery that evolves, evaluates,
// replays and renders it.
//
// A Scenario is the compiled, read-only world of a task (mjModel, ids, parameters): one per
// process, shared by every thread. An Episode is everything that changes in one trial (mjData,
// controller state, task objects, fitness accumulators, the trial's random streams); each
// worker thread owns one and reuses it from trial to trial. Stepping never touches the
// Scenario's state, so trials are independent of which thread runs them.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "src/eval/scene_view.h"
#include "src/eval/trial_state.h"
#include "src/evolution/descriptor.h"
#include "src/evolution/genome.h"

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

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

class Scenario {
 public:
  virtual ~Scenario() = default;

  // Task name, e.g. "foraging", and the setup within it, e.g. "dynamic".
  virtual std::string Name() const = 0;
  virtual std::string Setup() const = 0;
  // Genes per genome, and a short role for each ("w_in hidden0 <- prey0").
  virtual int GenomeLength() const = 0;
  virtual std::vector<std::string> GeneRoles() const = 0;
  // Control steps of one trial.
  virtual int TrialSteps() const = 0;
  // Names of TrialResult::terms, e.g. {"preys", "bootstrap", "collision_penalty", ...}.
  virtual std::vector<std::string> TermNames() const = 0;
  // Fitness given to a failed trial: below anything a sound trial can reach.
  virtual double WorstFitness() const = 0;
  // The behaviour descriptor of a trial for MAP-Elites and novelty search (its axes, and its
  // values from the trial's result); none by default.
  virtual std::vector<DescriptorAxis> DescriptorAxes() const { return {}; }
  virtual Descriptor TrialDescriptor(const TrialResult& /*result*/) const { return {}; }
  // Conditions a sample can be run under (sample k runs condition k % Conditions()), and a
  // name for each, e.g. "5 robots, 2 preys".
  virtual int Conditions() const { return 1; }
  virtual std::string ConditionName(int condition) const { return condition == 0 ? "all" : "?"; }
  // The condition a campaign's video, trace and recording of a best run show (post-evaluation
  // sample `ShowcaseCondition()`, which runs it): the one the thesis' figures show.
  virtual int ShowcaseCondition() const { return 0; }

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

  // The display scene of a condition as MJCF (`swarmsense scene`, renderers): its physics
  // scene plus task objects as mocap bodies, so an episode's qpos and qvel apply unchanged.
  virtual std::string SceneXml(int condition) const = 0;
  std::string SceneXml() const { return SceneXml(0); }
  // The episode's MuJoCo model (its condition's) and state.
  virtual const mjModel* PhysicsModel(const Episode& episode) const = 0;
  virtual const mjData* PhysicsState(const Episode& episode) const = 0;
  // What to draw of the episode at its current step.
  virtual void View(const Episode& episode, SceneView* view) const = 0;

  // Columns and one row of a per-step trace (replay --trace).
  virtual std::vector<std::string> TraceColumns() const = 0;
  virtual void TraceRow(const Episode& episode, std::vector<double>* row) const = 0;

  // Names, sizes and constants of the episode's full state (replay --record, view).
  virtual TrialStateLayout StateLayout(const Episode& episode) const = 0;
  // Every entity of the episode at its current step (trial_state.h); reads, never changes it.
  virtual void State(const Episode& episode, TrialState* state) const = 0;
};

}  // namespace swarmsense
