// Recording a task's episodes: the part of the Scenario contract (src/eval/scenario.h) that
// `replay --trace`, `replay --record` and the viewer use.
#pragma once

#include <string>
#include <vector>

#include "src/eval/scenario_stepping.h"
#include "src/eval/trial_state.h"

namespace swarmsense {

class ScenarioRecording {
 public:
  virtual ~ScenarioRecording() = default;

  // Columns and one row of a per-step trace (replay --trace).
  virtual std::vector<std::string> TraceColumns() const = 0;
  virtual void TraceRow(const Episode& episode, std::vector<double>* row) const = 0;

  // Names, sizes and constants of the episode's full state (replay --record, view).
  virtual TrialStateLayout StateLayout(const Episode& episode) const = 0;
  // Every entity of the episode at its current step (trial_state.h); reads, never changes it.
  virtual void State(const Episode& episode, TrialState* state) const = 0;
};

}  // namespace swarmsense
