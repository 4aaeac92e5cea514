#include "src/evolution/genome.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "src/core/input_error.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using ::testing::HasSubstr;

// Bitwise equality (distinguishes 0 from -0).
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// The message of the InputError thrown by parsing `text` as "g.txt" with limit 10.
std::string ParseError(const std::string& text) {
  try {
    ParseGenomeFile(text, "dir/g.txt", 10.0);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

GenomeFile Sample() {
  GenomeFile file;
  file.header = {
      {"scenario", "foraging"}, {"setup", "dynamic"}, {"fitness", "3.14159"}, {"generation", "12"}};
  file.genes = {0.1,      -9.999999999999998,  1e-300, 10.0,
                -10.0,    0.30000000000000004, -0.0,   std::numeric_limits<double>::denorm_min(),
                1.0 / 3.0};
  return file;
}

TEST(GenomeFile, RoundTripIsBitExact) {
  const GenomeFile original = Sample();
  const std::string text = FormatGenomeFile(original, {});
  const GenomeFile back = ParseGenomeFile(text, "g.txt", 10.0);
  ASSERT_EQ(back.genes.size(), original.genes.size());
  for (size_t i = 0; i < original.genes.size(); ++i)
    EXPECT_TRUE(SameBits(back.genes[i], original.genes[i]))
        << "gene " << i << ": " << back.genes[i] << " vs " << original.genes[i];
  EXPECT_TRUE(std::signbit(back.genes[6]));
  EXPECT_EQ(back.header, original.header);
}

TEST(GenomeFile, FormatIsReadableText) {
  GenomeFile file;
  file.header = {{"scenario", "foraging"}, {"fitness", "2.5"}};
  file.genes = {0.1, -1.5, 10.0};
  const std::string text = FormatGenomeFile(file, {"w_in h0<-prey0", "bias h0", "tau h0"});
  EXPECT_EQ(text,
            "# swarmsense genome\n"
            "fitness: 2.5\n"
            "scenario: foraging\n"
            "genes: 3\n"
            "0 0.1  # w_in h0<-prey0\n"
            "1 -1.5  # bias h0\n"
            "2 10  # tau h0\n");
  // the comments are ignored when reading back
  const GenomeFile back = ParseGenomeFile(text, "g.txt", 10.0);
  EXPECT_EQ(back.genes, (Genome{0.1, -1.5, 10.0}));
  EXPECT_EQ(back.header.at("scenario"), "foraging");
  EXPECT_EQ(back.header.at("fitness"), "2.5");
  EXPECT_EQ(back.header.count("genes"), 0u);
}

TEST(GenomeFile, GenesHeaderKeyIsNotWrittenTwice) {
  GenomeFile file;
  file.header = {{"genes", "999"}, {"setup", "fixed"}};
  file.genes = {1.0, 2.0};
  const std::string text = FormatGenomeFile(file, {});
  EXPECT_EQ(text, "# swarmsense genome\nsetup: fixed\ngenes: 2\n0 1\n1 2\n");
}

TEST(GenomeFile, HandWrittenFileWithBlankLinesAndComments) {
  const GenomeFile file = ParseGenomeFile(
      "# written by hand\n"
      "\n"
      "scenario:   foraging   \n"
      "genes: 2\n"
      "  0   0.5    # first\n"
      "\n"
      "1 -2e-1\r\n",
      "h.txt", 10.0);
  EXPECT_EQ(file.header.at("scenario"), "foraging");
  EXPECT_EQ(file.genes, (Genome{0.5, -0.2}));
}

TEST(GenomeFile, MissingGenesLine) {
  const std::string message = ParseError("# swarmsense genome\nscenario: foraging\n");
  EXPECT_THAT(message, HasSubstr("dir/g.txt:"));
  EXPECT_THAT(message, HasSubstr("no 'genes: N' line"));
}

TEST(GenomeFile, HeaderLineWithoutColon) {
  const std::string message = ParseError("scenario foraging\ngenes: 1\n0 1\n");
  EXPECT_THAT(message, HasSubstr("dir/g.txt:1:"));
  EXPECT_THAT(message, HasSubstr("'scenario foraging'"));
}

TEST(GenomeFile, BadGeneCount) {
  EXPECT_THAT(ParseError("scenario: x\ngenes: many\n"), HasSubstr("dir/g.txt:2:"));
  EXPECT_THAT(ParseError("scenario: x\ngenes: many\n"), HasSubstr("bad gene count 'many'"));
  EXPECT_THAT(ParseError("genes: 0\n"), HasSubstr("bad gene count '0'"));
  EXPECT_THAT(ParseError("genes: -3\n"), HasSubstr("bad gene count '-3'"));
}

TEST(GenomeFile, FewerGenesThanAnnounced) {
  const std::string message = ParseError("genes: 3\n0 1\n1 2\n");
  EXPECT_THAT(message, HasSubstr("dir/g.txt:"));
  EXPECT_THAT(message, HasSubstr("announces 3 genes but holds 2"));
}

TEST(GenomeFile, MoreGenesThanAnnounced) {
  const std::string message = ParseError("genes: 1\n0 1\n1 2\n");
  EXPECT_THAT(message, HasSubstr("dir/g.txt:"));
  EXPECT_THAT(message, HasSubstr("announces 1 genes but holds 2"));
}

TEST(GenomeFile, OutOfOrderIndex) {
  const std::string message = ParseError("genes: 3\n0 1\n2 2\n1 3\n");
  EXPECT_THAT(message, HasSubstr("dir/g.txt:3:"));
  EXPECT_THAT(message, HasSubstr("gene index 2 where 1 was expected"));
}

TEST(GenomeFile, MalformedGeneLine) {
  EXPECT_THAT(ParseError("genes: 2\n0 1\n1\n"), HasSubstr("dir/g.txt:3:"));
  EXPECT_THAT(ParseError("genes: 2\n0 1\n1 2 3\n"), HasSubstr("expected 'index value'"));
}

TEST(GenomeFile, NonNumberValue) {
  const std::string message = ParseError("genes: 2\n0 1\n1 abc\n");
  EXPECT_THAT(message, HasSubstr("dir/g.txt:3:"));
  EXPECT_THAT(message, HasSubstr("gene value 'abc' is not a number"));
  EXPECT_THAT(ParseError("genes: 1\n0 1.5x\n"), HasSubstr("'1.5x' is not a number"));
  EXPECT_THAT(ParseError("genes: 1\n0 nan\n"), HasSubstr("'nan' is not a number"));
  EXPECT_THAT(ParseError("genes: 1\n0 inf\n"), HasSubstr("'inf' is not a number"));
}

TEST(GenomeFile, GeneOutsideTheLimit) {
  const std::string message = ParseError("genes: 2\n0 1\n1 10.5\n");
  EXPECT_THAT(message, HasSubstr("dir/g.txt:3:"));
  EXPECT_THAT(message, HasSubstr("gene 1 = 10.5 is outside [-10, 10]"));
  EXPECT_THAT(ParseError("genes: 1\n0 -10.000000000000002\n"), HasSubstr("is outside"));
  // exactly at the limit is fine
  EXPECT_EQ(ParseGenomeFile("genes: 2\n0 10\n1 -10\n", "g.txt", 10.0).genes, (Genome{10.0, -10.0}));
}

TEST(GenomeFile, LoadFromDisk) {
  testing::TempDir dir;
  const std::string path = dir.path("best.genome");
  {
    std::ofstream out(path);
    out << FormatGenomeFile(Sample(), {});
  }
  const GenomeFile file = LoadGenomeFile(path, 10.0);
  EXPECT_EQ(file.header.at("setup"), "dynamic");
  ASSERT_EQ(file.genes.size(), Sample().genes.size());
  EXPECT_TRUE(SameBits(file.genes[1], -9.999999999999998));
  try {
    LoadGenomeFile(dir.path("missing.genome"), 10.0);
    ADD_FAILURE() << "no InputError for a missing file";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("missing.genome"));
  }
}

}  // namespace
}  // namespace swarmsense
