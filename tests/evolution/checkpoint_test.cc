#include "src/evolution/checkpoint.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <string>

#include "src/core/input_error.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

Checkpoint Sample() {
  Checkpoint c;
  c.seed = 18446744073709551615ULL;  // the largest seed
  c.config_id = "0123456789abcdef";
  c.generations_done = 2;
  c.evaluations = 12345678901LL;  // beyond 32 bits
  GenerationStats g0;
  g0.generation = 0;
  g0.best = 1.5;
  g0.mean = 0.1;
  g0.worst = -9.999999999999998;
  g0.sd = 1e-300;
  g0.evaluations = 1000;
  g0.seconds = 12.3456;
  g0.failed = 3;
  GenerationStats g1;
  g1.generation = 1;
  g1.best = 2.25;
  g1.mean = 1.0 / 3.0;
  g1.worst = -0.0;
  g1.sd = 0.30000000000000004;
  g1.evaluations = 2000;
  g1.seconds = 0.5;
  g1.failed = 0;
  c.history = {g0, g1};
  c.best = {0.1, -9.999999999999998, 1e-300, 10.0};
  c.best_fitness = 2.25;
  c.best_generation = 1;
  c.population = {{0.1, 0.2, 0.3, 0.4}, {-1.0, -2.0, -3.0, -4.0}, {5e-324, 7.0, -7.0, 0.0}};
  return c;
}

void ExpectSameGenome(const Genome& a, const Genome& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(SameBits(a[i], b[i])) << "gene " << i;
}

// The message of the InputError thrown when parsing `text`.
std::string ParseError(const std::string& text) {
  return testing::InputErrorOf([&] { ParseCheckpoint(text, "run/checkpoint.txt"); });
}

// FNV-1a 64 as documented in the header, to build a body with a valid checksum by hand.
std::string WithChecksum(const std::string& body) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : body) h = (h ^ ch) * 1099511628211ULL;
  char text[32];
  std::snprintf(text, sizeof(text), "%016" PRIx64, h);
  return body + "checksum " + text + "\n";
}

TEST(Checkpoint, RoundTripIsExact) {
  const Checkpoint original = Sample();
  const Checkpoint back = ParseCheckpoint(SerializeCheckpoint(original), "c.txt");
  EXPECT_EQ(back.seed, 18446744073709551615ULL);
  EXPECT_EQ(back.config_id, "0123456789abcdef");
  EXPECT_EQ(back.generations_done, 2);
  EXPECT_EQ(back.evaluations, 12345678901LL);
  EXPECT_TRUE(SameBits(back.best_fitness, 2.25));
  EXPECT_EQ(back.best_generation, 1);
  ExpectSameGenome(back.best, original.best);
  ASSERT_EQ(back.population.size(), 3u);
  for (size_t g = 0; g < 3; ++g) ExpectSameGenome(back.population[g], original.population[g]);
  ASSERT_EQ(back.history.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const GenerationStats& a = back.history[i];
    const GenerationStats& b = original.history[i];
    EXPECT_EQ(a.generation, b.generation);
    EXPECT_TRUE(SameBits(a.best, b.best));
    EXPECT_TRUE(SameBits(a.mean, b.mean));
    EXPECT_TRUE(SameBits(a.worst, b.worst));
    EXPECT_TRUE(SameBits(a.sd, b.sd));
    EXPECT_EQ(a.evaluations, b.evaluations);
    EXPECT_TRUE(SameBits(a.seconds, b.seconds));
    EXPECT_EQ(a.failed, b.failed);
  }
  // serializing again gives the same text
  EXPECT_EQ(SerializeCheckpoint(back), SerializeCheckpoint(original));
}

TEST(Checkpoint, EmptyCheckpointRoundTrips) {
  Checkpoint c;  // before generation 0: no history, no best
  c.population = {{1.0, 2.0}};
  const Checkpoint back = ParseCheckpoint(SerializeCheckpoint(c), "c.txt");
  EXPECT_EQ(back.generations_done, 0);
  EXPECT_EQ(back.best_generation, -1);
  EXPECT_TRUE(back.best.empty());
  EXPECT_TRUE(back.history.empty());
  ASSERT_EQ(back.population.size(), 1u);
  EXPECT_EQ(back.population[0], (Genome{1.0, 2.0}));
}

TEST(Checkpoint, TextEndsWithChecksumLine) {
  const std::string text = SerializeCheckpoint(Sample());
  EXPECT_THAT(text, StartsWith("swarmsense-checkpoint 2\nseed 18446744073709551615\n"
                               "config 0123456789abcdef\n"));
  const size_t at = text.rfind("checksum ");
  ASSERT_NE(at, std::string::npos);
  // "checksum " + 16 hex digits + "\n" is the last line
  EXPECT_EQ(text.size() - at, 9u + 16u + 1u);
  EXPECT_EQ(WithChecksum(text.substr(0, at)), text);
}

