#include "src/eval/trial.h"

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

}  // namespace swarmsense
