// A transfer card's numbers on samples small enough to count by hand: drop, A12 and its
// paired bootstrap interval, the Mann-Whitney p, the CSV's columns, the YAML's round trip.
#include "src/run/transfer_card.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/core/files.h"
#include "src/core/input_error.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

const std::vector<double> kBaseline = {2, 3, 4, 5};
const std::vector<double> kTarget = {1, 2, 3, 4};

TEST(TransferCard, DropAndA12ByHand) {
  const CardRow row = MakeCardRow("wheeled", "fidelity", 1, kTarget, kBaseline, 1);
  // means 2.5 against 3.5: drop (3.5 - 2.5) / 3.5
  EXPECT_DOUBLE_EQ(row.fitness.mean, 2.5);
  EXPECT_DOUBLE_EQ(row.drop, 1.0 / 3.5);
  // of the 16 pairs (target, baseline), 3 greater (3>2, 4>2, 4>3) and 3 ties: (3 + 1.5) / 16
  EXPECT_DOUBLE_EQ(row.a12, 4.5 / 16);
  // scipy.stats.mannwhitneyu([1,2,3,4], [2,3,4,5], method="asymptotic").pvalue
  EXPECT_NEAR(row.p, 0.3778216371000638, 1e-12);
  EXPECT_LE(row.a12_low, row.a12);
  EXPECT_GE(row.a12_high, row.a12);
  EXPECT_LT(row.a12_low, row.a12_high);
}

TEST(TransferCard, BaselineRowIsTheReference) {
  const CardRow row = MakeCardRow("kinematic", "fidelity", 0, kBaseline, {}, 1);
  EXPECT_DOUBLE_EQ(row.fitness.mean, 3.5);
  EXPECT_EQ(row.drop, 0);
  EXPECT_EQ(row.a12, 0.5);
  EXPECT_EQ(row.a12_low, 0.5);
  EXPECT_EQ(row.a12_high, 0.5);
  EXPECT_EQ(row.p, 1);
}

TEST(TransferCard, IntervalResamplesPairs) {
  // the same values on the same seeds: every resample of pairs ties, A12 exactly 0.5 (a
  // resampling of each group on its own would spread around 0.5)
  const A12Interval same = PairedA12Interval(kBaseline, kBaseline, 500, 9);
  EXPECT_EQ(same.a12, 0.5);
  EXPECT_EQ(same.low, 0.5);
  EXPECT_EQ(same.high, 0.5);
  // every target above every baseline value: A12 = 1 in every resample
  const std::vector<double> far = {12, 13, 14, 15};
  const A12Interval above = PairedA12Interval(far, kBaseline, 500, 9);
  EXPECT_EQ(above.a12, 1);
  EXPECT_EQ(above.low, 1);
  EXPECT_EQ(above.high, 1);
  // one seed, one interval
  const A12Interval a = PairedA12Interval(kTarget, kBaseline, 500, 9);
  const A12Interval b = PairedA12Interval(kTarget, kBaseline, 500, 9);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
}

TEST(TransferCard, DropOfAZeroBaselineIsNan) {
  const CardRow row = MakeCardRow("wheeled", "fidelity", 1, kTarget, std::vector<double>{-1, 1}, 1);
  EXPECT_TRUE(std::isnan(row.drop));
}

TEST(TransferCard, CsvColumns) {
  CardRow base = MakeCardRow("kinematic", "fidelity", 0, kBaseline, {}, 1);
  CardRow reality = MakeCardRow("reality_01", "pseudo_reality", 3, kTarget, kBaseline, 1);
  const std::string csv = TransferCardCsv({base, reality});
  const std::string header = "target,kind,mean,sd,drop,a12,a12_low,a12_high,p\n";
  ASSERT_EQ(csv.substr(0, header.size()), header);
  // the baseline: mean 3.5, sd of 2,3,4,5 = sqrt(5/3)
  const std::string first =
      csv.substr(header.size(), csv.find('\n', header.size()) - header.size() + 1);
  EXPECT_EQ(first,
            "kinematic,fidelity,3.5," + ExactDouble(std::sqrt(5.0 / 3.0)) + ",0,0.5,0.5,0.5,1\n");
  EXPECT_NE(csv.find("\nreality_01,pseudo_reality,2.5,"), std::string::npos) << csv;
}

TEST(TransferCard, YamlReadsBackBitForBit) {
  CardRecord record;
  record.run_dir = "runs/a b";
  record.genome = "runs/a b/best.txt";
  record.scenario = "foraging";
  record.evolved_fidelity = "wheeled";
  record.samples = 7;
  record.seed = 18446744073709551615ull;
  record.realities = {DrawPseudoReality(2, 0, Fidelity::kWheeled),
                      DrawPseudoReality(2, 1, Fidelity::kWheeled)};
  const testing::TempDir dir;
  const std::string path = dir.path("transfer_card.yaml");
  WriteFileAtomically(path, TransferCardYaml(record));
  const CardRecord back = ReadTransferCardYaml(path);
  EXPECT_EQ(back.run_dir, "runs/a b");
  EXPECT_EQ(back.samples, 7);
  EXPECT_EQ(back.seed, record.seed);
  ASSERT_EQ(back.realities.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const DrawnReality& a = record.realities[k];
    const DrawnReality& b = back.realities[k];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.physics.mass_scale, b.physics.mass_scale);
    EXPECT_EQ(a.physics.gain, b.physics.gain);
    EXPECT_EQ(a.physics.mismatch, b.physics.mismatch);
    EXPECT_EQ(a.physics.friction_scale, b.physics.friction_scale);
    EXPECT_EQ(a.physics.drag_scale, b.physics.drag_scale);
    EXPECT_EQ(a.sensor_noise, b.sensor_noise);
    EXPECT_EQ(a.physics.latency_steps, b.physics.latency_steps);
  }
  // a file that is not a card is refused, naming the file and the key
  WriteFileAtomically(path, "run: x\n");
  try {
    ReadTransferCardYaml(path);
    FAIL() << "a card without genome was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": genome is missing"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace swarmsense
