// Genomes and their human-readable text format.
//
// A genome is a flat vector of genes in [-10, 10]; its layout is the controller's (see
// src/control/ctrnn.h). On disk a genome is a text file a person can read:
//
//   # swarmsense genome
//   scenario: foraging
//   setup: dynamic
//   fitness: 3.14159
//   genes: 59
//   0 -1.2345678901234567  # w_in hidden0 <- prey0
//   1 0.5                  # w_in hidden0 <- prey1
//   ...
//
// Header lines are "key: value"; after "genes: N" come exactly N lines "index value", with an
// optional "# role" comment. Values are written so that they read back bit-exact.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace swarmsense {

using Genome = std::vector<double>;

// A genome with the header fields stored beside it.
struct GenomeFile {
  std::map<std::string, std::string> header;  // e.g. scenario, setup, fitness, generation
  Genome genes;
};

// Formats a genome file; `roles` (empty, or one per gene) become "# role" comments.
std::string FormatGenomeFile(const GenomeFile& file, const std::vector<std::string>& roles);

// Parses a genome file; throws InputError naming `path` and the line on any defect
// (missing count, wrong count, out-of-order index, non-number, gene outside [-limit, limit]).
GenomeFile ParseGenomeFile(const std::string& text, const std::string& path, double limit);

// Reads and parses a genome file from disk.
GenomeFile LoadGenomeFile(const std::string& path, double limit);

}  // namespace swarmsense
