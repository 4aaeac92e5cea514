// The MPI wire format of a generation (rank 0 -> each worker): genomes and seeds come back bit
// for bit, the size is the header and the values only, and malformed messages are refused.
#include "src/mpi/generation_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace swarmsense {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

TEST(GenerationCodec, RoundTripsGenomesAndSeedsBitForBit) {
  // 2 genomes of 3 genes, 2 seeds: 32 header bytes + 6 x 8 genes + 2 x 8 seeds = 96 bytes
  const std::vector<Genome> genomes = {{0.1 + 0.2, -0.0, 1e-310},
                                       {std::nextafter(1.0, 2.0), -4.0, 1e300}};
  const std::vector<uint64_t> seeds = {7, 0xFFFFFFFFFFFFFFFFull};
  const std::vector<char> bytes = EncodeGeneration(genomes, seeds);
  EXPECT_EQ(bytes.size(), 96u);
  const GenerationMessage got = DecodeGeneration(bytes);
  EXPECT_EQ(got.header.kind, GenerationHeader::kGeneration);
  EXPECT_EQ(got.header.genomes, 2);
  EXPECT_EQ(got.header.genes, 3);
  EXPECT_EQ(got.header.samples, 2);
  ASSERT_EQ(got.genomes.size(), 2u);
  for (size_t g = 0; g < 2; ++g)
    for (size_t i = 0; i < 3; ++i)
      EXPECT_TRUE(SameBits(got.genomes[g][i], genomes[g][i])) << "genome " << g << " gene " << i;
  EXPECT_EQ(got.seeds, seeds);
}

TEST(GenerationCodec, StopIsTheHeaderAloneWithTheExitCode) {
  const std::vector<char> bytes = EncodeStop(2);
  EXPECT_EQ(bytes.size(), 32u);  // 4 x int64
  const GenerationMessage got = DecodeGeneration(bytes);
  EXPECT_EQ(got.header.kind, GenerationHeader::kStop);
  EXPECT_EQ(got.header.genomes, 2);
  EXPECT_TRUE(got.genomes.empty());
  EXPECT_TRUE(got.seeds.empty());
}

TEST(GenerationCodec, RefusesMalformedMessages) {
  const std::vector<Genome> genomes = {{1, 2}, {3, 4}};
  const std::vector<uint64_t> seeds = {5};
  std::vector<char> bytes = EncodeGeneration(genomes, seeds);  // 32 + 32 + 8 = 72 bytes
  ASSERT_EQ(bytes.size(), 72u);
  // a byte short, a byte too many, shorter than a header
  EXPECT_THROW(DecodeGeneration(std::span<const char>(bytes.data(), 71)), std::runtime_error);
  bytes.push_back(0);
  EXPECT_THROW(DecodeGeneration(bytes), std::runtime_error);
  EXPECT_THROW(DecodeGeneration(std::span<const char>(bytes.data(), 31)), std::runtime_error);
  // a header announcing a negative size
  std::vector<char> negative = EncodeGeneration(genomes, seeds);
  const int64_t minus_one = -1;
  std::memcpy(negative.data() + 8, &minus_one, 8);  // genomes
  EXPECT_THROW(DecodeGeneration(negative), std::runtime_error);
  // genomes of different lengths cannot be sent
  const std::vector<Genome> ragged = {{1, 2}, {3}};
  EXPECT_THROW(EncodeGeneration(ragged, seeds), std::logic_error);
}

}  // namespace
}  // namespace swarmsense
