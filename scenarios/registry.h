// The scenarios swarmsense knows: one row each, by the name a config's `scenario:` key gives.
// Everything that lists scenarios reads this table: the config reader (which names are
// allowed, which factory compiles a world), `swarmsense help` and `swarmsense scenarios`, the
// report's per-scenario labels (through `swarmsense scenarios --json`) and the tests that run
// every scenario. A new scenario is its folder, its configs in configs/<name>/ and one row.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "src/config/config_node.h"
#include "src/eval/scenario.h"
#include "src/physics/diff_drive.h"

namespace swarmsense {

// A body of an episode's scene that drives on two wheels (or thrusters), with the fastest its
// set-points allow.
struct DriveBody {
  const DiffDrive* drive;
  double max_speed;  // m/s
  std::string name;  // "robot", "predator 3", "intruder"
};

// One scenario.
struct ScenarioRow {
  std::string name;                     // the config's `scenario:`; its configs: configs/<name>/
  std::string description;              // one line, as `swarmsense scenarios` prints it
  std::vector<std::string> fidelities;  // the fidelities it runs in (diff_drive.h's names)
  std::string fitness_unit;  // what the fitness counts, on the report's axes ("": not said)
  std::string task_term;     // the term of TermNames() the report shows beside the fitness, or ""
  // reads the scenario's keys from a config's root and compiles its world
  std::unique_ptr<Scenario> (*make)(ConfigNode& root);
  // every driven body of `episode`, an episode of a scenario this row made
  std::vector<DriveBody> (*drive_bodies)(const Scenario& scenario, const Episode& episode);
};

// Every scenario, in the order help and errors list them.
const std::vector<ScenarioRow>& ScenarioTable();

// The row named `name`; InputError "unknown scenario 'x'" if none is.
const ScenarioRow& FindScenarioRow(const std::string& name);

// The names of ScenarioTable(), in its order: those MakeScenario accepts.
std::vector<std::string> ScenarioNames();

// "foraging, predator_prey, nest_foraging, intruder": the names as `help` and errors list them.
std::string JoinedScenarioNames();

// The fidelities scenario `name` runs in, in their order.
std::vector<std::string> ScenarioFidelities(const std::string& name);

// Reads the scenario's keys from `root` and compiles its world.
std::unique_ptr<Scenario> MakeScenario(const std::string& name, ConfigNode& root);

}  // namespace swarmsense
