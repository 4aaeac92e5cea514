#include "src/eval/trial.h"

#include <sstream>

#include "src/core/files.h"

namespace swarmsense {

TrialResult RunTrial(const Scenario& scenario, Episode& episode, std::span<const double> genome,
                     const TrialId& trial, const StepObserver& observer) {
  scenario.Begin(episode, genome, trial);
  const int steps = scenario.TrialSteps();
  std::string problem;
  for (int s = 0; s < steps && problem.empty(); ++s) {
    scenario.Step(episode);
    if (observer) observer(episode);
    problem = scenario.Problem(episode);
  }
  return TrialOutcome(scenario, episode, trial, problem);
}

TrialResult TrialOutcome(const Scenario& scenario, const Episode& episode, const TrialId& trial,
                         const std::string& problem) {
  TrialResult result = scenario.Result(episode);
  result.seed = trial.seed;
  result.sample = trial.sample;
  if (!problem.empty()) {
    // a bad simulation scores the worst fitness; the run goes on
    result.failed = true;
    result.failure = problem + " at step " + std::to_string(episode.step);
    result.fitness = scenario.WorstFitness();
  }
  return result;
}

std::string TraceTrial(const Scenario& scenario, std::span<const double> genome,
                       const TrialId& trial, TrialResult* result) {
  std::ostringstream trace;
  const std::vector<std::string> columns = scenario.TraceColumns();
  for (size_t i = 0; i < columns.size(); ++i) trace << (i ? "," : "") << columns[i];
  trace << "\n";
  // a row after every control step
  std::vector<double> row;
  auto episode = scenario.NewEpisode();
  const TrialResult outcome = RunTrial(scenario, *episode, genome, trial, [&](const Episode& ep) {
    scenario.TraceRow(ep, &row);
    for (size_t i = 0; i < row.size(); ++i) trace << (i ? "," : "") << ExactDouble(row[i]);
    trace << "\n";
  });
  if (result) *result = outcome;
  return trace.str();
}

}  // namespace swarmsense
