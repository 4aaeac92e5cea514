// Explicit, reproducible randomness.
//
// Every random stream in swarmsense is derived from a master seed and a tuple of integers
// (purpose, generation, genome, sample, ...) with DeriveSeed, then drawn from an Rng that the
// caller owns and passes by reference. Distributions are our own, so a seed gives the same
// numbers on every machine and standard library.
#pragma once

#include <cstdint>
#include <initializer_list>

namespace swarmsense {

// Purposes of random streams; part of every derived seed.
enum class RngPurpose : uint64_t {
  kInitialGenome = 1,    // genes of generation 0
  kMutation = 2,         // offspring of one generation
  kEvolutionSample = 3,  // trial seeds seen during evolution
  kPostEvaluation = 4,   // trial seeds of post-evaluation (never seen by evolution)
  kTrialWorld = 5,       // inside a trial: placement of objects
  kTrialNoise = 6,       // inside a trial: actuator and sensor noise
  kOptimizerSample = 7,  // search distributions (CMA-ES, OpenAI-ES): sample k of a generation
  kArchive = 8,          // archive choices (MAP-Elites parents, novelty archive additions)
  kTrialFaults = 9,      // inside a trial: faults (src/faults/trial_faults.h), one id per kind
  kPseudoReality = 10,   // a transfer card's pseudo-realities (src/physics/pseudo_reality.h)
};

// SplitMix64 finaliser: a bijective 64-bit mix.
uint64_t MixBits(uint64_t x);

// Seed of the stream (master, purpose, ids...). Different tuples give unrelated seeds.
uint64_t DeriveSeed(uint64_t master, RngPurpose purpose, std::initializer_list<uint64_t> ids);

// xoshiro256** generator with our own uniform and normal distributions.
class Rng {
 public:
  explicit Rng(uint64_t seed);

  // Next raw 64 random bits.
  uint64_t NextBits();
  // Uniform double in [0, 1), 53 random bits.
  double Uniform();
  // Uniform double in [lo, hi).
  double Uniform(double lo, double hi);
  // Uniform integer in [0, n), n > 0, without modulo bias.
  uint64_t Below(uint64_t n);
  // Standard normal N(0, 1), Marsaglia's polar method (needs only log and sqrt).
  double Normal();

 private:
  uint64_t state_[4];
  double spare_normal_ = 0;
  bool has_spare_normal_ = false;
};

}  // namespace swarmsense
