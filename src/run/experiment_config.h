// An experiment: the keys every config shares (scenario, seed, threads, evolution) plus the
// scenario it compiles into.
//
//   scenario: foraging        # which task (scenarios/<task>/)
//   seed: 1                   # master seed of every random stream
//   threads: 0                # worker threads, 0 = all (results do not depend on it)
//   evolution: {algorithm: ga, population: 100, elites: 5, generations: 1000, samples: 10,
//               mutation_rate: 0.1, mutation_sd: 1, initial_sd: 2, gene_limit: 10}
//                             # keys per algorithm: src/evolution/evolution_config.h
//   ...                       # the scenario's own keys (see its README)
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "src/config/config_node.h"
#include "src/eval/scenario.h"
#include "src/evolution/ga.h"

namespace swarmsense {

// Builds a scenario from the config's root map (it reads its own keys).
using ScenarioFactory =
    std::function<std::unique_ptr<Scenario>(const std::string& name, ConfigNode& root)>;

// A "key.path" = value applied on top of the file (a command-line flag, a campaign setup).
struct ConfigOverride {
  std::string key;          // "evolution.population"
  std::string value;        // "4"
  std::string origin = "";  // what set it, for messages ("--population 4"); "": the command line
  // the same key set to the same value, whatever set it
  bool operator==(const ConfigOverride& o) const { return key == o.key && value == o.value; }
};
using ConfigOverrides = std::vector<ConfigOverride>;

struct Experiment {
  std::string source;  // the config file it came from
  std::string scenario_name;
  uint64_t seed = 1;
  int threads = 0;
  EvolutionConfig evolution;
  std::unique_ptr<Scenario> scenario;  // the task in the config's physics
  // under evolution.pseudo_realities: the pool of realities evolution's trials run in
  // (src/eval/reality_pool.h); null otherwise
  std::unique_ptr<Scenario> evolution_scenario;
  YAML::Node effective;  // every key with defaults filled in

  // What evolution's trials run in: the pool, else the scenario. Post-evaluation, replays,
  // renders and transfer cards use `scenario`, the config's own physics.
  const Scenario& EvolutionScenario() const {
    return evolution_scenario ? *evolution_scenario : *scenario;
  }
};

// Reads, validates and compiles an experiment. `scenario_names` lists the names the factory
// knows (for the error on an unknown one). Throws InputError on any bad input.
Experiment LoadExperiment(const std::string& path, const ConfigOverrides& overrides,
                          const std::vector<std::string>& scenario_names,
                          const ScenarioFactory& factory);

}  // namespace swarmsense
