#include "src/core/rng.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

namespace swarmsense {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.NextBits(), b.NextBits());
}

TEST(Rng, DerivedSeedsDifferByEveryField) {
  const uint64_t base = DeriveSeed(1, RngPurpose::kEvolutionSample, {3, 4});
  EXPECT_NE(base, DeriveSeed(2, RngPurpose::kEvolutionSample, {3, 4}));
  EXPECT_NE(base, DeriveSeed(1, RngPurpose::kPostEvaluation, {3, 4}));
  EXPECT_NE(base, DeriveSeed(1, RngPurpose::kEvolutionSample, {4, 3}));
  EXPECT_NE(base, DeriveSeed(1, RngPurpose::kEvolutionSample, {3, 4, 0}));
  EXPECT_EQ(base, DeriveSeed(1, RngPurpose::kEvolutionSample, {3, 4}));
}

TEST(Rng, NormalHasUnitMomentsAndUniformIsInRange) {
  Rng rng(7);
  const int n = 200000;
  double sum = 0, squares = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Normal();
    sum += x;
    squares += x * x;
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(squares / n, 1.0, 0.01);
}

// Known answers. MixBits(0) is SplitMix64's first output from state 0, as published with it
// (Vigna, prng.di.unimi.it); every other constant was computed by an independent Python
// transcription of SplitMix64 and xoshiro256** (the reference C code; it gives the reference's
// 11520, 0, 1509978240, 1215971899390074240 from the state {1, 2, 3, 4}) with the seeding and
// distributions of src/core/rng.cc. A change to any of them changes every trial: the golden
// hashes of tests/run/golden_hash_test.cc move with it.

// bit patterns of doubles, so that a difference in the last bit shows
std::vector<uint64_t> Bits(const std::vector<double>& values) {
  std::vector<uint64_t> bits;
  for (double v : values) bits.push_back(std::bit_cast<uint64_t>(v));
  return bits;
}

TEST(RngKnownAnswer, MixBitsIsSplitMix64) { EXPECT_EQ(MixBits(0), 0xe220a8397b1dcdafULL); }

TEST(RngKnownAnswer, DeriveSeed) {
  EXPECT_EQ(DeriveSeed(1, RngPurpose::kEvolutionSample, {3, 4}), 0xa9e33318a6e7ed42ULL);
  EXPECT_EQ(DeriveSeed(1, RngPurpose::kInitialGenome, {}), 0x02e451649da5913bULL);
  EXPECT_EQ(DeriveSeed(0, RngPurpose::kTrialWorld, {7, 0, 2}), 0xc32c8ad32106ce56ULL);
}

TEST(RngKnownAnswer, NextBitsFromSeed42) {
  Rng rng(42);
  const std::vector<uint64_t> bits = {rng.NextBits(), rng.NextBits(), rng.NextBits(),
                                      rng.NextBits()};
  EXPECT_EQ(bits, (std::vector<uint64_t>{0x15780b2e0c2ec716ULL, 0x6104d9866d113a7eULL,
                                         0xae17533239e499a1ULL, 0xecb8ad4703b360a1ULL}));
}

TEST(RngKnownAnswer, UniformFromSeed42) {
  // the top 53 bits of each NextBits above, times 2^-53: 0x15780b2e0c2ec716 >> 11 = 0x2af0165c185d8
  Rng a(42);
  EXPECT_EQ(Bits({a.Uniform(), a.Uniform(), a.Uniform()}),
            Bits({0x1.5780b2e0c2ec0p-4, 0x1.84136619b444ep-2, 0x1.5c2ea66473c93p-1}));
  // lo + (hi - lo) u
  Rng b(42);
  EXPECT_EQ(Bits({b.Uniform(-1, 3), b.Uniform(-1, 3), b.Uniform(-1, 3)}),
            Bits({-0x1.543fa68f9e8a0p-1, 0x1.0826cc336889cp-1, 0x1.b85d4cc8e7926p+0}));
}

TEST(RngKnownAnswer, BelowFromSeed42) {
  Rng a(42);
  std::vector<uint64_t> small;
  for (int i = 0; i < 6; ++i) small.push_back(a.Below(10));
  EXPECT_EQ(small, (std::vector<uint64_t>{2, 2, 9, 3, 6, 4}));
  // n = 2^63 + 1 rejects every draw of 2^63 + 1 or more: the 3rd and 4th NextBits above
  // (0xae17... and 0xecb8...) are skipped, so the 3rd value comes from the 5th draw
  Rng b(42);
  const uint64_t n = (uint64_t{1} << 63) + 1;
  const std::vector<uint64_t> big = {b.Below(n), b.Below(n), b.Below(n)};
  EXPECT_EQ(big, (std::vector<uint64_t>{0x15780b2e0c2ec716ULL, 0x6104d9866d113a7eULL,
                                        5362058279183681893ULL}));
}

TEST(RngKnownAnswer, NormalFromSeed42) {
  // -0.72621913824478570, -0.21119691823195985, 0.22162270150359330, 0.52277168775601460
  Rng rng(42);
  EXPECT_EQ(Bits({rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()}),
            Bits({-0x1.73d2feb0fb377p-1, -0x1.b088028693f9cp-3, 0x1.c5e21f7812a4cp-3,
                  0x1.0ba8bb0c5fa51p-1}));
}

}  // namespace
}  // namespace swarmsense
