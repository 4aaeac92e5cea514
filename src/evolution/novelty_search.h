// Novelty search: Lehman & Stanley, "Abandoning Objectives: Evolution Through the Search for
// Novelty Alone" (Evolutionary Computation 19(2), 2011), on the thesis' GA.
//
// A genome's novelty is the mean distance of its descriptor to its k = 15 nearest neighbours
// among the other genomes of its generation and the archive (descriptors scaled to [0, 1] per
// axis by the scenario's intervals, Euclidean). The archive grows by archive_per_generation
// (6) genomes of each generation picked at random (Rng DeriveSeed(seed, kArchive, {g})), the
// random addition Gomes, Mariano & Christensen found as good as a threshold ("Devising
// Effective Novelty Search Algorithms", GECCO 2015). The GA then breeds on the score
//   (1 - fitness_weight) novelty' + fitness_weight fitness'
// (primes: min-max scaled over the generation; fitness_weight 0 is pure novelty search), with
// its elites and mutation. The archive's descriptors are the checkpointed state.
#pragma once

#include <cstdint>
#include <vector>

#include "src/evolution/optimizer.h"

namespace swarmsense {

// Mean distance from points[i] to its k nearest among `points` (itself left out) and
// `archive`; fewer neighbours when there are fewer.
double NoveltyScore(size_t i, const std::vector<Descriptor>& points,
                    const std::vector<Descriptor>& archive, int k);

class NoveltySearch : public Optimizer {
 public:
  NoveltySearch(const EvolutionConfig& config, int length, uint64_t seed,
                const std::vector<DescriptorAxis>& axes);

  const std::vector<Genome>& Population() const override { return population_; }
  void Tell(int generation, std::span<const double> fitness,
            std::span<const Descriptor> descriptors) override;
  bool WantsDescriptors() const override { return true; }
  std::string State() const override;
  void Restore(int generation, std::vector<Genome> population, const std::string& state,
               const std::string& where) override;

  const std::vector<Descriptor>& archive() const { return archive_; }

 private:
  Descriptor Scaled(const Descriptor& d) const;  // to [0, 1] per axis

  EvolutionConfig config_;
  uint64_t seed_;
  std::vector<DescriptorAxis> axes_;
  std::vector<Descriptor> archive_;  // scaled descriptors
  std::vector<Genome> population_;
};

}  // namespace swarmsense
