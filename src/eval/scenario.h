// The contract between a task (scenarios/<task>/) and the machinery that evolves, evaluates,
// replays and renders it.
//
// A Scenario is the compiled, read-only world of a task (mjModel, ids, parameters): one per
// process, shared by every thread. It is four small interfaces, one per concern:
//   - what the task is (below): its name and setup, genome, trial length, fitness terms,
//     behaviour descriptor and conditions;
//   - ScenarioStepping (scenario_stepping.h): episodes, trials begun, sensed, acted, scored;
//   - ScenarioDisplay (scenario_display.h): the scene, the physics state and what to draw;
//   - ScenarioRecording (scenario_recording.h): the trace and the full recorded state.
// A caller that needs one concern can take that interface alone.
#pragma once

#include <string>
#include <vector>

#include "src/eval/scenario_display.h"
#include "src/eval/scenario_recording.h"
#include "src/eval/scenario_stepping.h"
#include "src/evolution/descriptor.h"
#include "src/evolution/genome.h"

namespace swarmsense {

class Scenario : public ScenarioStepping, public ScenarioDisplay, public ScenarioRecording {
 public:
  ~Scenario() override = default;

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
};

}  // namespace swarmsense
