// The thesis' elitist genetic algorithm (SPEC section 2).
//
// Each generation: every genome is evaluated on the same S sample seeds; genomes are ranked
// by mean fitness (ties broken by index); the top `elites` survive unchanged and parent the
// rest round-robin (child c has parent c % elites); a child is a copy of its parent where
// each gene, with probability `mutation_rate`, gets N(0, mutation_sd) added, then is clamped
// to [-gene_limit, gene_limit]. No crossover. Elites are re-evaluated on new samples.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "src/evolution/evolution_config.h"
#include "src/evolution/genome.h"
#include "src/evolution/optimizer.h"

namespace swarmsense {

// Generation 0: `population` genomes of `length` genes, from the run's master seed.
std::vector<Genome> InitialPopulation(const EvolutionConfig& config, int length, uint64_t seed);

// Indices of `fitness` sorted from best to worst; equal fitness keeps the lower index first.
std::vector<int> RankByFitness(std::span<const double> fitness);

// The next generation: elites (best first) followed by their mutated children.
std::vector<Genome> NextGeneration(const std::vector<Genome>& population,
                                   std::span<const int> ranking, const EvolutionConfig& config,
                                   uint64_t seed, int generation);

// Mutates one genome in place with `rng_seed`, as described above; returns genes changed.
int Mutate(Genome& genome, const EvolutionConfig& config, uint64_t rng_seed);

// The GA as an Optimizer (`evolution.algorithm: ga`): its population is its whole state.
class GeneticAlgorithm : public Optimizer {
 public:
  GeneticAlgorithm(const EvolutionConfig& config, int length, uint64_t seed);
  const std::vector<Genome>& Population() const override { return population_; }
  void Tell(int generation, std::span<const double> fitness,
            std::span<const Descriptor> descriptors) override;
  std::string State() const override { return ""; }
  void Restore(int generation, std::vector<Genome> population, const std::string& state,
               const std::string& where) override;

 private:
  EvolutionConfig config_;
  uint64_t seed_;
  std::vector<Genome> population_;
};

}  // namespace swarmsense
