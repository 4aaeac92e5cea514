// Everything needed to continue an evolutionary run exactly where it stopped.
//
// All randomness derives from (master seed, generation, index), so no generator state is
// stored: the population still to be evaluated, the history and the best genome suffice.
// On disk the checkpoint is text ending in an FNV-1a checksum line, written atomically after
// each generation; a truncated or edited file is rejected as corrupt. Version 2 also records
// whose run it is (the master seed and a fingerprint of the effective config), so that a
// checkpoint copied from another run is refused; version-1 files (without them) still load.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "src/evolution/evolution_config.h"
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
  uint64_t seed = 0;                     // master seed of the run it belongs to
  std::string config_id;                 // TextFingerprint of the run's config ("" in version 1)
  int generations_done = 0;              // generations 0 .. generations_done-1 are complete
  int64_t evaluations = 0;               // trials run so far
  std::vector<GenerationStats> history;  // one per completed generation
  Genome best;                           // highest mean fitness seen in any generation
  double best_fitness = 0;
  int best_generation = -1;
  std::vector<Genome> population;  // the genomes of generation `generations_done`
  std::string optimizer_state;     // the optimizer's state beyond the population
                                   // (src/evolution/optimizer.h); "" for the GA: not written
};

// What the run's config allows a checkpoint to hold; 0 or "" leaves a field unchecked. Every
// count read is checked where it is read, before anything is allocated (and bounded by the
// text's own length in any case); the run's identity after the whole file.
struct CheckpointExpected {
  int population = 0;     // genomes in the population, exactly
  int genome_length = 0;  // genes per genome (the best genome: this, or 0 before generation 0)
  int generations = 0;    // generations done: at most this
  double gene_limit = 0;  // every gene in [-gene_limit, gene_limit] (genes are always finite)
  uint64_t seed = 0;      // the run's master seed (checked with config_id)
  std::string config_id;  // RunConfigId of the run's config.yaml (src/run/evolution_run.h)
  std::string config;     // the config's path, for messages
};

// An upper bound of the bytes a run's checkpoint can reach under `config` with `genes` genes and
// `axes` descriptor axes: its population and best genome, one history row per generation and
// the optimizer's state (full CMA-ES: the genes x genes covariance; MAP-Elites: every cell of
// the grid; novelty search: its archive after the last generation), at 25 bytes a number.
size_t CheckpointBytesBound(const EvolutionConfig& config, int genes, size_t axes);

// Text form, checksum line included (version 2). A non-empty optimizer state follows the
// population as "optimizer_state LINES" and its lines.
std::string SerializeCheckpoint(const Checkpoint& checkpoint);

// Parses the text form; throws InputError naming `path` (and the line) if it is truncated,
// edited or corrupt, or does not fit `expected` (population, genome length, generations, then
// seed and config; a version-1 file has no seed or config to check).
Checkpoint ParseCheckpoint(const std::string& text, const std::string& path,
                           const CheckpointExpected& expected = {});

// FNV-1a 64 of `text` as 16 hex digits (the checksum line's form).
std::string TextFingerprint(const std::string& text);

// The history as generations.csv (header + one row per generation).
std::string GenerationsCsv(const std::vector<GenerationStats>& history);

}  // namespace swarmsense
