// The scenario table (scenarios/registry.h) row by row: each row says everything the CLI, the
// report and the tests read from it (a description, fidelities the scenario's reader really
// accepts, a task term among its terms, its driven bodies), each has configs in
// configs/<name>/ that load as that scenario, and `help`, `scenarios` and `scenarios --json`
// list every row. A new scenario whose row lacks any of it fails here.
#include "scenarios/registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "src/run/experiment_config.h"
#include "tests/cli/cli_runner.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::InputErrorOf;
using testing::RunSwarmsense;
using testing::ScenarioConfigs;
using testing::SourcePath;
using testing::TempDir;

// "a, b" and "\"a\",\"b\"": a list as the text and the JSON of `scenarios` write it.
std::string Listed(const std::vector<std::string>& words, const std::string& quote,
                   const std::string& separator) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : separator) + quote + w + quote;
  return text;
}

bool Contains(const std::vector<std::string>& list, const std::string& word) {
  return std::find(list.begin(), list.end(), word) != list.end();
}

// `config` loaded in `fidelity` (its own when empty), 10 control steps long.
Experiment Load(const std::string& config, const std::string& fidelity = "") {
  ConfigOverrides overrides = {{"trial.steps", "10"}};
  if (!fidelity.empty()) overrides.push_back({"fidelity", fidelity});
  return LoadExperiment(SourcePath(config), overrides, ScenarioNames(), MakeScenario);
}

TEST(ScenarioTable, EveryRowIsFilledIn) {
  ASSERT_FALSE(ScenarioTable().empty());
  std::set<std::string> names;
  for (const ScenarioRow& row : ScenarioTable()) {
    SCOPED_TRACE(row.name);
    // a name a YAML scalar and a folder can carry, once
    EXPECT_FALSE(row.name.empty());
    EXPECT_EQ(row.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_"),
              std::string::npos);
    EXPECT_TRUE(names.insert(row.name).second) << "listed twice";
    // one line that `swarmsense scenarios` prints indented by 2 within 100 columns
    EXPECT_FALSE(row.description.empty());
    EXPECT_EQ(row.description.find('\n'), std::string::npos);
    EXPECT_LE(row.description.size(), 98u);
    // fidelities among diff_drive.h's, each once
    EXPECT_FALSE(row.fidelities.empty());
    for (const std::string& f : row.fidelities) EXPECT_TRUE(Contains(FidelityNames(), f)) << f;
    EXPECT_EQ(std::set<std::string>(row.fidelities.begin(), row.fidelities.end()).size(),
              row.fidelities.size());
    EXPECT_NE(row.make, nullptr);
    EXPECT_NE(row.drive_bodies, nullptr);
    EXPECT_EQ(&FindScenarioRow(row.name), &row);
  }
}

TEST(ScenarioTable, UnknownNameIsAnInputError) {
  EXPECT_EQ(InputErrorOf([] { FindScenarioRow("forage"); }), "unknown scenario 'forage'");
}

TEST(ScenarioTable, EveryRowsConfigsLoadAsItsScenario) {
  for (const ScenarioRow& row : ScenarioTable()) {
    SCOPED_TRACE(row.name);
    const std::vector<std::string> configs = ScenarioConfigs(row.name);
    ASSERT_FALSE(configs.empty()) << "no configs/" << row.name << "/*.yaml";
    for (const std::string& config : configs) {
      SCOPED_TRACE(config);
      const Experiment e = Load(config);
      EXPECT_EQ(e.scenario->Name(), row.name);
      // the report's task term is one of the scenario's terms (evaluation.csv's columns)
      if (!row.task_term.empty()) {
        EXPECT_TRUE(Contains(e.scenario->TermNames(), row.task_term)) << row.task_term;
      }
      // every body the row names drives, at a speed above 0
      auto episode = e.scenario->NewEpisode();
      e.scenario->Begin(*episode, Genome(e.scenario->GenomeLength(), 0.0), TrialId(1));
      const std::vector<DriveBody> bodies = row.drive_bodies(*e.scenario, *episode);
      EXPECT_FALSE(bodies.empty());
      for (const DriveBody& b : bodies) {
        EXPECT_NE(b.drive, nullptr) << b.name;
        EXPECT_GT(b.max_speed, 0) << b.name;
      }
    }
  }
}

TEST(ScenarioTable, FidelitiesAreThoseTheReaderAccepts) {
  // the first config in each of FidelityNames(): loads in the row's fidelities, is refused
  // naming them in the others (the intruder task has no wheels on water)
  for (const ScenarioRow& row : ScenarioTable()) {
    SCOPED_TRACE(row.name);
    const std::string config = ScenarioConfigs(row.name).at(0);
    for (const std::string& fidelity : FidelityNames()) {
      if (Contains(row.fidelities, fidelity)) {
        EXPECT_NO_THROW(Load(config, fidelity)) << fidelity;
        continue;
      }
      const std::string refused = InputErrorOf([&] { Load(config, fidelity); });
      EXPECT_NE(refused.find("has no " + fidelity +
                             " fidelity; it has: " + Listed(row.fidelities, "", ", ")),
                std::string::npos)
          << refused;
    }
  }
}

TEST(ScenarioTable, HelpAndTheScenariosVerbListEveryRow) {
  TempDir tmp;
  const testing::Outcome help = RunSwarmsense({"help"}, tmp.path("help"));
  const testing::Outcome text = RunSwarmsense({"scenarios"}, tmp.path("text"));
  const testing::Outcome json = RunSwarmsense({"scenarios", "--json"}, tmp.path("json"));
  for (const testing::Outcome& o : {help, text, json}) ASSERT_EQ(o.code, 0) << o.err;
  // evolve's usage names them all, in the table's order
  EXPECT_NE(help.out.find("      " + JoinedScenarioNames() + "\n"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("  swarmsense scenarios [--json]\n"), std::string::npos);
  std::string expected_text;
  for (const ScenarioRow& row : ScenarioTable()) {
    SCOPED_TRACE(row.name);
    expected_text +=
        row.name + ": " + Listed(row.fidelities, "", ", ") + "\n  " + row.description + "\n";
    // the report reads these fields (report/scenario_table.py)
    EXPECT_NE(json.out.find("{\"name\":\"" + row.name + "\","), std::string::npos) << json.out;
    EXPECT_NE(json.out.find("\"fidelities\":[" + Listed(row.fidelities, "\"", ",") +
                            "],\"fitness_unit\":\"" + row.fitness_unit + "\",\"task_term\":\"" +
                            row.task_term + "\"}"),
              std::string::npos)
        << json.out;
  }
  EXPECT_EQ(text.out, expected_text);
  // one line per row, in a JSON array
  EXPECT_EQ(json.out.front(), '[');
  EXPECT_EQ(json.out.substr(json.out.size() - 2), "]\n");
  EXPECT_EQ(std::count(json.out.begin(), json.out.end(), '\n'),
            static_cast<long>(ScenarioTable().size()));
}

}  // namespace
}  // namespace swarmsense
