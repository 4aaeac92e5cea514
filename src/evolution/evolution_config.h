// The `evolution:` section of a config: the shared keys and each algorithm's own.
//
//   evolution: {algorithm: ga, population: 100, generations: 1000, samples: 10,
//               initial_sd: 2, gene_limit: 10,             # every algorithm
//               elites: 5, mutation_rate: 0.1, mutation_sd: 1,   # ga only
//               pseudo_realities: 16, reality_seed: 2}            # optional, every algorithm
//
// A key that does not belong to the chosen algorithm is refused (src/run/experiment_config.cc).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarmsense {

// OpenAI-ES (Salimans et al. 2017) hyper-parameters; defaults from their paper and code.
struct OpenAiEsConfig {
  double noise_sd = 0.02;       // sigma of the perturbations
  double learning_rate = 0.01;  // Adam's (or SGD's) step size
  bool adam = true;             // Adam (beta 0.9, 0.999) or SGD with momentum
  double momentum = 0.9;        // SGD only
  double weight_decay = 0.005;  // L2 coefficient added to the gradient
};

// MAP-Elites (Mouret & Clune 2015): cells per descriptor axis.
struct MapElitesConfig {
  std::vector<int> grid = {10, 10};
};

// Novelty search (Lehman & Stanley 2011) on the GA's breeding.
struct NoveltyConfig {
  int k = 15;                      // nearest neighbours of the novelty score
  int archive_per_generation = 6;  // genomes added to the archive at random each generation
  double fitness_weight = 0;       // score = (1 - w) novelty + w fitness, both min-max scaled
};

struct EvolutionConfig {
  std::string algorithm = "ga";  // one of EvolutionAlgorithms()
  int population = 100;          // genomes per generation
  int elites = 5;                // ga, novelty: survivors that parent the next generation
  int generations = 1000;        // generations of a run
  int samples = 10;              // trials per genome per generation
  double mutation_rate = 0.1;    // ga, map_elites, novelty: probability a gene is mutated
  double mutation_sd = 1.0;      // ga, map_elites, novelty: sd of the Gaussian added to it
  double initial_sd = 2.0;       // generation 0: genes ~ N(0, 1) * initial_sd (CMA-ES: sigma_0)
  double gene_limit = 10.0;      // every evaluated gene lives in [-gene_limit, gene_limit]
  OpenAiEsConfig openai_es;
  MapElitesConfig map_elites;
  NoveltyConfig novelty;
  // evolution across pseudo-realities (src/eval/reality_pool.h): each trial runs in one of
  // `pseudo_realities` realities drawn from `reality_seed`; 0: the model's own physics
  int pseudo_realities = 0;
  uint64_t reality_seed = 2;  // transfer-card's default draws from 1, so its realities differ
  std::string where_algorithm, where_grid;  // "file:line: key" of those keys, for messages
};

// The most realities `evolution.pseudo_realities` takes (each is a compiled scenario).
inline constexpr int kMaxPoolRealities = 100;

// The names `evolution.algorithm` accepts.
inline std::vector<std::string> EvolutionAlgorithms() {
  return {"ga", "cmaes", "sep_cmaes", "openai_es", "map_elites", "novelty"};
}

}  // namespace swarmsense
