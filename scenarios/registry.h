// The scenarios swarmsense knows, by the name a config's `scenario:` key gives.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "src/config/config_node.h"
#include "src/eval/scenario.h"

namespace swarmsense {

// Names accepted by MakeScenario.
std::vector<std::string> ScenarioNames();

// Reads the scenario's keys from `root` and compiles its world.
std::unique_ptr<Scenario> MakeScenario(const std::string& name, ConfigNode& root);

}  // namespace swarmsense