TEST(Checkpoint, TruncatedFileIsCorrupt) {
  const std::string text = SerializeCheckpoint(Sample());
  // cut in the middle (checksum line lost)
  const std::string half = ParseError(text.substr(0, text.size() / 2));
  EXPECT_THAT(half, HasSubstr("run/checkpoint.txt"));
  EXPECT_THAT(half, HasSubstr("corrupt checkpoint"));
  // cut inside the checksum itself
  EXPECT_THAT(ParseError(text.substr(0, text.size() - 5)), HasSubstr("corrupt checkpoint"));
  // empty file
  EXPECT_THAT(ParseError(""), HasSubstr("corrupt checkpoint"));
}

TEST(Checkpoint, OneEditedCharacterIsCorrupt) {
  const std::string text = SerializeCheckpoint(Sample());
  // change one digit of the population (the last genome line, before the checksum line)
  const size_t population = text.find("population ");
  ASSERT_NE(population, std::string::npos);
  std::string edited = text;
  const size_t digit = edited.find('7', population);
  ASSERT_NE(digit, std::string::npos);
  edited[digit] = '8';
  const std::string message = ParseError(edited);
  EXPECT_THAT(message, HasSubstr("run/checkpoint.txt"));
  EXPECT_THAT(message, HasSubstr("corrupt checkpoint"));
  // an edited checksum digit is caught as well
  std::string edited_sum = text;
  char& last = edited_sum[edited_sum.size() - 2];
  last = last == '0' ? '1' : '0';
  EXPECT_THAT(ParseError(edited_sum), HasSubstr("corrupt checkpoint"));
}

TEST(Checkpoint, MissingChecksumIsCorrupt) {
  const std::string text = SerializeCheckpoint(Sample());
  const std::string body = text.substr(0, text.rfind("checksum "));
  const std::string message = ParseError(body);
  EXPECT_THAT(message, HasSubstr("run/checkpoint.txt"));
  EXPECT_THAT(message, HasSubstr("corrupt checkpoint"));
  EXPECT_THAT(message, HasSubstr("checksum"));
}

TEST(Checkpoint, ValidChecksumButInconsistentBodyIsCorrupt) {
  // generations_done 3 with only 2 history rows
  std::string text = SerializeCheckpoint(Sample());
  std::string body = text.substr(0, text.rfind("checksum "));
  const size_t at = body.find("generations_done 2\n");
  ASSERT_NE(at, std::string::npos);
  body.replace(at, 19, "generations_done 3\n");
  EXPECT_THAT(ParseError(WithChecksum(body)), HasSubstr("corrupt checkpoint"));
  // a word in the wrong place
  EXPECT_THAT(ParseError(WithChecksum("swarmsense-checkpoint 1\nevaluations 5\n")),
              HasSubstr("corrupt checkpoint"));
  // an unknown version
  EXPECT_EQ(ParseError(WithChecksum("swarmsense-checkpoint 3\n")),
            "run/checkpoint.txt:1: corrupt checkpoint: version 3 is outside [1, 2]");
}

// The body of Sample()'s checkpoint with `from` replaced by `to`, checksum made valid again:
// what a forger (or a bit flip the checksum happens to miss) produces.
std::string Forged(const std::string& from, const std::string& to) {
  const std::string text = SerializeCheckpoint(Sample());
  std::string body = text.substr(0, text.rfind("checksum "));
  const size_t at = body.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) body.replace(at, from.size(), to);
  return WithChecksum(body);
}

// Line of the first line of Sample()'s checkpoint that starts with `start`.
int SampleLine(const std::string& start) {
  const std::string text = SerializeCheckpoint(Sample());
  int line = 1;
  for (size_t at = 0; at < text.size(); at = text.find('\n', at) + 1, ++line)
    if (text.compare(at, start.size(), start) == 0) return line;
  ADD_FAILURE() << start;
  return -1;
}

// Sample()'s sizes as a config would give them.
CheckpointExpected SampleFits() {
  CheckpointExpected e;
  e.population = 3;
  e.genome_length = 4;
  e.generations = 5;
  e.seed = Sample().seed;
  e.config_id = Sample().config_id;
  e.config = "run/config.yaml";
  return e;
}

