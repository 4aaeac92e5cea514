#include "src/config/config_node.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "src/core/input_error.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::InputErrorOf;

using ::testing::HasSubstr;
using ::testing::Not;

ConfigNode Parse(const std::string& text, const std::string& file = "exp.yaml") {
  return ConfigNode(ParseYaml(text, file), file);
}

// line 1..7 of a small config
const char* const kConfig =
    "name: first run\n"        // 1
    "evolution:\n"             // 2
    "  population: 50\n"       // 3
    "  mutation_rate: 0.25\n"  // 4
    "  mode: fast\n"           // 5
    "  elitism: true\n"        // 6
    "seed: 7\n";               // 7

TEST(ConfigNode, ValuesAndDefaults) {
  ConfigNode root = Parse(kConfig);
  EXPECT_EQ(root.Text("name", "unnamed"), "first run");
  EXPECT_EQ(root.Text("label", "unnamed"), "unnamed");
  EXPECT_EQ(root.Integer("seed", 1, 0, 1000), 7);
  ConfigNode evolution = root.Child("evolution");
  EXPECT_EQ(evolution.Integer("population", 100, 6, 100000), 50);
  EXPECT_EQ(evolution.Integer("elites", 5, 1, 100), 5);
  EXPECT_EQ(evolution.Number("mutation_rate", 0.1, 0.0, 1.0), 0.25);
  EXPECT_EQ(evolution.Number("mutation_sd", 1.5, 0.0, 10.0), 1.5);
  EXPECT_EQ(evolution.Choice("mode", "exact", {"exact", "fast"}), "fast");
  EXPECT_EQ(evolution.Choice("engine", "euler", {"euler", "rk4"}), "euler");
  EXPECT_TRUE(evolution.Flag("elitism", false));
  EXPECT_FALSE(evolution.Flag("verbose", false));
  EXPECT_TRUE(evolution.Flag("cache", true));
  EXPECT_TRUE(root.Has("seed"));
  EXPECT_FALSE(root.Has("label"));
  EXPECT_NO_THROW(root.Finish());
}

TEST(ConfigNode, NumberFormats) {
  ConfigNode root = Parse("a: 1e-3\nb: -2\nc: .5\nd: 3\n");
  EXPECT_EQ(root.Number("a", 0, -10, 10), 1e-3);
  EXPECT_EQ(root.Number("b", 0, -10, 10), -2.0);
  EXPECT_EQ(root.Number("c", 0, -10, 10), 0.5);
  EXPECT_EQ(root.Integer("d", 0, -10, 10), 3);
}

TEST(ConfigNode, EffectiveHoldsEveryKeyReadWithDefaults) {
  ConfigNode root = Parse(kConfig);
  root.Text("name", "unnamed");
  ConfigNode evolution = root.Child("evolution");
  evolution.Integer("population", 100, 6, 100000);
  evolution.Integer("elites", 5, 1, 100);
  evolution.Number("mutation_rate", 0.1, 0.0, 1.0);
  evolution.Choice("mode", "exact", {"exact", "fast"});
  evolution.Flag("elitism", false);
  ConfigNode physics = root.Child("physics");  // absent: an empty map with defaults
  physics.Number("timestep", 0.002, 1e-5, 0.1);
  root.Integer("seed", 1, 0, 1000);
  EXPECT_EQ(EmitYaml(root.Effective()),
            "name: first run\n"
            "evolution:\n"
            "  population: 50\n"
            "  elites: 5\n"
            "  mutation_rate: 0.25\n"
            "  mode: fast\n"
            "  elitism: true\n"
            "physics:\n"
            "  timestep: 0.002\n"
            "seed: 7\n");
  // the effective tree reads back to the same values
  ConfigNode again(root.Effective(), "effective.yaml");
  ConfigNode evolution2 = again.Child("evolution");
  EXPECT_EQ(evolution2.Integer("elites", 1, 1, 100), 5);
  EXPECT_TRUE(evolution2.Flag("elitism", false));
  EXPECT_EQ(again.Child("physics").Number("timestep", 1, 0, 1), 0.002);
}

TEST(ConfigNode, EffectiveNumbersAreExact) {
  ConfigNode root = Parse("x: 0.30000000000000004\n");
  root.Number("x", 0, 0, 1);
  root.Number("y", 1.0 / 3.0, 0, 1);
  EXPECT_EQ(EmitYaml(root.Effective()), "x: 0.30000000000000004\ny: 0.3333333333333333\n");
}

