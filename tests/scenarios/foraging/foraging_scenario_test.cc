// Experiment A through the scenario: sensor limits of the three setups, hand-placed preys,
// wall readings, actuation, fitness terms, worst fitness and reproducibility.
//
// Most tests use genomes that are all zero except some output biases: with zero weights the
// hidden states stay 0, so output m is Z(bias_m) at every step. A wheel bias 0 gives
// o = Z(0) = 0.5 and v = (o - 0.5) * 2 * vmax = 0 (noise is multiplicative): the robot stays
// still; an actuator bias +10 gives Z(10) = 0.99995 > 0.5: active.
#include "scenarios/foraging/foraging_scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "scenarios/foraging/foraging_episode.h"
#include "src/core/rng.h"
#include "src/eval/trial.h"
#include "src/physics/mujoco_runtime.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::ExpectNoMujocoWarnings;
using testing::SourcePath;

constexpr double kDeg = M_PI / 180;
const Vec2 kParked(-3.9, -3.9);  // 5.52 m from the centre: out of every sensor's range

ForagingConfig Config(SensorSetup setup) {
  ForagingConfig c;
  c.setup = setup;
  c.setup_name = setup == SensorSetup::kFixed    ? "fixed"
                 : setup == SensorSetup::kGenome ? "genome"
                                                 : "dynamic";
  c.hidden = setup == SensorSetup::kDynamic ? 3 : 6;
  c.model_path = SourcePath("models/foraging_robot_kinematic.xml");
  c.fidelity = Fidelity::kKinematic;
  c.timestep = 0.02;
  return c;
}

// Output biases in the genome (output order: left, right, actuator[, range, opening][, wall
// range]; kWallRange is the dynamic setup's with dynamic walls).
enum Output { kLeft, kRight, kActuator, kRange, kOpening, kWallRange };

std::vector<double> BiasGenome(const ForagingScenario& s,
                               std::initializer_list<std::pair<Output, double>> biases) {
  std::vector<double> genome(s.GenomeLength(), 0.0);
  const CtrnnLayout& layout = s.layout();
  for (const auto& [output, bias] : biases)
    genome[layout.NetworkGenes() - layout.outputs + output] = bias;
  return genome;
}

Vec2 Polar(double distance, double angle_deg) {
  return distance * Vec2(std::cos(angle_deg * kDeg), std::sin(angle_deg * kDeg));
}

// A started trial with the robot at the centre heading 0 and every prey parked far away.
struct Trial {
  Trial(const ForagingScenario& s, const std::vector<double>& genome, uint64_t seed = 1,
        Pose2 pose = {0, 0, 0})
      : scenario(s), owned(s.NewEpisode()), ep(static_cast<ForagingEpisode&>(*owned)) {
    s.Begin(ep, genome, TrialId(seed));
    s.world().robot.SetPose(s.world().model.get(), ep.data.get(), pose);
    mj_forward(s.world().model.get(), ep.data.get());
    std::fill(ep.preys.begin(), ep.preys.end(), kParked);
  }
  Pose2 pose() const { return scenario.world().robot.GetPose(ep.data.get()); }
  void Steps(int n) {
    for (int i = 0; i < n; ++i) scenario.Step(ep);
  }
  const ForagingScenario& scenario;
  std::unique_ptr<Episode> owned;
  ForagingEpisode& ep;
};

TEST(ForagingScenario, GenomeLengthsAndNames) {
  const ForagingScenario dynamic(Config(SensorSetup::kDynamic));
  const ForagingScenario fixed(Config(SensorSetup::kFixed));
  const ForagingScenario genome(Config(SensorSetup::kGenome));
  EXPECT_EQ(dynamic.GenomeLength(), 59);  // 8*3 + 9 + 3 + 3 + 3*5 + 5
  EXPECT_EQ(fixed.GenomeLength(), 117);   // 8*6 + 36 + 6 + 6 + 6*3 + 3
  EXPECT_EQ(genome.GenomeLength(), 119);  // 117 + 2
  EXPECT_EQ(dynamic.Name(), "foraging");
  EXPECT_EQ(genome.Setup(), "genome");
  EXPECT_EQ(fixed.TermNames().size(), static_cast<size_t>(foraging_term::kCount));
  EXPECT_EQ(fixed.TrialSteps(), 3000);
  const std::vector<std::string> roles = genome.GeneRoles();
  ASSERT_EQ(roles.size(), 119u);
  EXPECT_EQ(roles[118], "sensor range gene");
  EXPECT_EQ(roles[117], "sensor opening gene");
}

