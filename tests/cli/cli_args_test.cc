// ParseCli and CliArgs: `--flag=value` is `--flag value`, `-o` is --out where a command has
// one, and number flags take decimals.
#include "src/cli/cli_args.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "src/core/input_error.h"

namespace swarmsense {
namespace {

// ParseCli over "swarmsense WORDS...".
CliArgs Parse(std::vector<std::string> words) {
  words.insert(words.begin(), "swarmsense");
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  return ParseCli(static_cast<int>(argv.size()), argv.data());
}

// The InputError text ParseCli (then Check, when `allowed` is given) gives for `words`.
std::string ErrorOf(const std::vector<std::string>& words,
                    const std::vector<std::string>& allowed = {}) {
  try {
    const CliArgs args = Parse(words);
    if (!allowed.empty()) args.Check(allowed, 1, 1);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(CliArgs, FlagEqualsValueIsFlagSpaceValue) {
  const CliArgs spaced = Parse({"evolve", "a.yaml", "--generations", "3", "--seed", "7"});
  const CliArgs joined = Parse({"evolve", "a.yaml", "--generations=3", "--seed=7"});
  EXPECT_EQ(joined.flags, spaced.flags);
  EXPECT_EQ(joined.positional, spaced.positional);
  EXPECT_EQ(joined.Integer("generations", 0, 1, 10), 3);
  // only the first '=' splits: the sweep's own '=' stays in the value
  EXPECT_EQ(Parse({"robustness", "r", "--sweep=communication.loss=0,0.5"}).Get("sweep", ""),
            "communication.loss=0,0.5");
  // a --flag=value followed by a flag is complete (no missing value)
  EXPECT_TRUE(Parse({"evolve", "a.yaml", "--out=x", "--mpi"}).missing_values.empty());
}

TEST(CliArgs, FlagEqualsValueMistakes) {
  EXPECT_EQ(ErrorOf({"evolve", "a.yaml", "--out="}),
            "--out= is empty; give a path or value after '='");
  EXPECT_EQ(ErrorOf({"evolve", "a.yaml", "--mpi=on"}), "--mpi takes no value, got '--mpi=on'");
  EXPECT_EQ(ErrorOf({"evolve", "a.yaml", "--seed=1", "--seed", "2"}),
            "--seed is given twice; give it once");
  EXPECT_EQ(ErrorOf({"evolve", "a.yaml", "--generatoins=3"}, {"generations"}),
            "unknown flag --generatoins for 'evolve' (did you mean '--generations'?); allowed: "
            "--generations");
}

TEST(CliArgs, DashOIsOutForCommandsWithAnOut) {
  const CliArgs args = Parse({"evolve", "a.yaml", "-o", "runs/x", "--seed", "1"});
  EXPECT_EQ(args.Get("out", ""), "runs/x");
  EXPECT_EQ(args.positional, std::vector<std::string>{"a.yaml"});
  EXPECT_NO_THROW(args.Check({"out", "seed"}, 1, 1));
  EXPECT_EQ(ErrorOf({"evolve", "a.yaml", "-o", "x", "--out", "y"}), "give -o or --out, not both");
  EXPECT_EQ(ErrorOf({"evolve", "a.yaml", "-o"}), "-o needs a value (the output path)");
  // a command without an output names the -o, not a count of arguments
  EXPECT_EQ(ErrorOf({"replay", "run", "-o", "x"}, {"sample"}),
            "'replay' takes no -o (it has no output path); see `swarmsense replay --help`");
  // render keeps its own -o (render_commands' TakeOutput)
  EXPECT_EQ(Parse({"render", "run", "-o", "a.mp4"}).positional,
            (std::vector<std::string>{"run", "-o", "a.mp4"}));
}

TEST(CliArgs, NumberFlagsTakeDecimals) {
  const CliArgs args = Parse({"bench", "--seconds", "0.2", "--speed=1e-3"});
  EXPECT_DOUBLE_EQ(args.Number("seconds", 3, 0.1, 3600), 0.2);
  EXPECT_DOUBLE_EQ(args.Number("speed", 1, 1e-3, 1e6), 1e-3);
  EXPECT_DOUBLE_EQ(args.Number("absent", 3, 0.1, 3600), 3);
  for (const char* bad : {"0.05", "3x", "nan", " 1"}) {
    try {
      Parse({"bench", "--seconds", bad}).Number("seconds", 3, 0.1, 3600);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& error) {
      EXPECT_EQ(std::string(error.what()),
                std::string("--seconds must be a number in [0.1, 3600], got '") + bad + "'");
    }
  }
}

}  // namespace
}  // namespace swarmsense
