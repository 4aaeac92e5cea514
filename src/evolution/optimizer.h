// What the run loop needs of a search algorithm: ask for a population, tell it fitnesses, and
// keep its state in the checkpoint.
//
// Generation g: Population() is evaluated (every gene within [-gene_limit, gene_limit]); Tell
// gives the genomes' mean fitnesses (and, for algorithms that ask for them, behaviour
// descriptors) and breeds generation g + 1. Everything random derives from the run's master
// seed and (generation, index) through src/core/rng.h, so the state after Tell is a function
// of the config, the seed and the fitnesses alone: never of threads, ranks or timing.
//
// State() is text that, with the population, restores the optimizer exactly (Restore); it is
// written into the checkpoint after the population ("" for the GA, whose population is its
// whole state, so the GA's checkpoint is unchanged).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "src/evolution/descriptor.h"
#include "src/evolution/evolution_config.h"
#include "src/evolution/genome.h"

namespace swarmsense {

class Optimizer {
 public:
  virtual ~Optimizer() = default;

  // The genomes of the current generation, to be evaluated.
  virtual const std::vector<Genome>& Population() const = 0;
  // The fitness (and descriptor, when WantsDescriptors) of each genome of Population() in
  // generation `generation`; breeds the next generation.
  virtual void Tell(int generation, std::span<const double> fitness,
                    std::span<const Descriptor> descriptors) = 0;
  // Whether Tell needs behaviour descriptors.
  virtual bool WantsDescriptors() const { return false; }
  // The archive as CSV for the run folder (archive.csv), "" when it keeps none.
  virtual std::string ArchiveCsv() const { return ""; }
  // The state beyond the population as text lines ("" when the population is all).
  virtual std::string State() const = 0;
  // Continues from generation `generation` with `population` and `state` as written by
  // Population() and State(); throws InputError naming `where` when they do not fit.
  virtual void Restore(int generation, std::vector<Genome> population, const std::string& state,
                       const std::string& where) = 0;
};

// The optimizer `config.algorithm` names, at generation 0, for genomes of `length` genes;
// `axes` are the scenario's descriptor axes (needed by map_elites and novelty).
std::unique_ptr<Optimizer> MakeOptimizer(const EvolutionConfig& config, int length, uint64_t seed,
                                         const std::vector<DescriptorAxis>& axes = {});

// Whether `algorithm` needs the scenario's behaviour descriptor.
bool NeedsDescriptor(const std::string& algorithm);

}  // namespace swarmsense