TEST(ForagingScenario, DynamicSetupStartsAtTheConfiguredLimits) {
  const ForagingScenario s(Config(SensorSetup::kDynamic));
  Trial t(s, BiasGenome(s, {}));
  EXPECT_DOUBLE_EQ(t.ep.range, 3.0);
  EXPECT_DOUBLE_EQ(t.ep.opening, 90 * kDeg);
  EXPECT_EQ(t.ep.inputs.size(), 8u);
}

TEST(ForagingScenario, DynamicLimitsIgnoreFarPreysAndRenormaliseToTheCurrentRange) {
  // range output Z(ln 2) = 2/3 -> 2 m; opening output Z(0) = 1/2 -> 45 deg (half 22.5)
  const ForagingScenario s(Config(SensorSetup::kDynamic));
  Trial t(s, BiasGenome(s, {{kRange, std::log(2.0)}, {kOpening, 0.0}}));
  t.ep.preys[0] = {1.5, 0};       // sensor 0 (ahead), on its axis
  t.ep.preys[1] = Polar(1, 120);  // sensor 1 (left, 90 deg), 30 deg off its axis
  t.ep.preys[2] = {0, -2.5};      // sensor 3 (right, 270 deg), on its axis
  // step 1 senses with the initial 3 m / 90 deg
  t.Steps(1);
  EXPECT_NEAR(t.ep.inputs[0], (3 - 1.5) / 3, 1e-12);  // 0.5
  EXPECT_NEAR(t.ep.inputs[1], (3 - 1.0) / 3, 1e-12);  // 2/3
  EXPECT_EQ(t.ep.inputs[2], 0.0);
  EXPECT_NEAR(t.ep.inputs[3], (3 - 2.5) / 3, 1e-12);  // 1/6
  for (int k = 4; k < 8; ++k) EXPECT_EQ(t.ep.inputs[k], 0.0) << "wall sensor " << k - 4;
  EXPECT_DOUBLE_EQ(t.ep.range_used, 3.0);
  // ... and sets the limits for the next step
  EXPECT_NEAR(t.ep.range, 2.0, 1e-12);
  EXPECT_NEAR(t.ep.opening, 45 * kDeg, 1e-12);
  // step 2: (2 - 1.5) / 2 = 0.25, not (3 - 1.5) / 3; 30 deg off is outside 22.5; 2.5 m > 2 m
  t.Steps(1);
  EXPECT_NEAR(t.ep.inputs[0], 0.25, 1e-12);
  EXPECT_EQ(t.ep.inputs[1], 0.0);
  EXPECT_EQ(t.ep.inputs[3], 0.0);
  EXPECT_NEAR(t.ep.range_used, 2.0, 1e-12);
  EXPECT_NEAR(t.ep.opening_used, 45 * kDeg, 1e-12);
  // step 3: the left prey moved to 10 deg off: inside again, (2 - 1) / 2
  t.ep.preys[1] = Polar(1, 100);
  t.Steps(1);
  EXPECT_NEAR(t.ep.inputs[1], 0.5, 1e-12);
  // the robot never moved; mean limits over the 3 steps: (3 + 2 + 2) / 3 m, (90 + 45 + 45) / 3 deg
  EXPECT_EQ(t.pose().x, 0.0);
  EXPECT_EQ(t.pose().y, 0.0);
  const TrialResult r = s.Result(t.ep);
  EXPECT_NEAR(r.terms[foraging_term::kMeanRange], 7.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.terms[foraging_term::kMeanOpening], 60.0, 1e-9);
  ExpectNoMujocoWarnings(t.ep.data.get());
}

TEST(ForagingScenario, DynamicZeroRangeSeesNothing) {
  // range output Z(-10) = 4.5e-5 -> 0.136 mm: a prey at 0.5 m is out of range
  const ForagingScenario s(Config(SensorSetup::kDynamic));
  Trial t(s, BiasGenome(s, {{kRange, -10}, {kOpening, 10}}));
  t.ep.preys[0] = {0.5, 0};
  t.Steps(1);
  EXPECT_NEAR(t.ep.inputs[0], (3 - 0.5) / 3, 1e-12);
  t.Steps(1);
  EXPECT_EQ(t.ep.inputs[0], 0.0);
  EXPECT_NEAR(t.ep.range, 3 * Sigmoid(-10), 1e-15);
  EXPECT_NEAR(t.ep.opening, 90 * kDeg * Sigmoid(10), 1e-15);
}

