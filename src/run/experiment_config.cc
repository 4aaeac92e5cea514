#include "src/run/experiment_config.h"

#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/eval/reality_pool.h"
#include "src/evolution/checkpoint.h"
#include "src/evolution/cmaes.h"
#include "src/evolution/optimizer.h"
#include "src/physics/diff_drive.h"
#include "src/physics/pseudo_reality.h"

namespace swarmsense {

// `elites`, below the population: the message says where the population came from (a flag, a
// line).
static void ReadElites(ConfigNode& node, EvolutionConfig& c) {
  c.elites = static_cast<int>(node.Integer("elites", c.elites, 1, 100000));
  if (c.elites >= c.population)
    node.Fail("elites", "must be less than evolution.population (" + std::to_string(c.population) +
                            ", " + node.Origin("population") + "), got " +
                            std::to_string(c.elites) +
                            (node.Has("elites") ? "" : " (the default)"));
}

// The GA's own keys, in the order they were read before there were other algorithms.
static void ReadGa(ConfigNode& node, EvolutionConfig& c) {
  c.population = static_cast<int>(node.Integer("population", c.population, 2, 100000));
  ReadElites(node, c);
  c.generations = static_cast<int>(node.Integer("generations", c.generations, 1, 10000000));
  c.samples = static_cast<int>(node.Integer("samples", c.samples, 1, 100000));
  c.mutation_rate = node.Number("mutation_rate", c.mutation_rate, 0, 1);
  c.mutation_sd = node.Number("mutation_sd", c.mutation_sd, 0, 100);
  c.initial_sd = node.Number("initial_sd", c.initial_sd, 0, 100);
  c.gene_limit = node.Number("gene_limit", c.gene_limit, 0.001, 1000);
}

// The keys every other algorithm shares; `population` absent stays 0 for CMA-ES (its default
// depends on the genome length, see LoadExperiment).
static void ReadShared(ConfigNode& node, EvolutionConfig& c, int default_population) {
  const int64_t lowest = node.Has("population") || default_population > 0 ? 2 : 0;
  c.population = static_cast<int>(node.Integer("population", default_population, lowest, 100000));
  c.generations = static_cast<int>(node.Integer("generations", c.generations, 1, 10000000));
  c.samples = static_cast<int>(node.Integer("samples", c.samples, 1, 100000));
  c.initial_sd = node.Number("initial_sd", c.initial_sd, 1e-6, 100);
  c.gene_limit = node.Number("gene_limit", c.gene_limit, 0.001, 1000);
}

// OpenAI-ES: an even population (mirrored pairs) and its step rule.
static void ReadOpenAiEs(ConfigNode& node, EvolutionConfig& c) {
  ReadShared(node, c, 100);
  if (c.population % 2 != 0)
    throw InputError(node.Where("population") +
                     ": must be even for openai_es (mirrored pairs), got " +
                     std::to_string(c.population));
  OpenAiEsConfig& o = c.openai_es;
  o.noise_sd = node.Number("noise_sd", o.noise_sd, 1e-9, 100);
  o.learning_rate = node.Number("learning_rate", o.learning_rate, 1e-9, 100);
  o.adam = node.Choice("optimizer", "adam", {"adam", "sgd"}) == "adam";
  o.momentum = node.Number("momentum", o.momentum, 0, 0.999);
  o.weight_decay = node.Number("weight_decay", o.weight_decay, 0, 1);
}

// MAP-Elites: the GA's mutation, and the grid's cells per descriptor axis.
static void ReadMapElites(ConfigNode& node, EvolutionConfig& c) {
  ReadShared(node, c, 100);
  c.mutation_rate = node.Number("mutation_rate", c.mutation_rate, 0, 1);
  c.mutation_sd = node.Number("mutation_sd", c.mutation_sd, 0, 100);
  c.where_grid = node.Where("grid");
  c.map_elites.grid.clear();
  for (int64_t cells : node.IntegerList("grid", {10, 10}, 1, 1000))
    c.map_elites.grid.push_back(static_cast<int>(cells));
}

// Novelty search: the GA's breeding keys and the novelty score's.
static void ReadNovelty(ConfigNode& node, EvolutionConfig& c) {
  ReadShared(node, c, 100);
  ReadElites(node, c);
  c.mutation_rate = node.Number("mutation_rate", c.mutation_rate, 0, 1);
  c.mutation_sd = node.Number("mutation_sd", c.mutation_sd, 0, 100);
  NoveltyConfig& n = c.novelty;
  n.k = static_cast<int>(node.Integer("k", n.k, 1, 100000));
  n.archive_per_generation = static_cast<int>(
      node.Integer("archive_per_generation", n.archive_per_generation, 0, c.population));
  n.fitness_weight = node.Number("fitness_weight", n.fitness_weight, 0, 1);
}

// Evolution across pseudo-realities, read only when given (a config without the keys is
// recorded as before).
static void ReadRealityPool(ConfigNode& node, EvolutionConfig& c) {
  if (!node.Has("pseudo_realities") && !node.Has("reality_seed")) return;
  if (!node.Has("pseudo_realities"))
    node.Fail("reality_seed",
              "draws the realities of evolution.pseudo_realities, which is not "
              "given (0 to " +
                  std::to_string(kMaxPoolRealities) + ")");
  c.pseudo_realities = static_cast<int>(node.Integer("pseudo_realities", 0, 0, kMaxPoolRealities));
  c.reality_seed = static_cast<uint64_t>(node.Integer("reality_seed", 2, 0, INT64_MAX));
}

// The scenario evolution runs in under evolution.pseudo_realities K: the config under reality
// k of evolution.reality_seed (drawn as transfer-card draws its own), each loaded whole.
static std::unique_ptr<Scenario> BuildRealityPool(const Experiment& e,
                                                  const ConfigOverrides& overrides,
                                                  const std::vector<std::string>& scenario_names,
                                                  const ScenarioFactory& factory) {
  const Fidelity fidelity =
      FidelityFromName(e.effective["fidelity"].as<std::string>(), e.source + ": fidelity");
  std::vector<std::unique_ptr<Scenario>> realities;
  for (int k = 0; k < e.evolution.pseudo_realities; ++k) {
    const DrawnReality drawn = DrawPseudoReality(e.evolution.reality_seed, k, fidelity);
    ConfigOverrides with = overrides;
    with.push_back({"evolution.pseudo_realities", "0", "evolution.pseudo_realities (the pool)"});
    for (const auto& [key, value] : RealityOverrides(drawn))
      with.push_back({key, value, "evolution.pseudo_realities (" + drawn.name + ")"});
    realities.push_back(LoadExperiment(e.source, with, scenario_names, factory).scenario);
  }
  return std::make_unique<RealityPool>(std::move(realities));
}

// The `evolution:` section: the algorithm, then the keys that belong to it (any other key is
// refused by Finish, which lists the ones allowed).
static EvolutionConfig ReadEvolution(ConfigNode node) {
  EvolutionConfig c;
  c.algorithm = node.Choice("algorithm", c.algorithm, EvolutionAlgorithms());
  c.where_algorithm = node.Where("algorithm");
  if (c.algorithm == "ga") ReadGa(node, c);
  if (c.algorithm == "cmaes" || c.algorithm == "sep_cmaes") ReadShared(node, c, 0);
  if (c.algorithm == "openai_es") ReadOpenAiEs(node, c);
  if (c.algorithm == "map_elites") ReadMapElites(node, c);
  if (c.algorithm == "novelty") ReadNovelty(node, c);
  ReadRealityPool(node, c);
  return c;
}

// root.Finish(), with an evolution key the algorithm does not take blamed on the flag that chose
// the algorithm (`--algorithm cmaes` beside the GA's elites: in the file).
static void FinishSayingTheAlgorithm(ConfigNode& root, const EvolutionConfig& c) {
  try {
    root.Finish();
  } catch (const InputError& error) {
    const std::string what = error.what();
    const std::string origin = root.Child("evolution").Origin("algorithm");
    if (what.find(": unknown key 'evolution.") == std::string::npos ||
        origin.rfind("set by", 0) != 0)
      throw;
    throw InputError(what + " (the keys of evolution.algorithm " + c.algorithm + ", " + origin +
                     ")");
  }
}

// The scenario has a descriptor, and MAP-Elites' grid one size per axis.
static void RequireDescriptor(const Experiment& e) {
  const std::vector<DescriptorAxis> axes = e.scenario->DescriptorAxes();
  if (axes.empty())
    throw InputError(e.evolution.where_algorithm + ": " + e.evolution.algorithm +
                     " needs a behaviour descriptor, which scenario '" + e.scenario_name +
                     "' does not define (foraging does: mean_range, mean_opening_deg)");
  if (e.evolution.algorithm == "map_elites" && e.evolution.map_elites.grid.size() != axes.size())
    throw InputError(e.evolution.where_grid + ": must list " + std::to_string(axes.size()) +
                     " cell counts, one per descriptor axis of " + e.scenario_name + ", got " +
                     std::to_string(e.evolution.map_elites.grid.size()));
}

// What cannot work is refused before the first generation: a full CMA-ES whose covariance takes
// too long to decompose (and to leave for a signal), a run whose checkpoint could not be read
// back.
static void RequireFeasibleRun(const Experiment& e) {
  const int genes = e.scenario->GenomeLength();
  if (e.evolution.algorithm == "cmaes" && genes > kMaxFullCmaesGenes)
    throw InputError(e.evolution.where_algorithm + ": full CMA-ES keeps a " +
                     std::to_string(genes) + " x " + std::to_string(genes) +
                     " covariance and decomposes it every generation; it takes at most " +
                     std::to_string(kMaxFullCmaesGenes) + " genes, the genome has " +
                     std::to_string(genes) +
                     "; use sep_cmaes (a diagonal covariance) or fewer "
                     "genes (controller.hidden)");
  const size_t bytes =
      CheckpointBytesBound(e.evolution, genes, e.scenario->DescriptorAxes().size());
  if (bytes > kMaxInputFileBytes)
    throw InputError(e.source + ": a run of " + std::to_string(e.evolution.population) +
                     " genomes of " + std::to_string(genes) + " genes over " +
                     std::to_string(e.evolution.generations) + " generations (" +
                     e.evolution.algorithm + ") could write a checkpoint of up to " +
                     std::to_string(bytes >> 20) + " MiB, above the " +
                     std::to_string(kMaxInputFileBytes >> 20) +
                     " MiB a checkpoint is read back at; use fewer genes (controller.hidden, "
                     "sensors.profile_genomes: shared), genomes or generations");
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
  FinishSayingTheAlgorithm(root, e.evolution);
  e.effective = root.Effective();
  // MAP-Elites and novelty search need the scenario's behaviour descriptor
  if (NeedsDescriptor(e.evolution.algorithm)) RequireDescriptor(e);
  // CMA-ES without a population: Hansen's default for the genome length, recorded
  if (e.evolution.population == 0) {
    e.evolution.population = CmaesDefaultPopulation(e.scenario->GenomeLength());
    e.effective["evolution"]["population"] = std::to_string(e.evolution.population);
  }
  RequireFeasibleRun(e);
  // evolution across pseudo-realities: the pool its trials run in
  if (e.evolution.pseudo_realities > 0)
    e.evolution_scenario = BuildRealityPool(e, overrides, scenario_names, factory);
  return e;
}

}  // namespace swarmsense
