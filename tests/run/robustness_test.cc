// `--sweep KEY=v1,v2,...` parsing and the robustness CSV (src/run/robustness.h).
#include "src/run/robustness.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "src/core/input_error.h"
#include "tests/run/fitness_trials.h"

namespace swarmsense {
namespace {

TEST(FaultSweep, ParsesKeyAndLevelsWithOrWithoutThePrefix) {
  const FaultSweep a = ParseFaultSweep("communication.loss=0,0.1,0.25,0.5");
  EXPECT_EQ(a.key, "communication.loss");
  EXPECT_EQ(a.levels, (std::vector<std::string>{"0", "0.1", "0.25", "0.5"}));
  EXPECT_EQ(a.Override(2), (ConfigOverride{"faults.communication.loss", "0.25"}));
  const FaultSweep b = ParseFaultSweep("faults.robots.stop_fraction=0,0.5");
  EXPECT_EQ(b.key, "robots.stop_fraction");
  EXPECT_EQ(b.levels.size(), 2u);
}

TEST(FaultSweep, RefusesMalformedSweeps) {
  for (const char* bad : {"communication.loss", "communication.loss=0", "communication.loss=0,,1",
                          "communication.loss=0,1,", "=0,1", "communication..loss=0,1", ".loss=0,1",
                          "communication.loss.=0,1", "comm loss=0,1"})
    EXPECT_THROW(ParseFaultSweep(bad), InputError) << bad;
}

TEST(FaultSweep, AtMostAHundredLevels) {
  // 100 levels 0,1,...,99 pass; 101 and 10,000 are refused before any scenario is compiled
  std::string levels = "0";
  for (int i = 1; i < 100; ++i) levels.append(",").append(std::to_string(i));
  EXPECT_EQ(ParseFaultSweep("communication.loss=" + levels).levels.size(), 100u);
  try {
    ParseFaultSweep("communication.loss=" + levels + ",100");
    FAIL() << "101 levels were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--sweep: at most 100 values (each is a compiled copy of the scenario), got 101; "
              "sweep fewer levels, or in parts");
  }
  std::string many = "0";
  for (int i = 1; i < 10000; ++i) many += ",0";
  EXPECT_THROW(ParseFaultSweep("communication.loss=" + many), InputError);
}

TEST(FaultSweep, CsvRowsAgainstTheFirstLevel) {
  // levels 0 and 0.5 with fitnesses {1, 2, 3} and {0, 1, 2}: means 2 and 1, drop 50 %;
  // U of {0, 1, 2} against {1, 2, 3}: pairs won 0 + 0.5 + 0.5 + 1 + 0.5 + ... see below
  const FaultSweep sweep = ParseFaultSweep("communication.loss=0,0.5");
  const auto trials = testing::FitnessTrials;
  std::vector<TransferRow> rows;
  rows.push_back(CompareTransfer("0", trials({1, 2, 3}), nullptr));
  rows.push_back(CompareTransfer("0.5", trials({0, 1, 2}), &rows[0]));
  const std::string csv = RobustnessCsv(sweep, rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "key,level,samples,failed,mean,sd,median,drop_percent,u,p,effect");
  EXPECT_NE(csv.find("\ncommunication.loss,0,3,0,2,1,2,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ncommunication.loss,0.5,3,0,1,1,1,50,"), std::string::npos) << csv;
  // U of {0,1,2} vs {1,2,3}: 0 beats none (0), 1 ties 1 (0.5), 2 beats 1 and ties 2 (1.5): 2
  EXPECT_NE(csv.find(",50,2,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace swarmsense