TEST(ForagingScenario, GenomeEncodedLimitsAreDecodedFromTheLastTwoGenes) {
  const ForagingScenario s(Config(SensorSetup::kGenome));
  std::vector<double> genome(119, 0.0);
  genome[118] = 0;   // last: range (0 + 10) / 20 * 3 = 1.5 m
  genome[117] = 10;  // second last: opening (10 + 10) / 20 * 90 = 90 deg
  Trial t(s, genome);
  EXPECT_DOUBLE_EQ(t.ep.range, 1.5);
  EXPECT_DOUBLE_EQ(t.ep.opening, 90 * kDeg);
  t.ep.preys[0] = {1.0, 0};              // sensor 0: (1.5 - 1) / 1.5 = 1/3
  t.ep.preys[1] = {0, 1.6};              // sensor 1: beyond 1.5 m
  t.ep.preys[2] = Polar(1.2, 270 + 40);  // sensor 3: 40 deg off, inside 45: (1.5 - 1.2) / 1.5
  t.Steps(2);
  EXPECT_NEAR(t.ep.inputs[0], 1.0 / 3.0, 1e-12);
  EXPECT_EQ(t.ep.inputs[1], 0.0);
  EXPECT_NEAR(t.ep.inputs[3], 0.2, 1e-12);
  // fixed for the whole trial
  EXPECT_DOUBLE_EQ(t.ep.range, 1.5);
  EXPECT_DOUBLE_EQ(t.ep.opening_used, 90 * kDeg);
  EXPECT_NEAR(s.Result(t.ep).terms[foraging_term::kMeanRange], 1.5, 1e-12);
  EXPECT_NEAR(s.Result(t.ep).terms[foraging_term::kMeanOpening], 90, 1e-9);
}

TEST(ForagingScenario, GenomeEncodedExtremes) {
  const ForagingScenario s(Config(SensorSetup::kGenome));
  std::vector<double> genome(119, 0.0);
  genome[118] = -10;  // range 0
  genome[117] = 0;    // opening 45 deg
  {
    Trial t(s, genome);
    EXPECT_DOUBLE_EQ(t.ep.range, 0.0);
    EXPECT_DOUBLE_EQ(t.ep.opening, 45 * kDeg);
    t.ep.preys[0] = {0.5, 0};
    t.Steps(1);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(t.ep.inputs[k], 0.0) << k;
  }
  genome[118] = 10;   // range 3 m
  genome[117] = -10;  // opening 0
  {
    Trial t(s, genome);
    EXPECT_DOUBLE_EQ(t.ep.range, 3.0);
    EXPECT_DOUBLE_EQ(t.ep.opening, 0.0);
    t.ep.preys[0] = {0.5, 0};  // exactly on the axis, but a zero opening sees nothing
    t.Steps(1);
    EXPECT_EQ(t.ep.inputs[0], 0.0);
  }
  genome[118] = 5;   // (5 + 10) / 20 * 3 = 2.25 m
  genome[117] = -5;  // (-5 + 10) / 20 * 90 = 22.5 deg
  Trial t(s, genome);
  EXPECT_NEAR(t.ep.range, 2.25, 1e-12);
  EXPECT_NEAR(t.ep.opening, 22.5 * kDeg, 1e-12);
}

