// The faults of one trial, drawn from the trial's seed, and their effect on readings and
// wheels. One per episode; Draw() at the start of every trial.
//
// Every draw comes from its own stream DeriveSeed(trial seed, kTrialFaults, {FaultStream}),
// never from the trial's world or noise streams, so adding a fault leaves the placement of
// objects and the wheel noise of the trial as they were, and a faulty trial replays exactly.
//
// Per trial (drawn in Draw(), in this order within each stream):
//   sensors (kSensorDraws): for every robot, every sensor in input order: bias b ~ N(0, bias_sd),
//     range scale s = max(0.1, 1 + N(0, range_sd)), failed with failure_probability;
//   robots (kRobots): round(stop_fraction n) robots (halves up) picked uniformly stop at a step
//     uniform in [0, steps); then round(mute_fraction n) robots, picked anew, go mute likewise;
//   actuators (kActuators): for every robot, a dead wheel with dead_wheel_probability, then
//     left or right with even odds.
// Per step (ApplySensors, kSensorNoise): a proximity reading p > 0 (a target at (1 - p) R)
// becomes 1 - (1 - p) / s, as if the range were s R (targets beyond R stay unseen); then
// + b + N(0, noise_sd) on every reading, clamped to [0, 1]; then a failed sensor, from
// failure_time on, reads 0 (dead) or what it read at its first faulty step (stuck).
// Per step (ApplyWheels), under a pseudo-reality (faults.reality): the set-points times the
// left and right gains, then dead wheels and stops, then latency_steps steps of delay (the
// wheels get 0 until the first set-point arrives).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "src/core/rng.h"
#include "src/faults/fault_config.h"

namespace swarmsense {

// Sub-streams of RngPurpose::kTrialFaults.
enum class FaultStream : uint64_t {
  kSensorDraws = 1,    // biases, range scales, failures
  kSensorNoise = 2,    // per-step reading noise
  kRobots = 3,         // who stops and goes mute, and when
  kCommunication = 4,  // message losses and ranges (src/comm/situated_channel.h)
  kActuators = 5,      // dead wheels
};

// What a network input is, for the sensor faults.
enum class InputKind : char {
  kProximity,  // (R - d) / R of a physical sensor: every sensor fault
  kReading,    // another physical reading (a bearing): all but the range error
  kDerived,    // computed from messages or memory, not a sensor: no sensor fault
};

// A proximity reading p as if its sensor's range were s times larger: 1 - (1 - p) / s for a
// seen target (p > 0), 0 when nothing is seen. Not clamped.
double RangeScaled(double p, double s);

class TrialFaults {
 public:
  // Draws the faults of a trial of `steps` control steps of `control_dt` s, for `robots`
  // robots whose inputs are `inputs` (one kind per input; the same for every robot).
  void Draw(const FaultConfig& config, uint64_t trial_seed, int robots,
            std::span<const InputKind> inputs, int steps, double control_dt);

  // Robot r's readings at control step `step`, changed in place by its sensor faults;
  // readings[0] is input `first` (a part of the inputs may be done before the rest).
  void ApplySensors(int robot, int step, std::span<double> readings, int first = 0);
  // Robot r's wheel set-points (m/s) at `step`: a dead wheel reads 0; a stopped robot 0, 0;
  // under a pseudo-reality, scaled and delayed (above). Call once per robot and step.
  void ApplyWheels(int robot, int step, double* left, double* right);

  // False for input k of robot r once it has failed (its reading is then 0 or stuck): what
  // the robot remembers or tells others comes only from working sensors.
  bool SensorWorking(int robot, int step, int k) const {
    return !(failed_[robot * inputs_ + k] && step >= failure_step_);
  }
  // True from the step robot r stopped moving / went mute on.
  bool Stopped(int robot, int step) const { return step >= stop_step_[robot]; }
  bool Muted(int robot, int step) const { return step >= mute_step_[robot]; }
  // True when any sensor fault is on (readings may differ from the true ones).
  bool SensorsFaulty() const { return config_.sensors.Any(); }
  // The seed of the channel's fault stream.
  uint64_t ChannelSeed() const { return channel_seed_; }
  const FaultConfig& config() const { return config_; }

  // Per robot, per input (row-major): bias, range scale, failed (for tests and traces).
  const std::vector<double>& biases() const { return bias_; }
  const std::vector<double>& range_scales() const { return range_scale_; }
  const std::vector<char>& failed() const { return failed_; }
  // Per robot: -1 no dead wheel, 0 left, 1 right.
  const std::vector<int>& dead_wheels() const { return dead_wheel_; }

 private:
  FaultConfig config_;
  std::vector<InputKind> kinds_;
  int inputs_ = 0;
  int failure_step_ = 0;
  uint64_t channel_seed_ = 0;
  Rng noise_rng_{0};
  std::vector<double> bias_, range_scale_, stuck_value_;
  std::vector<char> failed_, stuck_set_;
  std::vector<int> stop_step_, mute_step_, dead_wheel_;
  // per robot, latency_steps x (left, right) set-points on their way (oldest first)
  std::vector<double> pending_;
};

}  // namespace swarmsense
