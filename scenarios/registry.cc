#include "scenarios/registry.h"

#include "scenarios/foraging/foraging_scenario.h"
#include "src/core/input_error.h"

namespace swarmsense {

std::vector<std::string> ScenarioNames() { return {"foraging"}; }

std::unique_ptr<Scenario> MakeScenario(const std::string& name, ConfigNode& root) {
  if (name == "foraging") return std::make_unique<ForagingScenario>(ReadForagingConfig(root));
  throw InputError("unknown scenario '" + name + "'");
}

}  // namespace swarmsense