TEST(ConfigNode, UnknownKeyListsAllowedKeys) {
  ConfigNode root = Parse(
      "evolution:\n"
      "  population: 50\n"
      "  populaton: 60\n");
  ConfigNode evolution = root.Child("evolution");
  evolution.Integer("population", 100, 6, 1000);
  evolution.Integer("elites", 5, 1, 100);
  const std::string message = InputErrorOf([&] { root.Finish(); });
  EXPECT_THAT(message, HasSubstr("exp.yaml:3:"));
  EXPECT_THAT(message, HasSubstr("unknown key 'evolution.populaton'"));
  EXPECT_THAT(message, HasSubstr("allowed here: elites, population"));
}

TEST(ConfigNode, UnknownTopLevelKey) {
  ConfigNode root = Parse("seed: 1\nsede: 2\n");
  root.Integer("seed", 0, 0, 10);
  const std::string message = InputErrorOf([&] { root.Finish(); });
  EXPECT_THAT(message, HasSubstr("exp.yaml:2:"));
  EXPECT_THAT(message, HasSubstr("unknown key 'sede'; allowed here: seed"));
}

TEST(ConfigNode, UnreadChildMapIsUnknown) {
  ConfigNode root = Parse("seed: 1\nextra:\n  a: 1\n");
  root.Integer("seed", 0, 0, 10);
  EXPECT_THAT(InputErrorOf([&] { root.Finish(); }), HasSubstr("unknown key 'extra'"));
}

TEST(ConfigNode, WrongTypeForANumber) {
  ConfigNode root = Parse("evolution:\n  mutation_rate: abc\n");
  ConfigNode evolution = root.Child("evolution");
  const std::string message = InputErrorOf([&] { evolution.Number("mutation_rate", 0.1, 0, 1); });
  EXPECT_THAT(message, HasSubstr("exp.yaml:2: evolution.mutation_rate:"));
  EXPECT_THAT(message, HasSubstr("must be a number in [0, 1], got 'abc'"));
}

TEST(ConfigNode, TrailingGarbageIsNotANumber) {
  ConfigNode root = Parse("a: 1.5x\nb: 2.5\nc: many\n");
  EXPECT_THAT(InputErrorOf([&] { root.Number("a", 0, 0, 10); }), HasSubstr("got '1.5x'"));
  const std::string message = InputErrorOf([&] { root.Integer("b", 0, 0, 10); });
  EXPECT_THAT(message, HasSubstr("exp.yaml:2: b: must be an integer in [0, 10], got '2.5'"));
  EXPECT_THAT(InputErrorOf([&] { root.Integer("c", 0, 0, 10); }), HasSubstr("got 'many'"));
}

TEST(ConfigNode, OutOfRange) {
  ConfigNode root = Parse("evolution:\n  population: 5\n  mutation_rate: 1.5\n");
  ConfigNode evolution = root.Child("evolution");
  EXPECT_THAT(InputErrorOf([&] { evolution.Integer("population", 100, 6, 100000); }),
              HasSubstr("exp.yaml:2: evolution.population: must be an integer in [6, 100000], "
                        "got 5"));
  EXPECT_THAT(InputErrorOf([&] { evolution.Number("mutation_rate", 0.1, 0, 1); }),
              HasSubstr("exp.yaml:3: evolution.mutation_rate: must be in [0, 1], got 1.5"));
  // the limits themselves are allowed
  ConfigNode edge = Parse("lo: 6\nhi: 1\n");
  EXPECT_EQ(edge.Integer("lo", 0, 6, 10), 6);
  EXPECT_EQ(edge.Number("hi", 0, 0, 1), 1.0);
}

TEST(ConfigNode, MapOrListWhereAValueIsExpected) {
  ConfigNode root = Parse("rate:\n  a: 1\nlist: [1, 2]\n");
  const std::string message = InputErrorOf([&] { root.Number("rate", 0, 0, 1); });
  EXPECT_THAT(message, HasSubstr("exp.yaml:"));
  EXPECT_THAT(message, HasSubstr("rate: must be a single value, not a list or map"));
  EXPECT_THAT(InputErrorOf([&] { root.Text("list", ""); }),
              HasSubstr("exp.yaml:3: list: must be a single value"));
}

