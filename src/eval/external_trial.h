// One trial stepped by a controller outside the episode (the Python module's environments,
// docs/python.md): the caller reads the robots' network inputs, supplies their outputs for one
// control step, and so on to the end. Given the outputs each robot's own network computes from
// those inputs, it is the trial RunTrial runs for the same genome and TrialId, bit for bit
// (the same Sense and Act in the same order; tests/eval/external_trial_test.cc). The robots'
// own networks are never stepped, so Scenario::State()'s outputs and hidden states stay 0.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "src/eval/scenario.h"
#include "src/eval/trial.h"

namespace swarmsense {

class ExternalTrial {
 public:
  // A trial of `scenario` (which must outlive it) with `genome` (its extra genes are still the
  // task's, e.g. genome-encoded sensor limits; its network is never stepped here).
  ExternalTrial(const Scenario& scenario, std::vector<double> genome);

  // Starts trial `trial` afresh and senses its first control step.
  void Begin(const TrialId& trial);
  // One control step on `outputs` (robot-major, outputs() per robot, each in [0, 1]); then,
  // unless the trial is over, senses the next step. `observer` sees the episode between the
  // two, as RunTrial's does after each step.
  void Step(std::span<const double> outputs, const StepObserver& observer = nullptr);

  // The network inputs of the step to come (after the last step: those of the last step).
  std::span<const double> Inputs() const { return scenario_.Inputs(*episode_); }
  // Robots, and network inputs and outputs per robot.
  int robots() const { return robots_; }
  int inputs() const { return static_cast<int>(layout_.input_names.size()); }
  int outputs() const { return static_cast<int>(layout_.output_names.size()); }
  const TrialStateLayout& layout() const { return layout_; }
  // Control steps done; whether the trial is over (all its steps done, or gone bad).
  int step() const { return episode_->step; }
  bool over() const { return over_; }
  // Empty while sound; else what went wrong (Scenario::Problem).
  const std::string& problem() const { return problem_; }
  // The trial's result so far, as RunTrial reports it at the end (failed: worst fitness).
  TrialResult Result() const;

  const TrialId& trial() const { return trial_; }
  const Episode& episode() const { return *episode_; }

 private:
  const Scenario& scenario_;
  std::vector<double> genome_;
  std::unique_ptr<Episode> episode_;
  TrialId trial_{0};
  TrialStateLayout layout_;
  int robots_ = 0;
  bool over_ = true;
  std::string problem_;
};

}  // namespace swarmsense
