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

#include "src/evolution/genome.h"

namespace swarmsense {

struct EvolutionConfig {
  int population = 100;         // genomes per generation
  int elites = 5;               // survivors that parent the next generation
  int generations = 1000;       // generations of a run
  int samples = 10;             // trials per genome per generation
  double mutation_rate = 0.1;   // probability that a gene is mutated
  double mutation_sd = 1.0;     // sd of the Gaussian added to a mutated gene
  double initial_sd = 2.0;      // generation 0: genes ~ N(0, 1) * initial_sd
  double gene_limit = 10.0;     // every gene lives in [-gene_limit, gene_limit]
};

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

}  // namespace swarmsense