TEST(ForagingScenario, FixedSetupKeepsThreeMetresAndNinetyDegrees) {
  const ForagingScenario s(Config(SensorSetup::kFixed));
  Trial t(s, BiasGenome(s, {}));
  t.ep.preys[0] = Polar(2.4, 180 + 44);  // sensor 2 (behind): (3 - 2.4) / 3 = 0.2
  t.Steps(3);
  EXPECT_NEAR(t.ep.inputs[2], 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(t.ep.range, 3.0);
  EXPECT_DOUBLE_EQ(t.ep.opening, 90 * kDeg);
  EXPECT_NEAR(s.Result(t.ep).terms[foraging_term::kMeanRange], 3.0, 1e-12);
  EXPECT_NEAR(s.Result(t.ep).terms[foraging_term::kMeanOpening], 90.0, 1e-9);
}

TEST(ForagingScenario, WallSensorInputsNearTheEastWall) {
  // the east wall's inner face is at x = 4; the robot's centre 0.3375 m from it, heading 0:
  // wall sensor 0 sits on the rim 0.3 m from the face: 7 rays at -45..45 deg, distance
  // 0.3 / cos a -> (0.4 + 2 (0.378834 + 0.307180 + 0.151472)) / 7 = 0.296425
  // wall sensors 1 and 3 (at (3.6625, +-0.0375), facing +-y): only their 45-deg edge ray
  // reaches the wall within 0.5 m, at 0.3375 sqrt 2 = 0.4773 m
  const ForagingScenario s(Config(SensorSetup::kFixed));
  Trial t(s, BiasGenome(s, {}), 1, {3.6625, 0, 0});
  t.Steps(1);
  double expected0 = 0;
  for (int k = -3; k <= 3; ++k) expected0 += (0.5 - 0.3 / std::cos(15 * k * kDeg)) / 0.5;
  expected0 /= 7;
  EXPECT_NEAR(t.ep.inputs[4], expected0, 1e-9);
  EXPECT_NEAR(t.ep.inputs[4], 0.296425, 1e-6);
  const double edge = (0.5 - 0.3375 * std::sqrt(2.0)) / 0.5 / 7;
  EXPECT_NEAR(t.ep.inputs[5], edge, 1e-9);
  EXPECT_NEAR(t.ep.inputs[7], edge, 1e-9);
  EXPECT_EQ(t.ep.inputs[6], 0.0);
  // nothing touched: no collision
  EXPECT_EQ(t.ep.collision_steps, 0);
}

TEST(ForagingScenario, TheNetworkSetsTheWallSensorsRangeWithDynamicWalls) {
  // as in WallSensorInputsNearTheEastWall, but the wall range output's bias is ln 4, so
  // o = Z(ln 4) = 0.8 and the range 0.8 x 0.5 = 0.4 m from the second step on: wall sensor
  // 0's rays at 0, +-15, +-30 deg reach the face at 0.3 / cos a < 0.4 m, the +-45 deg ones
  // (0.4243 m) do not -> (0.1 + 2 (0.4 - 0.310583) + 2 (0.4 - 0.346410)) / 0.4 / 7 = 0.137862;
  // the side sensors' edge rays (0.4773 m) miss
  ForagingConfig c = Config(SensorSetup::kDynamic);
  c.wall_dynamic = true;
  const ForagingScenario s(c);
  EXPECT_EQ(s.layout().outputs, 6);
  EXPECT_EQ(s.GeneRoles()[s.layout().NetworkGenes() - 1], "bias out:wall_range");
  Trial t(s, BiasGenome(s, {{kWallRange, std::log(4.0)}}), 1, {3.6625, 0, 0});
  t.Steps(1);
  EXPECT_NEAR(t.ep.inputs[4], 0.296425, 1e-6);  // the first step senses at the config's 0.5 m
  t.Steps(1);
  EXPECT_NEAR(t.ep.wall_range_used, 0.4, 1e-12);
  EXPECT_NEAR(t.ep.inputs[4], 0.137862, 1e-6);
  EXPECT_EQ(t.ep.inputs[5], 0.0);
  EXPECT_EQ(t.ep.inputs[7], 0.0);
  // the mean wall range over the two steps, a term of its own
  const TrialResult r = s.Result(t.ep);
  ASSERT_EQ(r.terms.size(), 7u);
  EXPECT_NEAR(r.terms[6], (0.5 + 0.4) / 2, 1e-12);
  EXPECT_EQ(s.TermNames().back(), "mean_wall_range");
}

// A fixed 360-degree scanner of 8 rays in 4 bins in place of the prey cones.
ForagingConfig ScannerConfig() {
  ForagingConfig c = Config(SensorSetup::kFixed);
  c.prey_sensors = 0;
  c.scanner_on = true;
  c.scanner.rays = 8;
  c.scanner.bins = 4;
  c.scanner_dynamic = false;
  return c;
}

TEST(ForagingScenario, ScannerBinsReadTheClosestPreyOnTheirRays) {
  // rays at -157.5, -112.5, ..., 157.5 deg; bin 2 holds the rays at 22.5 and 67.5 deg. A prey
  // 1.5 m away at 22.5 deg: the ray meets its 2.5 cm cylinder at 1.475 m -> (3 - 1.475) / 3;
  // a prey at 2 m on the ray at -112.5 deg (bin 0) -> (3 - 1.975) / 3; one at 10 deg falls
  // between rays and is not seen
  const ForagingScenario s(ScannerConfig());
  ASSERT_EQ(s.layout().inputs, 4 + 4);
  Trial t(s, BiasGenome(s, {}));
  t.ep.preys[0] = Polar(1.5, 22.5);
  t.ep.preys[1] = Polar(2.0, -112.5);
  t.ep.preys[2] = Polar(1.0, 10);
  t.Steps(1);
  EXPECT_NEAR(t.ep.inputs[4 + 0], (3 - 1.975) / 3, 1e-9);
  EXPECT_EQ(t.ep.inputs[4 + 1], 0.0);
  EXPECT_NEAR(t.ep.inputs[4 + 2], (3 - 1.475) / 3, 1e-9);
  EXPECT_EQ(t.ep.inputs[4 + 3], 0.0);
  EXPECT_EQ(s.TermNames().back(), "mean_scan_fov_deg");
  EXPECT_NEAR(s.Result(t.ep).terms.back(), 360.0, 1e-9);
}

TEST(ForagingScenario, ADynamicScannerNarrowsAndTurnsItsView) {
  // outputs: left, right, actuator, fov, turn. Biases ln(1/3) and ln 3 give o = 0.25 and
  // 0.75: fov 90 deg, turn +90 deg; rays at 90 + 90 ((i + 0.5) / 8 - 0.5) deg, ray 4 at 95.625
  // deg (bin 2). A prey 1.5 m away there reads (3 - 1.475) / 3 from the second step on
  ForagingConfig c = ScannerConfig();
  c.scanner_dynamic = true;
  const ForagingScenario s(c);
  ASSERT_EQ(s.layout().outputs, 5);
  Trial t(s, BiasGenome(s, {{kRange, std::log(1.0 / 3)}, {kOpening, std::log(3.0)}}));
  t.ep.preys[0] = Polar(1.5, 95.625);
  t.Steps(1);
  EXPECT_EQ(t.ep.inputs[4 + 2], 0.0);  // the first step looks all around: no ray at 95.6 deg
  t.Steps(1);
  EXPECT_NEAR(t.ep.scan_fov_used, M_PI / 2, 1e-12);
  EXPECT_NEAR(t.ep.scan_turn_used, M_PI / 2, 1e-12);
  EXPECT_NEAR(t.ep.inputs[4 + 2], (3 - 1.475) / 3, 1e-9);
  for (int b : {0, 1, 3}) EXPECT_EQ(t.ep.inputs[4 + b], 0.0) << "bin " << b;
}

TEST(ForagingScenario, ScannerReadingsEqualMujocosOwnRaysOverThePreyGeoms) {
  // the display scene has every prey as a 2.5 cm cylinder geom (group 3) and the walls (group
  // 1): mj_ray from the robot's centre at the preys' mid-height, along each scanner ray, gives
  // what the scanner reads, for 35 random preys and 20 random poses of a 32-ray scanner
  ForagingConfig c = ScannerConfig();
  c.scanner.rays = 32;
  const ForagingScenario s(c);
  const mjModel* display = nullptr;
  ModelPtr model = CompileMjcf(s.world().display_xml, "display.xml", "test");
  display = model.get();
  DataPtr data = MakeData(display);
  Rng rng(7);
  const mjtByte groups[mjNGROUP] = {0, 1, 0, 1, 0, 0};
  int seen = 0;  // bins that see a prey, over all poses
  for (int pose = 0; pose < 20; ++pose) {
    Trial t(s, BiasGenome(s, {}), 1,
            {rng.Uniform(-3.9, 3.9), rng.Uniform(-3.9, 3.9), rng.Uniform(-M_PI, M_PI)});
    for (Vec2& prey : t.ep.preys) prey = Vec2(rng.Uniform(-3.95, 3.95), rng.Uniform(-3.95, 3.95));
    const Pose2 at = t.pose();
    t.Steps(1);
    // the same scene in the display model
    mju_copy(data->qpos, t.ep.data->qpos, display->nq);
    for (int i = 0; i < c.preys; ++i) {
      data->mocap_pos[3 * i] = t.ep.preys[i].x();
      data->mocap_pos[3 * i + 1] = t.ep.preys[i].y();
    }
    mj_forward(display, data.get());
    double expected[4] = {0, 0, 0, 0};
    for (int i = 0; i < 32; ++i) {
      const double angle = s.world().scanner.RayAngle(i, at.heading, 2 * M_PI, 0);
      const mjtNum point[3] = {at.x, at.y, 0.01}, vec[3] = {std::cos(angle), std::sin(angle), 0};
      int geom = -1;
      const double x = mj_ray(display, data.get(), point, vec, groups, 1, -1, &geom);
      if (geom < 0 || display->geom_group[geom] != 3 || x >= 3) continue;
      expected[i / 8] = std::max(expected[i / 8], (3 - x) / 3);
    }
    for (int b = 0; b < 4; ++b) {
      EXPECT_NEAR(t.ep.inputs[4 + b], expected[b], 1e-9) << "pose " << pose << ", bin " << b;
      seen += expected[b] > 0;
    }
  }
  EXPECT_GT(seen, 10);  // 17 of the 80 with this seed: the comparison is not between zeros
}

TEST(ForagingScenario, WheelOutputsBecomeWheelSpeeds) {
  // no noise: left Z(10), right Z(-10): v = +-(Z(10) - 0.5) * 0.2 = +-0.0999909 m/s, a turn on
  // the spot at 2 v / 0.075 rad/s: after one 0.1 s step the heading is -0.26664 rad
  ForagingConfig c = Config(SensorSetup::kFixed);
  c.wheel_noise = 0;
  const ForagingScenario s(c);
  Trial t(s, BiasGenome(s, {{kLeft, 10}, {kRight, -10}}));
  t.Steps(1);
  const double v = (Sigmoid(10) - 0.5) * 2 * 0.1;
  EXPECT_NEAR(v, 0.0999909, 1e-7);
  EXPECT_NEAR(t.ep.wheel_left, v, 1e-15);
  EXPECT_NEAR(t.ep.wheel_right, -v, 1e-15);
  EXPECT_NEAR(t.pose().heading, -2 * v / 0.075 * 0.1, 1e-12);
  EXPECT_NEAR(t.pose().x, 0, 1e-12);
  EXPECT_NEAR(t.pose().y, 0, 1e-12);
  EXPECT_FALSE(t.ep.actuator_active);
}

TEST(ForagingScenario, WheelNoiseIsMultiplicativeAndClamped) {
  // 5 % noise around 0.09999 m/s: about half the steps exceed 0.1 and are clamped to it
  const ForagingScenario s(Config(SensorSetup::kFixed));
  Trial t(s, BiasGenome(s, {{kLeft, 10}, {kRight, 10}}));
  int clamped = 0, below = 0;
  for (int i = 0; i < 40; ++i) {
    t.Steps(1);
    for (double w : {t.ep.wheel_left, t.ep.wheel_right}) {
      EXPECT_LE(w, 0.1);
      EXPECT_GT(w, 0.1 * (1 - 5 * 0.05));  // within 5 sd
      clamped += w == 0.1;
      below += w < 0.1;
    }
  }
  EXPECT_GE(clamped, 10);
  EXPECT_GE(below, 10);
}

TEST(ForagingScenario, ActiveActuatorConsumesThePreyUnderTheRobotAndReplacesIt) {
  const ForagingScenario s(Config(SensorSetup::kFixed));
  Trial t(s, BiasGenome(s, {{kActuator, 10}}));
  t.ep.preys[0] = {0, 0};       // exactly under the robot
  t.ep.preys[1] = {0.1, 0.05};  // 0.112 m: in reach, but not the closest
  t.ep.preys[2] = {0, 0.16};    // 0.16 m: out of reach
  t.Steps(1);
  EXPECT_TRUE(t.ep.actuator_active);
  EXPECT_EQ(t.ep.preys_consumed, 1);  // one prey per step, the closest
  const double away = t.ep.preys[0].norm();
  EXPECT_GT(away, 0.15);                          // replaced elsewhere
  EXPECT_LE(std::fabs(t.ep.preys[0].x()), 3.95);  // inside the arena
  EXPECT_LE(std::fabs(t.ep.preys[0].y()), 3.95);
  EXPECT_EQ(t.ep.preys[1], Vec2(0.1, 0.05));
  EXPECT_EQ(t.ep.preys[3], kParked);
  t.Steps(1);
  EXPECT_EQ(t.ep.preys_consumed, 2);  // now the second one
  EXPECT_GT(t.ep.preys[1].norm(), 0.15);
  t.Steps(3);
  EXPECT_EQ(t.ep.preys_consumed, 2);  // the one at 0.16 m stays
  EXPECT_EQ(t.ep.preys[2], Vec2(0, 0.16));
  EXPECT_EQ(static_cast<int>(t.ep.preys.size()), 35);  // always 35
  // the robot stayed where it was (wheel outputs 0.5 -> speed 0)
  EXPECT_EQ(t.pose().x, 0.0);
  EXPECT_EQ(t.pose().y, 0.0);
  const TrialResult r = s.Result(t.ep);
  EXPECT_EQ(r.terms[foraging_term::kPreys], 2.0);
  EXPECT_EQ(r.terms[foraging_term::kCollisionSteps], 0.0);
  EXPECT_DOUBLE_EQ(r.fitness, 2.0 + r.terms[foraging_term::kBootstrap]);
}

TEST(ForagingScenario, InactiveActuatorConsumesNothing) {
  const ForagingScenario s(Config(SensorSetup::kFixed));
  Trial t(s, BiasGenome(s, {{kActuator, -10}}));
  t.ep.preys[0] = {0, 0};
  t.Steps(5);
  EXPECT_FALSE(t.ep.actuator_active);
  EXPECT_EQ(t.ep.preys_consumed, 0);
  EXPECT_EQ(t.ep.preys[0], Vec2(0, 0));
  // Z(0) = 0.5 is not "> 0.5": inactive too
  Trial u(s, BiasGenome(s, {{kActuator, 0}}));
  u.ep.preys[0] = {0, 0};
  u.Steps(1);
  EXPECT_FALSE(u.ep.actuator_active);
  EXPECT_EQ(u.ep.preys_consumed, 0);
}

TEST(ForagingScenario, StopWhilePickingOptionStopsTheWheels) {
  ForagingConfig c = Config(SensorSetup::kFixed);
  c.stop_while_picking = true;
  const ForagingScenario s(c);
  Trial t(s, BiasGenome(s, {{kLeft, 10}, {kRight, 10}, {kActuator, 10}}));
  t.Steps(3);  // active, nothing in reach: it stands still
  EXPECT_EQ(t.ep.wheel_left, 0.0);
  EXPECT_EQ(t.ep.wheel_right, 0.0);
  EXPECT_EQ(t.pose().x, 0.0);
  // off by default: the same genome drives on
  const ForagingScenario plain(Config(SensorSetup::kFixed));
  Trial u(plain, BiasGenome(plain, {{kLeft, 10}, {kRight, 10}, {kActuator, 10}}));
  u.Steps(3);
  EXPECT_GT(u.pose().x, 0.02);
}

TEST(ForagingScenario, BootstrapTermForAConstantClosestDistance) {
  // still robot, closest prey at C for N = 20 steps: N (1.5 - C) / 1.5 * 5e-6
  const ForagingScenario s(Config(SensorSetup::kFixed));
  for (const double c : {1.0, 2.0, 0.3}) {
    SCOPED_TRACE(c);
    Trial t(s, BiasGenome(s, {}));
    t.ep.preys[7] = {0, c};
    t.Steps(20);
    EXPECT_DOUBLE_EQ(t.ep.closest_prey, c);
    const TrialResult r = s.Result(t.ep);
    const double expected = 20 * (1.5 - c) / 1.5 * 5e-6;
    EXPECT_NEAR(r.terms[foraging_term::kBootstrap], expected, 1e-18);
    EXPECT_NEAR(r.fitness, expected, 1e-18);  // no prey, no collision
    EXPECT_EQ(r.terms[foraging_term::kPreys], 0.0);
    EXPECT_EQ(r.terms[foraging_term::kCollisionPenalty], 0.0);
  }
  // C = 1: +3.3333e-5; C = 2: -3.3333e-5 (negative beyond 1.5 m, as eq. 3.4 is written)
  Trial t(s, BiasGenome(s, {}));
  t.ep.preys[0] = {2, 0};
  t.Steps(20);
  EXPECT_NEAR(s.Result(t.ep).terms[foraging_term::kBootstrap], -20.0 / 3.0 * 5e-6, 1e-18);
}

TEST(ForagingScenario, DrivingIntoAWallIsPenalisedEveryStep) {
  // heading east 2.5 mm from the east wall at 0.1 m/s: in contact from the first step on
  ForagingConfig c = Config(SensorSetup::kFixed);
  c.wheel_noise = 0;
  const ForagingScenario s(c);
  Trial t(s, BiasGenome(s, {{kLeft, 10}, {kRight, 10}}), 1, {4.0 - 0.0375 - 0.0025, 0, 0});
  t.Steps(10);
  const TrialResult r = s.Result(t.ep);
  EXPECT_EQ(r.terms[foraging_term::kCollisionSteps], 10.0);
  EXPECT_NEAR(r.terms[foraging_term::kCollisionPenalty], 10 * 1e-6, 1e-18);
  EXPECT_NEAR(r.fitness, r.terms[foraging_term::kBootstrap] - 10e-6, 1e-18);
  EXPECT_NEAR(t.pose().x, 4.0 - 0.0375, 0.005);  // held by the wall
  ExpectNoMujocoWarnings(t.ep.data.get());
}

TEST(ForagingScenario, WorstFitnessIsBelowAnyReachableFitness) {
  // the lowest a sound trial can score: 0 preys, every step touching a wall (-1e-6 each) and
  // the closest prey at most the arena's diagonal 8 sqrt 2 = 11.31 m away:
  // -3000 (1e-6 + 5e-6 (11.31 - 1.5) / 1.5) = -0.1011
  const ForagingScenario s(Config(SensorSetup::kDynamic));
  const double lowest = -3000 * (1e-6 + 5e-6 * (8 * std::sqrt(2.0) - 1.5) / 1.5);
  EXPECT_NEAR(lowest, -0.101137, 1e-6);
  EXPECT_LT(s.WorstFitness(), lowest);
  EXPECT_TRUE(std::isfinite(s.WorstFitness()));
  // a shorter trial's worst is below its own lowest too
  ForagingConfig c = Config(SensorSetup::kFixed);
  c.steps = 100;
  const ForagingScenario short_trial(c);
  EXPECT_LT(short_trial.WorstFitness(), -100 * (1e-6 + 5e-6 * (8 * std::sqrt(2.0) - 1.5) / 1.5));
  // and below a real trial that collides all the time with no prey nearby
  Trial t(short_trial, BiasGenome(short_trial, {{kLeft, 10}, {kRight, 10}}), 1, {3.96, 0, 0});
  t.Steps(100);
  EXPECT_LT(short_trial.WorstFitness(), short_trial.Result(t.ep).fitness);
}

TEST(ForagingScenario, SameSeedSameTrialOtherSeedOtherTrial) {
  ForagingConfig c = Config(SensorSetup::kDynamic);
  c.steps = 400;
  const ForagingScenario s(c);
  Rng rng(99);
  std::vector<double> genome(s.GenomeLength());
  for (double& g : genome) g = std::clamp(2 * rng.Normal(), -10.0, 10.0);
  auto first = s.NewEpisode(), second = s.NewEpisode();
  const TrialResult a = RunTrial(s, *first, genome, TrialId(7));
  const TrialResult b = RunTrial(s, *second, genome, TrialId(7));
  const TrialResult again = RunTrial(s, *first, genome, TrialId(7));  // a reused episode
  const TrialResult other = RunTrial(s, *first, genome, TrialId(8));
  for (const TrialResult* r : {&a, &b, &again, &other}) {
    EXPECT_FALSE(r->failed) << r->failure;
    ASSERT_EQ(r->terms.size(), static_cast<size_t>(foraging_term::kCount));
  }
  EXPECT_EQ(a.seed, 7u);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.terms, b.terms);
  EXPECT_EQ(a.fitness, again.fitness);
  EXPECT_EQ(a.terms, again.terms);
  EXPECT_EQ(first->step, 400);
  // another seed: other preys and noise, so at least the bootstrap term differs
  EXPECT_NE(a.terms[foraging_term::kBootstrap], other.terms[foraging_term::kBootstrap]);
  EXPECT_NE(a.fitness, other.fitness);
  EXPECT_GT(a.fitness, s.WorstFitness());
}

