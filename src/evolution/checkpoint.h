// Everything needed to continue an evolutionary run exactly where it stopped.
//
// All randomness derives from (master seed, generation, index), so no generator state is
// stored: the population still to be evaluated, the history and the best genome suffice.
// On disk the checkpoint is text ending in an FNV-1a checksum line, written atomically after
// each generation; a truncated or edited file is rejected as corrupt.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "src/evolution/genome.h"

namespace swarmsense {

// One row of generations.csv.
struct GenerationStats {
  int generation = 0;
  double best = 0, mean = 0, worst = 0, sd = 0;  // over the population's mean fitness
  int64_t evaluations = 0;                       // trials run so far in the run, cumulative
  double seconds = 0;                            // wall-clock time of this generation
  int failed = 0;                                // trials of this generation that went bad
};

struct Checkpoint {
  int generations_done = 0;             // generations 0 .. generations_done-1 are complete
  int64_t evaluations = 0;              // trials run so far
  std::vector<GenerationStats> history;  // one per completed generation
  Genome best;                          // highest mean fitness seen in any generation
  double best_fitness = 0;
  int best_generation = -1;
  std::vector<Genome> population;  // the genomes of generation `generations_done`
};

// Text form, checksum line included.
std::string SerializeCheckpoint(const Checkpoint& checkpoint);

// Parses the text form; throws InputError naming `path` if it is truncated, edited or corrupt.
Checkpoint ParseCheckpoint(const std::string& text, const std::string& path);

// The history as generations.csv (header + one row per generation).
std::string GenerationsCsv(const std::vector<GenerationStats>& history);

}  // namespace swarmsense