TEST(ConfigNode, ValueWhereAMapIsExpected) {
  ConfigNode root = Parse("evolution: 5\n");
  EXPECT_THAT(InputErrorOf([&] { root.Child("evolution"); }),
              HasSubstr("exp.yaml:1: evolution: must be a map of keys"));
}

TEST(ConfigNode, FlagMustBeTrueOrFalse) {
  ConfigNode root = Parse("a:\n  b: yes\n");
  ConfigNode a = root.Child("a");
  EXPECT_THAT(InputErrorOf([&] { a.Flag("b", false); }),
              HasSubstr("exp.yaml:2: a.b: must be true or false, got 'yes'"));
}

TEST(ConfigNode, UnknownChoiceListsAllowedValues) {
  ConfigNode root = Parse("physics:\n  dynamics: wheeled\n  engine: magic\n");
  ConfigNode physics = root.Child("physics");
  EXPECT_EQ(physics.Choice("dynamics", "", {"kinematic", "wheeled", "aquatic"}), "wheeled");
  EXPECT_THAT(InputErrorOf([&] {
                physics.Choice("engine", "euler", {"euler", "rk4"});
              }),
              HasSubstr("exp.yaml:3: physics.engine: unknown value 'magic'; allowed: euler, rk4"));
}

TEST(ConfigNode, MissingRequiredChoice) {
  ConfigNode root = Parse("physics:\n  other: 1\n");
  ConfigNode physics = root.Child("physics");
  const std::string message = InputErrorOf([&] {
    physics.Choice("dynamics", "", {"kinematic", "wheeled", "aquatic"});
  });
  EXPECT_THAT(message, HasSubstr("exp.yaml"));
  EXPECT_THAT(message, HasSubstr("physics.dynamics: is required"));
  EXPECT_THAT(message, HasSubstr("allowed: kinematic, wheeled, aquatic"));
}

TEST(ConfigNode, TopLevelMustBeAMap) {
  EXPECT_THAT(InputErrorOf([] { Parse("- a\n- b\n"); }),
              HasSubstr("exp.yaml:1: the top level must be a map"));
  // an empty document is an empty map
  ConfigNode empty = Parse("");
  EXPECT_EQ(empty.Integer("x", 3, 0, 5), 3);
  EXPECT_NO_THROW(empty.Finish());
}

TEST(ConfigNode, YamlSyntaxErrorNamesFileAndLine) {
  const std::string message = InputErrorOf([] {
    ParseYaml(
        "a: 1\n"
        "b: [1, 2\n"
        "c: 3\n"
        "d: ]\n",
        "configs/broken.yaml");
  });
  EXPECT_THAT(message, HasSubstr("configs/broken.yaml:"));
  EXPECT_THAT(message, HasSubstr("YAML syntax error"));
  const std::string indent = InputErrorOf([] {
    ParseYaml(
        "a: 1\n"
        "b: 2\n"
        "  c: 3\n",
        "indent.yaml");
  });
  EXPECT_THAT(indent, HasSubstr("indent.yaml:3: YAML syntax error"));
}

TEST(ConfigNode, ReadingAMissingKeyDoesNotInsertIt) {
  YAML::Node document = ParseYaml("present: 1\nchild:\n  x: 2\n", "exp.yaml");
  ConfigNode root(document, "exp.yaml");
  EXPECT_EQ(root.Number("present", 0, 0, 10), 1.0);
  EXPECT_EQ(root.Number("absent", 4, 0, 10), 4.0);
  EXPECT_EQ(root.Text("absent_text", "t"), "t");
  EXPECT_FALSE(root.Flag("absent_flag", false));
  EXPECT_EQ(root.Choice("absent_choice", "a", {"a", "b"}), "a");
  EXPECT_FALSE(root.Has("absent"));
  ConfigNode child = root.Child("child");
  EXPECT_EQ(child.Integer("x", 0, 0, 10), 2);
  EXPECT_EQ(child.Integer("absent", 5, 0, 10), 5);
  ConfigNode missing_child = root.Child("missing_child");
  EXPECT_EQ(missing_child.Integer("y", 6, 0, 10), 6);
  EXPECT_NO_THROW(root.Finish());
  // the document itself is untouched (looked at through a const reference, which never inserts)
  const YAML::Node& view = document;
  EXPECT_EQ(view.size(), 2u);
  EXPECT_FALSE(view["absent"].IsDefined());
  EXPECT_FALSE(view["absent_text"].IsDefined());
  EXPECT_FALSE(view["missing_child"].IsDefined());
  EXPECT_EQ(view["child"].size(), 1u);
  EXPECT_FALSE(view["child"]["absent"].IsDefined());
  EXPECT_EQ(EmitYaml(document), "present: 1\nchild:\n  x: 2\n");
}