TEST(ForagingScenario, BeginRandomisesHeadingAndPreysFromTheSeed) {
  const ForagingScenario s(Config(SensorSetup::kFixed));
  const std::vector<double> genome(s.GenomeLength(), 0.0);
  auto e1 = s.NewEpisode(), e2 = s.NewEpisode(), e3 = s.NewEpisode();
  s.Begin(*e1, genome, TrialId(5));
  s.Begin(*e2, genome, TrialId(5));
  s.Begin(*e3, genome, TrialId(6));
  auto& a = static_cast<ForagingEpisode&>(*e1);
  auto& b = static_cast<ForagingEpisode&>(*e2);
  auto& c = static_cast<ForagingEpisode&>(*e3);
  EXPECT_EQ(a.preys, b.preys);
  EXPECT_NE(a.preys, c.preys);
  ASSERT_EQ(a.preys.size(), 35u);
  for (const Vec2& p : a.preys) {
    EXPECT_LE(std::fabs(p.x()), 3.95);
    EXPECT_LE(std::fabs(p.y()), 3.95);
    EXPECT_GT(p.norm(), 0.15);  // none under the robot at the start
  }
  const Pose2 pa = s.world().robot.GetPose(a.data.get());
  EXPECT_EQ(pa.x, 0.0);
  EXPECT_EQ(pa.y, 0.0);
  EXPECT_EQ(pa.heading, s.world().robot.GetPose(b.data.get()).heading);
  EXPECT_NE(pa.heading, s.world().robot.GetPose(c.data.get()).heading);
}

}  // namespace
}  // namespace swarmsense
