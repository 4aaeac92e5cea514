// Each fault's effect on readings and wheels against hand values, and its draws from the
// trial's seed (src/faults/trial_faults.h).
#include "src/faults/trial_faults.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <vector>

namespace swarmsense {
namespace {

constexpr double kDt = 0.1;  // s per control step

// Two proximity sensors and one bearing reading per robot.
const std::vector<InputKind> kKinds = {InputKind::kProximity, InputKind::kProximity,
                                       InputKind::kReading};

TEST(TrialFaults, NoSensorFaultLeavesEveryReadingAlone) {
  TrialFaults faults;
  faults.Draw(FaultConfig{}, 7, 3, kKinds, 100, kDt);
  std::vector<double> readings = {0.25, 0.0, 0.75};
  faults.ApplySensors(1, 5, readings);
  EXPECT_EQ(readings, (std::vector<double>{0.25, 0.0, 0.75}));
}

TEST(TrialFaults, DeadSensorReadsZero) {
  FaultConfig c;
  c.sensors.failure_probability = 1;  // every sensor fails, from t = 0
  TrialFaults faults;
  faults.Draw(c, 7, 2, kKinds, 100, kDt);
  std::vector<double> readings = {0.5, 0.3, 0.9};
  faults.ApplySensors(0, 0, readings);
  EXPECT_EQ(readings, (std::vector<double>{0, 0, 0}));
}

TEST(TrialFaults, StuckSensorKeepsItsReadingFromItsFailureOn) {
  // failure_time 0.2 s = step 2: steps 0 and 1 read true, step 2 sticks at 0.7
  FaultConfig c;
  c.sensors.failure_probability = 1;
  c.sensors.failure_mode = SensorFailure::kStuck;
  c.sensors.failure_time = 0.2;
  TrialFaults faults;
  faults.Draw(c, 7, 1, kKinds, 100, kDt);
  std::vector<double> r = {0.1, 0.2, 0.3};
  faults.ApplySensors(0, 1, r);
  EXPECT_EQ(r, (std::vector<double>{0.1, 0.2, 0.3}));
  r = {0.7, 0.6, 0.5};
  faults.ApplySensors(0, 2, r);
  EXPECT_EQ(r, (std::vector<double>{0.7, 0.6, 0.5}));
  r = {0.0, 0.9, 0.1};
  faults.ApplySensors(0, 3, r);
  EXPECT_EQ(r, (std::vector<double>{0.7, 0.6, 0.5}));
}

TEST(TrialFaults, FailureProbabilityZeroNeverFails) {
  FaultConfig c;
  c.sensors.failure_probability = 0;
  c.sensors.bias_sd = 1e-9;  // sensor faults on, but no failure
  TrialFaults faults;
  faults.Draw(c, 7, 50, kKinds, 100, kDt);
  for (char failed : faults.failed()) EXPECT_EQ(failed, 0);
}

TEST(TrialFaults, BiasIsConstantPerSensorAndClamped) {
  FaultConfig c;
  c.sensors.bias_sd = 0.1;
  TrialFaults faults;
  faults.Draw(c, 11, 2, kKinds, 100, kDt);
  const std::vector<double>& b = faults.biases();
  ASSERT_EQ(b.size(), 6u);
  // robot 1's sensors are b[3], b[4], b[5]; every step alike
  for (int step : {0, 50}) {
    std::vector<double> r = {0.5, 0.5, 0.5};
    faults.ApplySensors(1, step, r);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(r[k], 0.5 + b[3 + k]);
  }
  // a reading of 1 with a positive bias stays 1, of 0 with a negative one stays 0
  std::vector<double> r = {1.0, 1.0, 1.0};
  faults.ApplySensors(1, 0, r);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(r[k], std::min(1.0, 1.0 + b[3 + k]));
}

TEST(TrialFaults, RangeErrorMovesASeenTargetAsIfTheRangeWereScaled) {
  // a target at half range (p = 0.5) with the range scaled by s reads 1 - 0.5 / s; nothing seen
  // stays 0; the bearing reading (kReading) is untouched
  FaultConfig c;
  c.sensors.range_sd = 0.2;
  TrialFaults faults;
  faults.Draw(c, 5, 1, kKinds, 100, kDt);
  const double s = faults.range_scales()[0];
  EXPECT_NE(s, 1.0);
  std::vector<double> r = {0.5, 0.0, 0.5};
  faults.ApplySensors(0, 0, r);
  EXPECT_DOUBLE_EQ(r[0], std::clamp(1 - 0.5 / s, 0.0, 1.0));  // = RangeScaled(0.5, s)
  EXPECT_EQ(r[1], 0.0);
  EXPECT_EQ(r[2], 0.5);
}

TEST(TrialFaults, RangeScaledByHand) {
  // p = 0.4 is a target at 0.6 R; as if the range were 1.5 R it reads 1 - 0.6 / 1.5 = 0.6;
  // as if it were 0.5 R, 1 - 0.6 / 0.5 = -0.2, clamped later to 0; nothing seen stays 0
  EXPECT_DOUBLE_EQ(RangeScaled(0.4, 1.5), 0.6);
  EXPECT_DOUBLE_EQ(RangeScaled(0.4, 0.5), -0.2);
  EXPECT_EQ(RangeScaled(0.0, 1.5), 0.0);
}

TEST(TrialFaults, ReadingNoiseHasTheGivenSd) {
  // 20000 readings of 0.5 with noise sd 0.05: mean 0.5 +- 3 * 0.05 / sqrt(20000) = 0.001,
  // sd 0.05 within 2 %
  FaultConfig c;
  c.sensors.noise_sd = 0.05;
  TrialFaults faults;
  faults.Draw(c, 3, 1, kKinds, 100, kDt);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    std::vector<double> r = {0.5, 0.5, 0.5};
    faults.ApplySensors(0, i, r);
    sum += r[0], sum2 += r[0] * r[0];
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.5, 0.001);
  EXPECT_NEAR(sd, 0.05, 0.001);
}

TEST(TrialFaults, StopFractionStopsThatManyRobotsAtStepsInTheTrial) {
  // 0.25 of 10 robots = 2.5, rounded half up = 3; 0.5 mute = 5
  FaultConfig c;
  c.robots.stop_fraction = 0.25;
  c.robots.mute_fraction = 0.5;
  TrialFaults faults;
  faults.Draw(c, 21, 10, kKinds, 300, kDt);
  int stopped = 0, muted = 0;
  for (int r = 0; r < 10; ++r) {
    stopped += faults.Stopped(r, 299) ? 1 : 0;
    muted += faults.Muted(r, 299) ? 1 : 0;
    EXPECT_FALSE(faults.Stopped(r, -1));  // every stop step is within [0, 300)
  }
  EXPECT_EQ(stopped, 3);
  EXPECT_EQ(muted, 5);
}

TEST(TrialFaults, StoppedRobotGetsZeroWheelsFromItsStopStepOn) {
  FaultConfig c;
  c.robots.stop_fraction = 1;
  TrialFaults faults;
  faults.Draw(c, 4, 1, kKinds, 1000, kDt);
  int stop = 0;
  while (!faults.Stopped(0, stop)) ++stop;
  double left = 0.1, right = -0.05;
  if (stop > 0) {
    faults.ApplyWheels(0, stop - 1, &left, &right);
    EXPECT_EQ(left, 0.1);
    EXPECT_EQ(right, -0.05);
  }
  faults.ApplyWheels(0, stop, &left, &right);
  EXPECT_EQ(left, 0.0);
  EXPECT_EQ(right, 0.0);
}

TEST(TrialFaults, DeadWheelReadsZeroTheOtherTurns) {
  FaultConfig c;
  c.actuators.dead_wheel_probability = 1;
  TrialFaults faults;
  faults.Draw(c, 8, 20, kKinds, 100, kDt);
  int left_dead = 0;
  for (int r = 0; r < 20; ++r) {
    const int wheel = faults.dead_wheels()[r];
    ASSERT_TRUE(wheel == 0 || wheel == 1);
    left_dead += wheel == 0;
    double left = 0.1, right = 0.1;
    faults.ApplyWheels(r, 0, &left, &right);
    EXPECT_EQ(left, wheel == 0 ? 0.0 : 0.1);
    EXPECT_EQ(right, wheel == 1 ? 0.0 : 0.1);
  }
  EXPECT_GT(left_dead, 0);  // both wheels die somewhere among 20 (odds 2 / 2^20 otherwise)
  EXPECT_LT(left_dead, 20);
}

TEST(TrialFaults, SameSeedSameFaultsOtherSeedOtherFaults) {
  FaultConfig c;
  c.sensors.bias_sd = 0.1;
  c.sensors.failure_probability = 0.3;
  c.robots.stop_fraction = 0.5;
  c.actuators.dead_wheel_probability = 0.5;
  TrialFaults a, b, other;
  a.Draw(c, 99, 10, kKinds, 500, kDt);
  b.Draw(c, 99, 10, kKinds, 500, kDt);
  other.Draw(c, 100, 10, kKinds, 500, kDt);
  EXPECT_EQ(a.biases(), b.biases());
  EXPECT_EQ(a.failed(), b.failed());
  EXPECT_EQ(a.dead_wheels(), b.dead_wheels());
  EXPECT_EQ(a.ChannelSeed(), b.ChannelSeed());
  EXPECT_NE(a.biases(), other.biases());
  EXPECT_NE(a.ChannelSeed(), other.ChannelSeed());
}

}  // namespace
}  // namespace swarmsense
