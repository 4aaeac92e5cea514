// Running one trial of a scenario from start to end.
#pragma once

#include <functional>

#include "src/eval/scenario.h"

namespace swarmsense {

// Called after every control step (replay traces, renderers).
using StepObserver = std::function<void(const Episode&)>;

// Runs a whole trial of `genome` in `episode`. A trial that goes bad stops early and gets the
// scenario's worst fitness, with `failed` set and the reason recorded.
TrialResult RunTrial(const Scenario& scenario, Episode& episode, std::span<const double> genome,
                     const TrialId& trial, const StepObserver& observer = nullptr);

// The episode's result as trial `trial`'s: its seed and sample, and when `problem` is not
// empty (the trial went bad at the episode's step), failed with the scenario's worst fitness.
TrialResult TrialOutcome(const Scenario& scenario, const Episode& episode, const TrialId& trial,
                         const std::string& problem);

// Runs a whole trial in a fresh episode and returns its per-step trace as CSV text: a header
// of Scenario::TraceColumns(), then one row per control step (shortest exact doubles). The
// trial's result goes to `result` when given.
std::string TraceTrial(const Scenario& scenario, std::span<const double> genome,
                       const TrialId& trial, TrialResult* result = nullptr);

}  // namespace swarmsense