TEST(Checkpoint, ForgedHugeCountsAreRefusedBeforeAnythingIsAllocated) {
  // a valid checksum over counts far beyond what the file holds: InputError, not bad_alloc
  const int population = SampleLine("population ");
  EXPECT_EQ(ParseError(Forged("population 3\n", "population 4000000000000\n")),
            "run/checkpoint.txt:" + std::to_string(population) +
                ": corrupt checkpoint: population size 4000000000000 is outside [0, 2147483647]");
  EXPECT_EQ(ParseError(Forged("population 3\n", "population 2000000000\n")),
            "run/checkpoint.txt:" + std::to_string(population) +
                ": corrupt checkpoint: population size 2000000000 is more than the file holds");
  EXPECT_EQ(ParseError(Forged("history 2\n", "history 2000000000\n")),
            "run/checkpoint.txt:" + std::to_string(SampleLine("history ")) +
                ": corrupt checkpoint: history size 2000000000 is more than the file holds");
  EXPECT_EQ(ParseError(Forged("best 4 ", "best 1999999999 ")),
            "run/checkpoint.txt:" + std::to_string(SampleLine("best ")) +
                ": corrupt checkpoint: gene count 1999999999 is more than the file holds");
  // a negative count no longer wraps to a huge unsigned one
  EXPECT_EQ(ParseError(Forged("best 4 ", "best -1 ")),
            "run/checkpoint.txt:" + std::to_string(SampleLine("best ")) +
                ": corrupt checkpoint: gene count -1 is outside [0, 2147483647]");
}

TEST(Checkpoint, CountsMustFitTheConfig) {
  const std::string text = SerializeCheckpoint(Sample());
  EXPECT_EQ(ParseCheckpoint(text, "c.txt", SampleFits()).population.size(), 3u);
  auto error = [&](CheckpointExpected e) {
    return testing::InputErrorOf([&] { ParseCheckpoint(text, "run/checkpoint.txt", e); });
  };
  CheckpointExpected e = SampleFits();
  e.population = 1000;
  EXPECT_EQ(error(e), "run/checkpoint.txt:" + std::to_string(SampleLine("population ")) +
                          ": holds 3 genomes but the config's population is 1000");
  e = SampleFits();
  e.genome_length = 7;
  EXPECT_EQ(error(e), "run/checkpoint.txt:" + std::to_string(SampleLine("best ")) +
                          ": genome of 4 genes, the config needs 7");
  e = SampleFits();
  e.generations = 1;
  EXPECT_EQ(error(e), "run/checkpoint.txt:" + std::to_string(SampleLine("generations_done ")) +
                          ": 2 generations done, but the config has only 1");
}

TEST(Checkpoint, AnotherRunsCheckpointIsRefused) {
  const std::string text = SerializeCheckpoint(Sample());
  CheckpointExpected e = SampleFits();
  e.seed = 7;
  const auto error = [&] {
    return testing::InputErrorOf([&] { ParseCheckpoint(text, "run/checkpoint.txt", e); });
  };
  EXPECT_EQ(error(),
            "run/checkpoint.txt:2: checkpoint of a run with seed 18446744073709551615, but "
            "run/config.yaml has seed 7: it is not this run's checkpoint");
  e = SampleFits();
  e.config_id = "fedcba9876543210";
  EXPECT_EQ(error(),
            "run/checkpoint.txt:3: checkpoint of a run with another config than "
            "run/config.yaml (fingerprint 0123456789abcdef, the config's fedcba9876543210): "
            "it is not this run's checkpoint");
}

TEST(Checkpoint, VersionOneFilesStillLoad) {
  // written before the seed and config lines existed: loaded, their run cannot be checked
  const std::string v2 = SerializeCheckpoint(Sample());
  std::string body = v2.substr(0, v2.rfind("checksum "));
  body.replace(0, body.find("generations_done"), "swarmsense-checkpoint 1\n");
  CheckpointExpected e = SampleFits();
  e.seed = 7;
  const Checkpoint c = ParseCheckpoint(WithChecksum(body), "c.txt", e);
  EXPECT_EQ(c.generations_done, 2);
  EXPECT_EQ(c.population.size(), 3u);
  EXPECT_EQ(c.config_id, "");
}

TEST(GenerationsCsv, HeaderAndRows) {
  const std::string csv = GenerationsCsv(Sample().history);
  EXPECT_EQ(csv,
            "generation,best,mean,worst,sd,evaluations,failed,seconds\n"
            "0,1.5,0.1,-9.999999999999998,1e-300,1000,3,12.346\n"
            "1,2.25,0.3333333333333333,-0,0.30000000000000004,2000,0,0.500\n");
  EXPECT_EQ(GenerationsCsv({}), "generation,best,mean,worst,sd,evaluations,failed,seconds\n");
}

}  // namespace
}  // namespace swarmsense
