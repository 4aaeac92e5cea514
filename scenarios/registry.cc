#include "scenarios/registry.h"

#include "scenarios/foraging/foraging_scenario.h"
#include "scenarios/intruder/intruder_scenario.h"
#include "scenarios/nest_foraging/nest_foraging_scenario.h"
#include "scenarios/predator_prey/predator_prey_scenario.h"
#include "src/core/input_error.h"

namespace swarmsense {

std::vector<std::string> ScenarioNames() {
  return {"foraging", "predator_prey", "nest_foraging", "intruder"};
}

std::vector<std::string> ScenarioFidelities(const std::string& name) {
  return name == "intruder" ? IntruderFidelities() : FidelityNames();
}

std::unique_ptr<Scenario> MakeScenario(const std::string& name, ConfigNode& root) {
  if (name == "foraging") return std::make_unique<ForagingScenario>(ReadForagingConfig(root));
  if (name == "predator_prey")
    return std::make_unique<PredatorPreyScenario>(ReadPredatorPreyConfig(root));
  if (name == "nest_foraging")
    return std::make_unique<NestForagingScenario>(ReadNestForagingConfig(root));
  if (name == "intruder") return std::make_unique<IntruderScenario>(ReadIntruderConfig(root));
  throw InputError("unknown scenario '" + name + "'");
}

}  // namespace swarmsense
