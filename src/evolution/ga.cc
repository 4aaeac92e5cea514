#include "src/evolution/ga.h"

#include <algorithm>
#include <numeric>

#include "src/core/input_error.h"
#include "src/core/rng.h"

namespace swarmsense {

static double Clamp(double x, double limit) { return std::min(limit, std::max(-limit, x)); }

std::vector<Genome> InitialPopulation(const EvolutionConfig& config, int length, uint64_t seed) {
  std::vector<Genome> population(config.population, Genome(length));
  for (int g = 0; g < config.population; ++g) {
    // one stream per genome, so the population does not depend on evaluation order
    Rng rng(DeriveSeed(seed, RngPurpose::kInitialGenome, {static_cast<uint64_t>(g)}));
    for (double& gene : population[g])
      gene = Clamp(rng.Normal() * config.initial_sd, config.gene_limit);
  }
  return population;
}

std::vector<int> RankByFitness(std::span<const double> fitness) {
  std::vector<int> order(fitness.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&fitness](int a, int b) { return fitness[a] > fitness[b]; });
  return order;
}

int Mutate(Genome& genome, const EvolutionConfig& config, uint64_t rng_seed) {
  Rng rng(rng_seed);
  int changed = 0;
  for (double& gene : genome) {
    // draw both numbers for every gene, so streams stay aligned whatever happens
    const bool mutate = rng.Uniform() < config.mutation_rate;
    const double noise = rng.Normal() * config.mutation_sd;
    if (!mutate) continue;
    gene = Clamp(gene + noise, config.gene_limit);
    ++changed;
  }
  return changed;
}

std::vector<Genome> NextGeneration(const std::vector<Genome>& population,
                                   std::span<const int> ranking, const EvolutionConfig& config,
                                   uint64_t seed, int generation) {
  std::vector<Genome> next;
  next.reserve(config.population);
  // elites, best first, unchanged
  for (int e = 0; e < config.elites; ++e) next.push_back(population[ranking[e]]);
  // children assigned to the elites round-robin
  for (int c = 0; next.size() < static_cast<size_t>(config.population); ++c) {
    Genome child = population[ranking[c % config.elites]];
    Mutate(child, config,
           DeriveSeed(seed, RngPurpose::kMutation,
                      {static_cast<uint64_t>(generation), static_cast<uint64_t>(c)}));
    next.push_back(std::move(child));
  }
  return next;
}

GeneticAlgorithm::GeneticAlgorithm(const EvolutionConfig& config, int length, uint64_t seed)
    : config_(config), seed_(seed), population_(InitialPopulation(config, length, seed)) {}

void GeneticAlgorithm::Tell(int generation, std::span<const double> fitness,
                            std::span<const Descriptor> /*descriptors*/) {
  population_ = NextGeneration(population_, RankByFitness(fitness), config_, seed_, generation);
}

void GeneticAlgorithm::Restore(int /*generation*/, std::vector<Genome> population,
                               const std::string& state, const std::string& where) {
  if (!state.empty())
    throw InputError(where + ": corrupt checkpoint: the GA keeps no optimizer state");
  population_ = std::move(population);
}

}  // namespace swarmsense
