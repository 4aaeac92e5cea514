#include "src/eval/trial.h"

namespace swarmsense {

TrialResult RunTrial(const Scenario& scenario, Episode& episode, std::span<const double> genome,
                     uint64_t seed, const StepObserver& observer) {
  scenario.Begin(episode, genome, seed);
  const int steps = scenario.TrialSteps();
  std::string problem;
  for (int s = 0; s < steps && problem.empty(); ++s) {
    scenario.Step(episode);
    if (observer) observer(episode);
    problem = scenario.Problem(episode);
  }
  TrialResult result = scenario.Result(episode);
  result.seed = seed;
  if (!problem.empty()) {
    // a bad simulation scores the worst fitness; the run goes on
    result.failed = true;
    result.failure = problem + " at step " + std::to_string(episode.step);
    result.fitness = scenario.WorstFitness();
  }
  return result;
}

}  // namespace swarmsense
