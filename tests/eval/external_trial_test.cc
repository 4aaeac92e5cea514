// ExternalTrial (src/eval/external_trial.h): a trial whose robots act on outputs given from
// outside is RunTrial's trial bit for bit when those outputs are what each robot's network
// computes from the inputs ExternalTrial shows, in every scenario; and bad calls are refused.
#include "src/eval/external_trial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/registry.h"
#include "src/control/ctrnn.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/eval/trial.h"
#include "src/evolution/ga.h"
#include "src/run/experiment_config.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::SourcePath;

struct Case {
  std::string config;
  ConfigOverrides keys;  // beyond the file's: short, eventful trials
  int sample;            // its condition (experiment B has several)
};

// gtest prints a case by its config file.
void PrintTo(const Case& c, std::ostream* os) { *os << c.config; }

Experiment Load(const Case& c) {
  ConfigOverrides keys = {{"trial.steps", "60"}};  // the case's keys may shorten it more
  keys.insert(keys.end(), c.keys.begin(), c.keys.end());
  return LoadExperiment(SourcePath(c.config), keys, ScenarioNames(), MakeScenario);
}

// The trial driven from outside, every robot's outputs from a network of its own decoded from
// `genome`; its trace as TraceTrial writes one (header, then a row after every step).
std::string DriveFromOutside(const Scenario& scenario, const Genome& genome, const TrialId& id,
                             TrialResult* result) {
  ExternalTrial trial(scenario, genome);
  trial.Begin(id);
  const TrialStateLayout& layout = trial.layout();
  CtrnnLayout sizes{trial.inputs(), layout.hidden, trial.outputs(), 0};
  sizes.extra_genes = scenario.GenomeLength() - sizes.NetworkGenes();
  std::vector<Ctrnn> networks(trial.robots(), Ctrnn(sizes, CtrnnOptions(), genome));
  std::ostringstream trace;
  const std::vector<std::string> columns = scenario.TraceColumns();
  for (size_t i = 0; i < columns.size(); ++i) trace << (i ? "," : "") << columns[i];
  trace << "\n";
  std::vector<double> row, outputs;
  while (!trial.over()) {
    outputs.clear();
    for (int r = 0; r < trial.robots(); ++r) {
      const auto out = networks[r].Step(trial.Inputs().subspan(r * trial.inputs(), trial.inputs()));
      outputs.insert(outputs.end(), out.begin(), out.end());
    }
    trial.Step(outputs, [&](const Episode& ep) {
      scenario.TraceRow(ep, &row);
      for (size_t i = 0; i < row.size(); ++i) trace << (i ? "," : "") << ExactDouble(row[i]);
      trace << "\n";
    });
  }
  *result = trial.Result();
  return trace.str();
}

class ExternalTrialTest : public ::testing::TestWithParam<Case> {};

TEST_P(ExternalTrialTest, OutsideNetworksGiveRunTrialsTrial) {
  const Experiment e = Load(GetParam());
  const Genome genome = InitialPopulation(e.evolution, e.scenario->GenomeLength(), 1)[0];
  const TrialId id(12345, GetParam().sample);
  TrialResult want, got;
  const std::string want_trace = TraceTrial(*e.scenario, genome, id, &want);
  const std::string got_trace = DriveFromOutside(*e.scenario, genome, id, &got);
  EXPECT_EQ(got_trace, want_trace);
  EXPECT_EQ(got.fitness, want.fitness);
  EXPECT_EQ(got.terms, want.terms);
  EXPECT_EQ(got.seed, 12345u);
  EXPECT_EQ(got.sample, GetParam().sample);
  EXPECT_FALSE(got.failed);
  // the trace has a row per step: the trial went all 60 steps
  EXPECT_EQ(std::count(got_trace.begin(), got_trace.end(), '\n'), 61);
}

