#include "src/cli/scenarios_command.h"

#include <iostream>

#include "scenarios/registry.h"
#include "src/core/json_text.h"

namespace swarmsense {

namespace {

// "a, b, c".
std::string Joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : ", ") + word;
  return text;
}

}  // namespace

std::string ScenariosText() {
  std::string text;
  for (const ScenarioRow& row : ScenarioTable())
    text += row.name + ": " + Joined(row.fidelities) + "\n  " + row.description + "\n";
  return text;
}

std::string ScenariosJson() {
  std::string json = "[";
  for (const ScenarioRow& row : ScenarioTable()) {
    json += json.size() > 1 ? ",\n " : "";
    json += "{\"name\":" + Json(row.name) + ",\"description\":" + Json(row.description) +
            ",\"fidelities\":" + Json(row.fidelities) +
            ",\"fitness_unit\":" + Json(row.fitness_unit) +
            ",\"task_term\":" + Json(row.task_term) + "}";
  }
  return json + "]\n";
}

int CommandScenarios(const CliArgs& args) {
  args.Check({"json"}, 0, 0);
  std::cout << (args.Has("json") ? ScenariosJson() : ScenariosText());
  return 0;
}

}  // namespace swarmsense
