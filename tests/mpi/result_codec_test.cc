// The MPI wire format of trial results: what is encoded comes back bit for bit in its slot,
// with seed and sample restored from the index; malformed messages are refused.
#include "src/mpi/result_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace swarmsense {
namespace {

// Same bits (so -0.0 != 0.0 and NaN == NaN of the same payload).
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

TrialResult Result(double fitness, std::vector<double> terms, bool failed = false,
                   std::string failure = "") {
  TrialResult r;
  r.fitness = fitness;
  r.terms = std::move(terms);
  r.failed = failed;
  r.failure = std::move(failure);
  return r;
}

TEST(ResultCodec, RoundTripsIntoTheRightSlotsBitForBit) {
  // trials 4, 5, 6 of 3 genomes x 3 samples
  const std::vector<uint64_t> seeds = {11, 22, 33};
  const std::vector<TrialResult> sent = {
      Result(0.1 + 0.2, {1.0, -0.0, 1e-310}), Result(-1e9, {}, true, "NaN in qacc at step 17"),
      Result(std::numeric_limits<double>::quiet_NaN(), {std::nextafter(1.0, 2.0)})};
  const std::vector<char> bytes = EncodeTrialResults(4, sent);
  std::vector<TrialResult> slots(9);
  EXPECT_EQ(DecodeTrialResults(bytes, seeds, slots), 3);
  for (int i = 0; i < 3; ++i) {
    const TrialResult& got = slots[4 + i];
    EXPECT_TRUE(SameBits(got.fitness, sent[i].fitness)) << "trial " << 4 + i;
    ASSERT_EQ(got.terms.size(), sent[i].terms.size());
    for (size_t t = 0; t < got.terms.size(); ++t)
      EXPECT_TRUE(SameBits(got.terms[t], sent[i].terms[t]));
    EXPECT_EQ(got.failed, sent[i].failed);
    EXPECT_EQ(got.failure, sent[i].failure);
  }
  // trial 4 is genome 1's sample 1, 5 its sample 2, 6 genome 2's sample 0
  EXPECT_EQ(slots[4].sample, 1);
  EXPECT_EQ(slots[4].seed, 22u);
  EXPECT_EQ(slots[5].sample, 2);
  EXPECT_EQ(slots[5].seed, 33u);
  EXPECT_EQ(slots[6].sample, 0);
  EXPECT_EQ(slots[6].seed, 11u);
  // the other slots are untouched
  EXPECT_TRUE(slots[0].terms.empty());
  EXPECT_EQ(slots[8].fitness, 0.0);
}

TEST(ResultCodec, SizeIsTheFieldsOnly) {
  // 8 index + 8 fitness + 1 failed + 4 term count + 2 x 8 terms + 4 failure size + 3 text
  const std::vector<TrialResult> one = {Result(1.0, {2.0, 3.0}, true, "bad")};
  EXPECT_EQ(EncodeTrialResults(0, one).size(), 8u + 8 + 1 + 4 + 16 + 4 + 3);
  EXPECT_TRUE(EncodeTrialResults(0, {}).empty());
}

TEST(ResultCodec, EmptyMessageHoldsNoTrials) {
  std::vector<TrialResult> slots(2);
  EXPECT_EQ(DecodeTrialResults({}, std::vector<uint64_t>{1}, slots), 0);
}

TEST(ResultCodec, RefusesTruncatedMessagesAndIndicesOutOfRange) {
  const std::vector<uint64_t> seeds = {1, 2};
  const std::vector<TrialResult> sent = {Result(1.0, {2.0})};
  std::vector<char> bytes = EncodeTrialResults(3, sent);
  std::vector<TrialResult> slots(4);
  std::vector<char> cut(bytes.begin(), bytes.end() - 1);
  EXPECT_THROW(DecodeTrialResults(cut, seeds, slots), std::runtime_error);
  std::vector<TrialResult> too_few(3);  // trial 3 has no slot
  EXPECT_THROW(DecodeTrialResults(bytes, seeds, too_few), std::runtime_error);
}

}  // namespace
}  // namespace swarmsense