// Every registered scenario's first config, with the keys that make its 60 steps eventful
// where its own are not (experiment B in a 4 m arena with 2 m eyes, on condition 1: 5 robots,
// 5 preys; experiment C's clusters within 6 m), then experiment A's genome-encoded sensors.
std::vector<Case> Cases() {
  const std::map<std::string, Case> eventful = {
      {"predator_prey", {"", {{"arena.size", "4"}, {"sensors.eyes.range", "2"}}, 1}},
      {"nest_foraging", {"", {{"world.area", "12"}}, 0}}};
  std::vector<Case> cases;
  for (const ScenarioRow& row : ScenarioTable()) {
    const auto it = eventful.find(row.name);
    Case c = it == eventful.end() ? Case{"", {}, 0} : it->second;
    c.config = testing::ScenarioConfigs(row.name).at(0);
    cases.push_back(c);
  }
  cases.push_back({"configs/foraging/genome.yaml", {}, 0});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryScenario, ExternalTrialTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           // "foraging_dynamic" for configs/foraging/dynamic.yaml
                           std::string name =
                               info.param.config.substr(8, info.param.config.size() - 8 - 5);
                           std::replace(name.begin(), name.end(), '/', '_');
                           return name;
                         });

TEST(ExternalTrial, SizesFollowTheCondition) {
  // experiment B's condition 1 is "5 robots, 5 preys" (the robots its predators), 2 wheel outputs
  // each
  const Experiment e = Load({"configs/predator_prey/collective.yaml", {}, 1});
  ExternalTrial trial(*e.scenario, Genome(e.scenario->GenomeLength(), 0.0));
  trial.Begin(TrialId(7, 1));
  EXPECT_EQ(e.scenario->ConditionName(1), "5 robots, 5 preys");
  EXPECT_EQ(trial.robots(), 5);
  EXPECT_EQ(trial.outputs(), 2);
  EXPECT_EQ(static_cast<int>(trial.Inputs().size()), 5 * trial.inputs());
  EXPECT_EQ(trial.step(), 0);
  EXPECT_FALSE(trial.over());
}

TEST(ExternalTrial, RobotsActOnTheOutputsGiven) {
  // experiment A, kinematic: wheels at 0.5 stand still ((0.5 - 0.5) * 2 * max_speed, noise
  // multiplies 0); range 1.0 and opening 0.25 of 3 m and 90 deg take effect from the next step
  const Experiment e = Load({"configs/foraging/dynamic.yaml", {{"trial.steps", "3"}}, 0});
  ExternalTrial trial(*e.scenario, Genome(e.scenario->GenomeLength(), 0.0));
  trial.Begin(TrialId(7));
  const std::vector<std::string> columns = e.scenario->TraceColumns();
  const auto column = [&columns](const std::string& name) {
    return std::find(columns.begin(), columns.end(), name) - columns.begin();
  };
  std::vector<std::vector<double>> rows;
  while (!trial.over())
    trial.Step(std::vector<double>{0.5, 0.5, 0.0, 1.0, 0.25},
               [&](const Episode& ep) { e.scenario->TraceRow(ep, &rows.emplace_back()); });
  ASSERT_EQ(rows.size(), 3u);
  for (const std::vector<double>& row : rows) {
    EXPECT_EQ(row[column("x")], 0.0);
    EXPECT_EQ(row[column("y")], 0.0);
    EXPECT_EQ(row[column("wheel_left")], 0.0);
    EXPECT_EQ(row[column("actuator")], 0.0);
  }
  EXPECT_EQ(rows[2][column("range")], 3.0);
  EXPECT_EQ(rows[2][column("opening_deg")], 22.5);
}

TEST(ExternalTrial, RefusesAWrongOutputCountAndAStepAfterTheEnd) {
  const Experiment e = Load({"configs/foraging/dynamic.yaml", {{"trial.steps", "2"}}, 0});
  ExternalTrial trial(*e.scenario, Genome(e.scenario->GenomeLength(), 0.0));
  trial.Begin(TrialId(7));
  // 5 outputs in the dynamic setup: wheels, actuator, range, opening
  try {
    trial.Step(std::vector<double>(4, 0.5));
    FAIL() << "4 outputs were taken";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("needs 5 outputs (1 robots x 5), got 4"),
              std::string::npos)
        << error.what();
  }
  EXPECT_EQ(trial.step(), 0);
  trial.Step(std::vector<double>(5, 0.5));
  trial.Step(std::vector<double>(5, 0.5));
  EXPECT_TRUE(trial.over());
  EXPECT_EQ(trial.step(), 2);
  EXPECT_THROW(trial.Step(std::vector<double>(5, 0.5)), std::logic_error);
}

}  // namespace
}  // namespace swarmsense
