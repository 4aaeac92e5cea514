// The wire format of a generation sent from rank 0 to each worker (tag kTagGeneration):
//
//   GenerationHeader (4 x int64) | genomes x genes doubles (genome after genome) |
//   samples x uint64 seeds
//
// A stop message is the header alone (kind kStop). Doubles travel as their 8 bytes, so genomes
// arrive bit-identical (ranks share the byte order, see result_codec.h).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "src/evolution/genome.h"
#include "src/mpi/mpi_protocol.h"

namespace swarmsense {

// One generation as a worker receives it.
struct GenerationMessage {
  GenerationHeader header;
  std::vector<Genome> genomes;
  std::vector<uint64_t> seeds;
};

// The bytes of a generation; throws std::logic_error for genomes of different lengths.
std::vector<char> EncodeGeneration(std::span<const Genome> genomes,
                                   std::span<const uint64_t> seeds);
// The bytes of the message that ends the workers with `exit_code`.
std::vector<char> EncodeStop(int exit_code);
// Decodes either; throws std::runtime_error when the size does not match the header.
GenerationMessage DecodeGeneration(std::span<const char> bytes);

}  // namespace swarmsense
