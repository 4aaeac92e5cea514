#include "src/evolution/map_elites.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/rng.h"
#include "src/evolution/ga.h"
#include "src/evolution/state_text.h"

namespace swarmsense {

int GridCell(const Descriptor& descriptor, const std::vector<DescriptorAxis>& axes,
             const std::vector<int>& grid) {
  int cell = 0;
  for (size_t a = 0; a < axes.size(); ++a) {
    // the bin of this axis, the interval's ends in the edge bins
    const double x = (descriptor[a] - axes[a].lo) / (axes[a].hi - axes[a].lo);
    const int bin = std::isfinite(x)
                        ? std::clamp(static_cast<int>(std::floor(x * grid[a])), 0, grid[a] - 1)
                        : 0;
    cell = cell * grid[a] + bin;
  }
  return cell;
}

MapElites::MapElites(const EvolutionConfig& config, int length, uint64_t seed,
                     const std::vector<DescriptorAxis>& axes)
    : config_(config),
      n_(length),
      seed_(seed),
      axes_(axes),
      population_(InitialPopulation(config, length, seed)) {}

void MapElites::Breed(int generation) {
  // occupied cells in index order; each child picks one uniformly and mutates its elite
  std::vector<const Elite*> elites;
  for (const auto& [cell, elite] : archive_) elites.push_back(&elite);
  population_.clear();
  for (int k = 0; k < config_.population; ++k) {
    Rng rng(DeriveSeed(seed_, RngPurpose::kArchive,
                       {static_cast<uint64_t>(generation), static_cast<uint64_t>(k)}));
    Genome child = elites[rng.Below(elites.size())]->genome;
    Mutate(child, config_, rng.NextBits());
    population_.push_back(std::move(child));
  }
}

void MapElites::Tell(int generation, std::span<const double> fitness,
                     std::span<const Descriptor> descriptors) {
  if (descriptors.size() != population_.size() || fitness.size() != population_.size())
    throw std::logic_error("MAP-Elites: a fitness and a descriptor per genome are needed");
  // each genome in order takes its cell if empty or if strictly fitter than its elite
  for (size_t k = 0; k < population_.size(); ++k) {
    const int cell = GridCell(descriptors[k], axes_, config_.map_elites.grid);
    const auto it = archive_.find(cell);
    if (it != archive_.end() && !(fitness[k] > it->second.fitness)) continue;
    archive_[cell] = Elite{fitness[k], descriptors[k], population_[k]};
  }
  Breed(generation + 1);
}

std::string MapElites::ArchiveCsv() const {
  // one row per occupied cell: its bins, its elite's fitness and descriptor
  std::ostringstream out;
  out << "cell";
  for (const DescriptorAxis& axis : axes_) out << "," << axis.name << "_bin";
  out << ",fitness";
  for (const DescriptorAxis& axis : axes_) out << "," << axis.name;
  out << "\n";
  const std::vector<int>& grid = config_.map_elites.grid;
  for (const auto& [cell, elite] : archive_) {
    std::vector<int> bins(axes_.size());
    int rest = cell;
    for (size_t a = axes_.size(); a-- > 0;) {
      bins[a] = rest % grid[a];
      rest /= grid[a];
    }
    out << cell;
    for (int b : bins) out << "," << b;
    out << "," << ExactDouble(elite.fitness);
    for (double d : elite.descriptor) out << "," << ExactDouble(d);
    out << "\n";
  }
  return out.str();
}

std::string MapElites::State() const {
  // "cells N", then per cell: index, fitness, descriptor, genes
  StateWriter w;
  w.Value("cells", static_cast<double>(archive_.size()));
  for (const auto& [cell, elite] : archive_) {
    std::vector<double> row = {static_cast<double>(cell), elite.fitness};
    row.insert(row.end(), elite.descriptor.begin(), elite.descriptor.end());
    row.insert(row.end(), elite.genome.begin(), elite.genome.end());
    w.Values("cell", row);
  }
  return w.Text();
}

void MapElites::Restore(int generation, std::vector<Genome> population, const std::string& state,
                        const std::string& where) {
  archive_.clear();
  if (generation > 0 || !state.empty()) {
    StateReader r(state, where);
    int cells = 1;
    for (int g : config_.map_elites.grid) cells *= g;
    const double count = r.Value("cells");
    if (count != std::floor(count) || count < 0 || count > cells)
      r.Fail("cells must be a count in [0, " + std::to_string(cells) + "]");
    const size_t dims = axes_.size();
    for (int i = 0; i < static_cast<int>(count); ++i) {
      // a cell index in range, once, in increasing order; genes within the limit
      const std::vector<double> row = r.Values("cell", 2 + dims + n_);
      const int cell = static_cast<int>(row[0]);
      if (row[0] != cell || cell < 0 || cell >= cells || archive_.count(cell) ||
          (!archive_.empty() && cell < archive_.rbegin()->first))
        r.Fail("bad cell index");
      Elite elite{row[1], Descriptor(row.begin() + 2, row.begin() + 2 + dims),
                  Genome(row.begin() + 2 + dims, row.end())};
      for (double gene : elite.genome)
        if (std::fabs(gene) > config_.gene_limit) r.Fail("gene outside the gene_limit");
      archive_[cell] = std::move(elite);
    }
    r.Finish();
    if (generation > 0 && archive_.empty()) r.Fail("an empty archive after generation 0");
  }
  // the population follows from the archive and the seed
  if (generation > 0)
    Breed(generation);
  else
    population_ = InitialPopulation(config_, n_, seed_);
  if (population != population_)
    throw InputError(where +
                     ": corrupt checkpoint: its population is not the one its "
                     "MAP-Elites archive breeds in generation " +
                     std::to_string(generation));
}

}  // namespace swarmsense
