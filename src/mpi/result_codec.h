// The wire format of trial results sent from an MPI worker to rank 0: for each trial only its
// index, fitness, terms, failed flag and failure text (the seed and sample follow from the
// index). Doubles travel as their 8 bytes, so results arrive bit-identical; ranks must share
// the byte order (every cluster of one CPU family does).
//
//   per trial: int64 index | double fitness | uint8 failed | uint32 terms | terms x double |
//              uint32 failure bytes | failure text
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "src/eval/scenario.h"

namespace swarmsense {

// Encodes results[i] as trial `first + i`.
std::vector<char> EncodeTrialResults(int first, std::span<const TrialResult> results);

// Decodes `bytes` into slots[index], with seed and sample from `seeds` (index % seeds.size());
// returns how many trials it held. Throws std::runtime_error on a malformed message or an
// index outside `slots`.
int DecodeTrialResults(std::span<const char> bytes, std::span<const uint64_t> seeds,
                       std::span<TrialResult> slots);

}  // namespace swarmsense
