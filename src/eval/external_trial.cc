#include "src/eval/external_trial.h"

#include <stdexcept>
#include <utility>

#include "src/core/input_error.h"

namespace swarmsense {

ExternalTrial::ExternalTrial(const Scenario& scenario, std::vector<double> genome)
    : scenario_(scenario), genome_(std::move(genome)), episode_(scenario.NewEpisode()) {}

void ExternalTrial::Begin(const TrialId& trial) {
  trial_ = trial;
  scenario_.Begin(*episode_, genome_, trial_);
  // the condition's sizes, then the first step's inputs
  layout_ = scenario_.StateLayout(*episode_);
  problem_.clear();
  over_ = scenario_.TrialSteps() <= 0;
  if (!over_) scenario_.Sense(*episode_);
  robots_ = inputs() > 0 ? static_cast<int>(Inputs().size()) / inputs() : 0;
}

void ExternalTrial::Step(std::span<const double> outputs, const StepObserver& observer) {
  if (over_) throw std::logic_error("the trial is over: Begin() it again");
  const size_t expected = static_cast<size_t>(robots_) * this->outputs();
  if (!outputs.empty() && outputs.size() != expected)
    throw InputError("a control step needs " + std::to_string(expected) + " outputs (" +
                     std::to_string(robots_) + " robots x " + std::to_string(this->outputs()) +
                     "), got " + std::to_string(outputs.size()));
  // the rest of this step (RunTrial's Step, observer, Problem), then the next step's sensing
  scenario_.Act(*episode_, outputs);
  if (observer) observer(*episode_);
  problem_ = scenario_.Problem(*episode_);
  over_ = !problem_.empty() || episode_->step >= scenario_.TrialSteps();
  if (!over_) scenario_.Sense(*episode_);
}

TrialResult ExternalTrial::Result() const {
  return TrialOutcome(scenario_, *episode_, trial_, problem_);
}

}  // namespace swarmsense
