// MAP-Elites: Mouret & Clune, "Illuminating search spaces by mapping elites"
// (arXiv:1504.04909, 2015), maximising fitness in every cell of a descriptor grid.
//
// The archive is a grid over the scenario's descriptor axes (evolution.grid cells per axis,
// default 10 x 10); a cell keeps the fittest genome whose descriptor fell in it. Generation 0
// is the GA's random generation 0; every later genome k of generation g is a copy of an
// archive elite picked uniformly (Rng DeriveSeed(seed, kArchive, {g, k}), over the occupied
// cells in index order) mutated as the GA mutates (gene rate mutation_rate, N(0, mutation_sd),
// clamped). Tell places the genomes in order 0..population-1: a genome takes its cell when it
// is empty or when the genome is strictly fitter. The archive is the checkpointed state and
// archive.csv in the run folder.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "src/evolution/optimizer.h"

namespace swarmsense {

// Cell of `descriptor` in a grid of grid[a] cells per axis over [lo, hi] (values outside are
// put in the edge cells); row-major, the first axis slowest.
int GridCell(const Descriptor& descriptor, const std::vector<DescriptorAxis>& axes,
             const std::vector<int>& grid);

class MapElites : public Optimizer {
 public:
  MapElites(const EvolutionConfig& config, int length, uint64_t seed,
            const std::vector<DescriptorAxis>& axes);

  const std::vector<Genome>& Population() const override { return population_; }
  void Tell(int generation, std::span<const double> fitness,
            std::span<const Descriptor> descriptors) override;
  bool WantsDescriptors() const override { return true; }
  std::string ArchiveCsv() const override;
  std::string State() const override;
  void Restore(int generation, std::vector<Genome> population, const std::string& state,
               const std::string& where) override;

  struct Elite {
    double fitness = 0;
    Descriptor descriptor;
    Genome genome;
  };
  const std::map<int, Elite>& archive() const { return archive_; }

 private:
  void Breed(int generation);  // the population of `generation` (> 0) from the archive

  EvolutionConfig config_;
  int n_;
  uint64_t seed_;
  std::vector<DescriptorAxis> axes_;
  std::map<int, Elite> archive_;  // cell -> its elite
  std::vector<Genome> population_;
};

}  // namespace swarmsense
