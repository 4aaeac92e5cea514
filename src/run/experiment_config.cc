#include "src/run/experiment_config.h"

#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

static EvolutionConfig ReadEvolution(ConfigNode node) {
  EvolutionConfig c;
  c.population = static_cast<int>(node.Integer("population", c.population, 2, 100000));
  // elites < population: the message says where the population came from (a flag, a line)
  c.elites = static_cast<int>(node.Integer("elites", c.elites, 1, 100000));
  if (c.elites >= c.population)
    node.Fail("elites", "must be less than evolution.population (" +
                            std::to_string(c.population) + ", " + node.Origin("population") +
                            "), got " + std::to_string(c.elites));
  c.generations = static_cast<int>(node.Integer("generations", c.generations, 1, 10000000));
  c.samples = static_cast<int>(node.Integer("samples", c.samples, 1, 100000));
  c.mutation_rate = node.Number("mutation_rate", c.mutation_rate, 0, 1);
  c.mutation_sd = node.Number("mutation_sd", c.mutation_sd, 0, 100);
  c.initial_sd = node.Number("initial_sd", c.initial_sd, 0, 100);
  c.gene_limit = node.Number("gene_limit", c.gene_limit, 0.001, 1000);
  return c;
}

Experiment LoadExperiment(const std::string& path, const ConfigOverrides& overrides,
                          const std::vector<std::string>& scenario_names,
                          const ScenarioFactory& factory) {
  // the file, then the command-line overrides on top
  YAML::Node document = ReadYamlFile(path, "config file");
  if (!document || document.IsNull()) document = YAML::Node(YAML::NodeType::Map);
  std::map<std::string, std::string> origins;
  for (const ConfigOverride& o : overrides) {
    SetYamlPath(document, o.key, o.value, path);
    origins[o.key] = o.origin;
  }
  ConfigNode root(document, path);
  root.SetOrigins(std::move(origins));
  // the shared keys
  Experiment e;
  e.source = path;
  e.scenario_name = root.Choice("scenario", "", scenario_names);
  e.seed = static_cast<uint64_t>(root.Integer("seed", 1, 0, INT64_MAX));
  e.threads = static_cast<int>(root.Integer("threads", 0, 0, 1024));
  e.evolution = ReadEvolution(root.Child("evolution"));
  // the scenario's own keys; then nothing may be left unread
  e.scenario = factory(e.scenario_name, root);
  root.Finish();
  e.effective = root.Effective();
  return e;
}

}  // namespace swarmsense