TEST(ConfigNode, SetYamlPathCreatesNestedMaps) {
  YAML::Node document = ParseYaml("evolution:\n  population: 50\n", "exp.yaml");
  SetYamlPath(document, "evolution.samples", "7", "exp.yaml");
  SetYamlPath(document, "physics.engine.timestep", "0.01", "exp.yaml");
  SetYamlPath(document, "seed", "3", "exp.yaml");
  ConfigNode root(document, "exp.yaml");
  ConfigNode evolution = root.Child("evolution");
  EXPECT_EQ(evolution.Integer("population", 100, 1, 1000), 50);
  EXPECT_EQ(evolution.Integer("samples", 10, 1, 100), 7);
  EXPECT_EQ(root.Child("physics").Child("engine").Number("timestep", 0.002, 0, 1), 0.01);
  EXPECT_EQ(root.Integer("seed", 0, 0, 10), 3);
  EXPECT_NO_THROW(root.Finish());
}

TEST(ConfigNode, SetYamlPathOverridesAnExistingValue) {
  YAML::Node document = ParseYaml("evolution:\n  population: 50\n  samples: 4\n", "exp.yaml");
  SetYamlPath(document, "evolution.population", "80", "exp.yaml");
  ConfigNode root(document, "exp.yaml");
  ConfigNode evolution = root.Child("evolution");
  EXPECT_EQ(evolution.Integer("population", 100, 1, 1000), 80);
  EXPECT_EQ(evolution.Integer("samples", 10, 1, 100), 4);  // siblings kept
  EXPECT_NO_THROW(root.Finish());
}

TEST(ConfigNode, ListOverridesReplaceAList) {
  // a campaign's `evolution.grid: [3, 3]`: read as the flow text "[3, 3]", set back as a list
  ConfigNode campaign(ParseYaml("overrides:\n  evolution.grid: [3, 3]\n  seed: 4\n", "c.yaml"),
                      "c.yaml");
  ConfigNode overrides = campaign.Child("overrides");
  EXPECT_EQ(overrides.ValueText("evolution.grid"), "[3, 3]");
  EXPECT_EQ(overrides.ValueText("seed"), "4");
  EXPECT_NO_THROW(campaign.Finish());
  EXPECT_EQ(EmitYaml(campaign.Effective()), "overrides:\n  evolution.grid: [3, 3]\n  seed: 4\n");
  YAML::Node document = ParseYaml("evolution:\n  grid: [10, 10]\n", "exp.yaml");
  SetYamlPath(document, "evolution.grid", "[3, 3]", "exp.yaml");
  ConfigNode root(document, "exp.yaml");
  EXPECT_EQ(root.Child("evolution").IntegerList("grid", {}, 1, 100), (std::vector<int64_t>{3, 3}));
  // a single value still does not replace a list
  EXPECT_THROW(SetYamlPath(document, "evolution.grid", "3", "exp.yaml"), InputError);
}

// A flag never hides a malformed file: what is not a map on the way is the file's error.
TEST(ConfigNode, SetYamlPathRefusesAScalarOrListOnTheWay) {
  YAML::Node scalar = ParseYaml("seed: 1\nphysics: fast\n", "exp.yaml");
  EXPECT_EQ(InputErrorOf([&] { SetYamlPath(scalar, "physics.timestep", "0.5", "exp.yaml"); }),
            "exp.yaml:2: physics: must be a map of keys, not a single value (the command line "
            "sets physics.timestep)");
  YAML::Node list = ParseYaml("scenario: foraging\nevolution:\n  - 1\n", "exp.yaml");
  EXPECT_EQ(InputErrorOf([&] { SetYamlPath(list, "evolution.generations", "5", "exp.yaml"); }),
            "exp.yaml:3: evolution: must be a map of keys, not a list (the command line sets "
            "evolution.generations)");
  YAML::Node leaf = ParseYaml("evolution:\n  generations: {a: 1}\n", "exp.yaml");
  EXPECT_EQ(InputErrorOf([&] { SetYamlPath(leaf, "evolution.generations", "5", "exp.yaml"); }),
            "exp.yaml:2: evolution.generations: must be a single value, not a map (the command "
            "line sets evolution.generations)");
  // an empty section is no mistake: it becomes a map
  YAML::Node empty = ParseYaml("evolution:\nseed: 2\n", "exp.yaml");
  SetYamlPath(empty, "evolution.generations", "5", "exp.yaml");
  EXPECT_EQ(ConfigNode(empty, "exp.yaml").Child("evolution").Integer("generations", 1, 1, 9), 5);
}

