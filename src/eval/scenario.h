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
#include "src/evolution/genome.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace swarmsense {

// The outcome of one trial.
struct TrialResult {
  uint64_t seed = 0;          // the trial's seed: replaying it gives the same result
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

  // A fresh episode (allocates its mjData).
  virtual std::unique_ptr<Episode> NewEpisode() const = 0;
  // Starts a trial of `genome` with `seed` (resets everything in the episode).
  virtual void Begin(Episode& episode, std::span<const double> genome, uint64_t seed) const = 0;
  // One control step: sense, think, act, simulate, score.
  virtual void Step(Episode& episode) const = 0;
  // Empty while sound; else what went wrong.
  virtual std::string Problem(const Episode& episode) const = 0;
  // The trial's result so far (at the end: its final result).
  virtual TrialResult Result(const Episode& episode) const = 0;

  // The display scene as MJCF (`swarmsense scene`, renderers): the physics scene plus task
  // objects as mocap bodies, so an episode's qpos and qvel apply to it unchanged.
  virtual std::string SceneXml() const = 0;
  // The episode's MuJoCo state.
  virtual const mjData* PhysicsState(const Episode& episode) const = 0;
  // What to draw of the episode at its current step.
  virtual void View(const Episode& episode, SceneView* view) const = 0;

  // Columns and one row of a per-step trace (replay --trace).
  virtual std::vector<std::string> TraceColumns() const = 0;
  virtual void TraceRow(const Episode& episode, std::vector<double>* row) const = 0;
};

}  // namespace swarmsense
