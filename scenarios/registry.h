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

// The fidelities scenario `name` runs in (src/physics/diff_drive.h's names), in their order.
std::vector<std::string> ScenarioFidelities(const std::string& name);

// Reads the scenario's keys from `root` and compiles its world.
std::unique_ptr<Scenario> MakeScenario(const std::string& name, ConfigNode& root);

}  // namespace swarmsense
