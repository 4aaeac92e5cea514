// `swarmsense scenarios [--json]`: the scenario table (scenarios/registry.h), for a person and
// for the report (report/scenario_table.py).
#pragma once

#include <string>

#include "src/cli/cli_args.h"

namespace swarmsense {

// Per scenario "name: fidelity, fidelity" and its description on the next line, indented.
std::string ScenariosText();

// The table as one JSON array, a line per scenario:
// {"name":..., "description":..., "fidelities":[...], "fitness_unit":..., "task_term":...}.
std::string ScenariosJson();

// Prints ScenariosText(), or ScenariosJson() with --json.
int CommandScenarios(const CliArgs& args);

}  // namespace swarmsense