TEST(ConfigNode, SetYamlPathRefusesATopLevelThatIsNoMap) {
  // was yaml-cpp's "operator[] call on a scalar"
  YAML::Node scalar = ParseYaml("hello\n", "exp.yaml");
  EXPECT_EQ(InputErrorOf([&] { SetYamlPath(scalar, "evolution.generations", "5", "exp.yaml"); }),
            "exp.yaml:1: the top level must be a map of keys, not a single value (the command "
            "line sets evolution.generations)");
  YAML::Node list = ParseYaml("- a\n- b\n", "exp.yaml");
  EXPECT_EQ(InputErrorOf([&] { SetYamlPath(list, "seed", "5", "exp.yaml"); }),
            "exp.yaml:1: the top level must be a map of keys, not a list (the command line sets "
            "seed)");
}

TEST(ConfigNode, OverriddenNewKeyReportsCommandLine) {
  YAML::Node document = ParseYaml("evolution:\n  population: 50\n", "exp.yaml");
  SetYamlPath(document, "evolution.samples", "0", "exp.yaml");
  SetYamlPath(document, "physics.timestep", "fast", "exp.yaml");
  ConfigNode root(document, "exp.yaml");
  EXPECT_THAT(InputErrorOf([&] { root.Child("evolution").Integer("samples", 10, 1, 100); }),
              HasSubstr("exp.yaml (command line): evolution.samples: must be an integer in "
                        "[1, 100], got 0"));
  EXPECT_THAT(InputErrorOf([&] { root.Child("physics").Number("timestep", 0.002, 0, 1); }),
              HasSubstr("exp.yaml (command line): physics.timestep: must be a number"));
}

TEST(ConfigNode, OverriddenExistingValueReportsCommandLine) {
  // the bad value came from the command line, not from line 2 of the file
  YAML::Node document = ParseYaml("evolution:\n  population: 50\n", "exp.yaml");
  SetYamlPath(document, "evolution.population", "many", "exp.yaml");
  ConfigNode root(document, "exp.yaml");
  ConfigNode evolution = root.Child("evolution");
  const std::string message = InputErrorOf([&] { evolution.Integer("population", 100, 6, 1000); });
  EXPECT_THAT(message, HasSubstr("got 'many'"));
  EXPECT_THAT(message, HasSubstr("exp.yaml (command line): evolution.population:"));
  EXPECT_THAT(message, Not(HasSubstr("exp.yaml:2")));
}

TEST(ConfigNode, WhereNamesFileLineAndPath) {
  ConfigNode root = Parse("a:\n  b:\n    c: 1\n");
  ConfigNode b = root.Child("a").Child("b");
  EXPECT_EQ(b.Where("c"), "exp.yaml:3: a.b.c");
  EXPECT_EQ(b.Where("d"), "exp.yaml: a.b.d");
}

// --- hostile YAML ------------------------------------------------------------------------------

TEST(ConfigNode, DuplicateKeyNamesBothLines) {
  // yaml-cpp keeps both; a read would take the first one silently
  EXPECT_EQ(InputErrorOf([] { ParseYaml("runs: 1\nseed: 2\nruns: 3\n", "c.yaml"); }),
            "c.yaml:3: duplicate key 'runs' (first at c.yaml:1); each key may appear once in a "
            "map");
  EXPECT_EQ(InputErrorOf([] {
              ParseYaml("evolution:\n  population: 10\n  samples: 2\n  population: 20\n", "c.yaml");
            }),
            "c.yaml:4: duplicate key 'evolution.population' (first at c.yaml:2); each key may "
            "appear once in a map");
  EXPECT_EQ(InputErrorOf([] { ParseYaml("sensors:\n  prey: {count: 4, count: 5}\n", "c.yaml"); }),
            "c.yaml:2: duplicate key 'sensors.prey.count' (first at c.yaml:2); each key may "
            "appear once in a map");
  // the same key in two maps is fine
  EXPECT_NO_THROW(ParseYaml("a: {x: 1}\nb: {x: 2}\n", "c.yaml"));
}

