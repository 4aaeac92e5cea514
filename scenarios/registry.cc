#include "scenarios/registry.h"

#include "scenarios/foraging/foraging_scenario.h"
#include "scenarios/intruder/intruder_scenario.h"
#include "scenarios/nest_foraging/nest_foraging_scenario.h"
#include "scenarios/predator_prey/predator_prey_episode.h"
#include "scenarios/predator_prey/predator_prey_scenario.h"
#include "src/core/input_error.h"

namespace swarmsense {

namespace {

// Appends each drive of `swarm` at `max_speed` (m/s), named "kind 0", "kind 1", ...
void AddSwarm(const std::vector<DiffDrive>& swarm, double max_speed, const std::string& kind,
              std::vector<DriveBody>* bodies) {
  for (size_t i = 0; i < swarm.size(); ++i)
    bodies->push_back({&swarm[i], max_speed, kind + " " + std::to_string(i)});
}

// Experiment A: the one robot.
std::vector<DriveBody> ForagingBodies(const Scenario& s, const Episode& /*episode*/) {
  const auto& f = static_cast<const ForagingScenario&>(s);
  return {{&f.world().robot, f.config().max_speed, "robot"}};
}

// Experiment B: the predators and preys of the episode's (robots, preys) combination.
std::vector<DriveBody> PredatorPreyBodies(const Scenario& s, const Episode& episode) {
  const auto& p = static_cast<const PredatorPreyScenario&>(s);
  const PredatorPreyVariant& v =
      p.world().variants[static_cast<const PredatorPreyEpisode&>(episode).variant];
  std::vector<DriveBody> bodies;
  AddSwarm(v.predators, p.config().predator_speed, "predator", &bodies);
  AddSwarm(v.preys, p.config().prey_speed, "prey", &bodies);
  return bodies;
}

// Experiment C: the robots.
std::vector<DriveBody> NestForagingBodies(const Scenario& s, const Episode& /*episode*/) {
  const auto& n = static_cast<const NestForagingScenario&>(s);
  std::vector<DriveBody> bodies;
  AddSwarm(n.world().robots, n.config().max_speed, "robot", &bodies);
  return bodies;
}

// The intruder task: the drones and the intruder, which steers with set-points
// cruise * (1 -+ turn / 2), so at most kIntruderTurnSpeedUp x its cruise.
std::vector<DriveBody> IntruderBodies(const Scenario& s, const Episode& /*episode*/) {
  const auto& t = static_cast<const IntruderScenario&>(s);
  std::vector<DriveBody> bodies;
  AddSwarm(t.world().drones, t.config().drone_speed, "drone", &bodies);
  bodies.push_back(
      {&t.world().intruder, kIntruderTurnSpeedUp * t.config().intruder_speed, "intruder"});
  return bodies;
}

// A row's factory: the scenario `S` on the config its reader `read` makes of the root.
template <typename S, auto read>
std::unique_ptr<Scenario> Make(ConfigNode& root) {
  return std::make_unique<S>(read(root));
}

}  // namespace

const std::vector<ScenarioRow>& ScenarioTable() {
  static const std::vector<ScenarioRow> table = {
      {"foraging",
       "experiment A (ch. 3): a robot forages preys with fixed, genome or dynamic sensors",
       FidelityNames(), "preys consumed + bootstrap", "preys",
       Make<ForagingScenario, ReadForagingConfig>, ForagingBodies},
      {"predator_prey",
       "experiment B (ch. 4.2): predators catch preys with collective, onboard or ideal sensors",
       FidelityNames(), "preys per robot + bootstrap", "preys",
       Make<PredatorPreyScenario, ReadPredatorPreyConfig>, PredatorPreyBodies},
      {"nest_foraging",
       "experiment C (ch. 4.3): robots forage clusters into a nest, sharing memories",
       FidelityNames(), "units foraged + bootstrap", "foraged",
       Make<NestForagingScenario, ReadNestForagingConfig>, NestForagingBodies},
      {"intruder",
       "ch. 5: aquatic drones follow an intruder boat with onboard or collective sensors",
       IntruderFidelities(), "", "", Make<IntruderScenario, ReadIntruderConfig>, IntruderBodies},
  };
  return table;
}

const ScenarioRow& FindScenarioRow(const std::string& name) {
  for (const ScenarioRow& row : ScenarioTable())
    if (row.name == name) return row;
  throw InputError("unknown scenario '" + name + "'");
}

std::vector<std::string> ScenarioNames() {
  std::vector<std::string> names;
  for (const ScenarioRow& row : ScenarioTable()) names.push_back(row.name);
  return names;
}

std::string JoinedScenarioNames() {
  std::string text;
  for (const ScenarioRow& row : ScenarioTable()) text += (text.empty() ? "" : ", ") + row.name;
  return text;
}

std::vector<std::string> ScenarioFidelities(const std::string& name) {
  return FindScenarioRow(name).fidelities;
}

std::unique_ptr<Scenario> MakeScenario(const std::string& name, ConfigNode& root) {
  return FindScenarioRow(name).make(root);
}

}  // namespace swarmsense