TEST(ConfigNode, DeepNestingIsRefusedWithFileAndLine) {
  // flow lists past yaml-cpp's own guard (500 levels) and past ours (64)
  const std::string message = InputErrorOf(
      [] { ParseYaml("seed: 1\nscenario: " + std::string(100000, '['), "deep.yaml"); });
  EXPECT_EQ(message,
            "deep.yaml:2: lists and maps nested more than 64 levels deep (a swarmsense "
            "file needs a few)");
  // the line where the 65th level opens, over several lines
  EXPECT_EQ(InputErrorOf([] {
              ParseYaml("a: [\n" + std::string(70, '[') + std::string(71, ']') + "\n", "d.yaml");
            }),
            "d.yaml:2: lists and maps nested more than 64 levels deep (a swarmsense file needs a "
            "few)");
  // brackets inside quotes, comments and plain scalars open nothing
  EXPECT_NO_THROW(ParseYaml("a: \"" + std::string(100, '[') + "\"\nb: x" + std::string(100, '[') +
                                "\n# " + std::string(100, '{') + "\nc: 'it''s [[['\n",
                            "q.yaml"));
  // block maps, one level a line
  std::string block;
  for (int i = 0; i < 80; ++i) block += std::string(2 * i, ' ') + "k" + std::to_string(i) + ":\n";
  EXPECT_THAT(InputErrorOf([&] { ParseYaml(block + std::string(160, ' ') + "x: 1\n", "b.yaml"); }),
              HasSubstr("b.yaml:65: k0.k1."));
  // 60 levels are fine
  EXPECT_NO_THROW(ParseYaml("a: " + std::string(60, '[') + std::string(60, ']') + "\n", "ok.yaml"));
}

TEST(ConfigNode, AliasesAreWalkedOnce) {
  // a list that holds itself, and a billion-laughs ladder, parse at once
  EXPECT_NO_THROW(ParseYaml("a: &x [1, *x]\n", "alias.yaml"));
  std::string ladder = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 30; ++i) {
    // built by appending: GCC 12 warns falsely on "l" + ...
    const std::string name = std::to_string(i), previous = std::to_string(i - 1);
    ladder.append("l").append(name).append(": &l").append(name).append(" [");
    for (int k = 0; k < 10; ++k) ladder.append(k ? ", *l" : "*l").append(previous);
    ladder += "]\n";
  }
  EXPECT_NO_THROW(ParseYaml(ladder, "laughs.yaml"));
}

TEST(ConfigNode, HugeValueIsCutInMessages) {
  const std::string huge(1000000, '7');
  const std::string message = InputErrorOf([&] {
    ConfigNode root(ParseYaml("seed: x" + huge + "\n", "big.yaml"), "big.yaml");
    root.Integer("seed", 1, 0, 10);
  });
  EXPECT_EQ(message, "big.yaml:1: seed: must be an integer in [0, 10], got 'x" +
                         std::string(79, '7') + "...'");
  // an unknown key's name, and line breaks in a value
  const std::string key = InputErrorOf([&] {
    ConfigNode root(ParseYaml("k" + huge + ": 1\n", "big.yaml"), "big.yaml");
    root.Finish();
  });
  EXPECT_LT(key.size(), 300u) << key.substr(0, 300);
  EXPECT_EQ(InputErrorOf([] {
              ConfigNode root(ParseYaml("mode: |\n  one\n  two\n", "m.yaml"), "m.yaml");
              root.Choice("mode", "a", {"a", "b"});
            }),
            "m.yaml:1: mode: unknown value 'one?two?'; allowed: a, b");
}

TEST(ConfigNode, SecondDocumentIsRefused) {
  EXPECT_EQ(InputErrorOf([] { ParseYaml("seed: 1\n---\nseed: 2\n", "two.yaml"); }),
            "two.yaml:3: a second YAML document (after '---'); a swarmsense file holds one");
}

TEST(ConfigNode, TopLevelScalarNamesItsLine) {
  EXPECT_EQ(InputErrorOf([] { Parse("\nhello\n", "s.yaml"); }),
            "s.yaml:2: the top level must be a map of keys");
}

}  // namespace
}  // namespace swarmsense
