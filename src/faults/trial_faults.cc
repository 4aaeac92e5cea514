#include "src/faults/trial_faults.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <numeric>

namespace swarmsense {

namespace {

Rng StreamRng(uint64_t trial_seed, FaultStream stream) {
  return Rng(DeriveSeed(trial_seed, RngPurpose::kTrialFaults, {static_cast<uint64_t>(stream)}));
}

// round(fraction n) robots, halves up, picked uniformly (partial Fisher-Yates), each from a
// step uniform in [0, steps); the others never (INT_MAX).
std::vector<int> FaultSteps(double fraction, int robots, int steps, Rng& rng) {
  std::vector<int> at(robots, INT_MAX);
  const int count = std::min(robots, static_cast<int>(std::floor(fraction * robots + 0.5)));
  std::vector<int> order(robots);
  std::iota(order.begin(), order.end(), 0);
  for (int k = 0; k < count; ++k) {
    const int pick = k + static_cast<int>(rng.Below(static_cast<uint64_t>(robots - k)));
    std::swap(order[k], order[pick]);
    at[order[k]] = static_cast<int>(rng.Below(static_cast<uint64_t>(std::max(1, steps))));
  }
  return at;
}

}  // namespace

double RangeScaled(double p, double s) { return p > 0 ? 1 - (1 - p) / s : p; }

void TrialFaults::Draw(const FaultConfig& config, uint64_t trial_seed, int robots,
                       std::span<const InputKind> inputs, int steps, double control_dt) {
  config_ = config;
  kinds_.assign(inputs.begin(), inputs.end());
  inputs_ = static_cast<int>(inputs.size());
  const int cells = robots * inputs_;
  // sensors: bias, range scale and failure of every sensor of every robot
  const SensorFaults& s = config.sensors;
  bias_.assign(cells, 0.0);
  range_scale_.assign(cells, 1.0);
  failed_.assign(cells, 0);
  stuck_value_.assign(cells, 0.0);
  stuck_set_.assign(cells, 0);
  if (s.Any()) {
    Rng rng = StreamRng(trial_seed, FaultStream::kSensorDraws);
    for (int i = 0; i < cells; ++i) {
      bias_[i] = rng.Normal() * s.bias_sd;
      range_scale_[i] = std::max(0.1, 1 + rng.Normal() * s.range_sd);
      failed_[i] = rng.Uniform() < s.failure_probability ? 1 : 0;
    }
  }
  failure_step_ = static_cast<int>(std::ceil(s.failure_time / control_dt - 1e-9));
  noise_rng_ = StreamRng(trial_seed, FaultStream::kSensorNoise);
  // robots: who stops, who goes mute, and when
  Rng robot_rng = StreamRng(trial_seed, FaultStream::kRobots);
  stop_step_ = FaultSteps(config.robots.stop_fraction, robots, steps, robot_rng);
  mute_step_ = FaultSteps(config.robots.mute_fraction, robots, steps, robot_rng);
  // actuators: a dead wheel per robot
  dead_wheel_.assign(robots, -1);
  if (config.actuators.dead_wheel_probability > 0) {
    Rng rng = StreamRng(trial_seed, FaultStream::kActuators);
    for (int r = 0; r < robots; ++r) {
      const bool dead = rng.Uniform() < config.actuators.dead_wheel_probability;
      const int wheel = rng.Uniform() < 0.5 ? 0 : 1;
      if (dead) dead_wheel_[r] = wheel;
    }
  }
  // a reality's latency: nothing on the way at the start
  pending_.assign(2 * static_cast<size_t>(config.reality.latency_steps) * robots, 0.0);
  channel_seed_ = DeriveSeed(trial_seed, RngPurpose::kTrialFaults,
                             {static_cast<uint64_t>(FaultStream::kCommunication)});
}

void TrialFaults::ApplySensors(int robot, int step, std::span<double> readings, int first) {
  const SensorFaults& s = config_.sensors;
  if (!s.Any()) return;
  for (int j = 0; j < static_cast<int>(readings.size()); ++j) {
    const int k = first + j;
    if (kinds_[k] == InputKind::kDerived) continue;
    const int i = robot * inputs_ + k;
    double p = readings[j];
    // a range error changes how near a seen target looks
    if (kinds_[k] == InputKind::kProximity && s.range_sd > 0) p = RangeScaled(p, range_scale_[i]);
    // bias and noise, clamped to a reading's range
    if (s.noise_sd > 0) p += noise_rng_.Normal() * s.noise_sd;
    p = std::clamp(p + bias_[i], 0.0, 1.0);
    // a failed sensor from its failure on
    if (failed_[i] && step >= failure_step_) {
      if (s.failure_mode == SensorFailure::kDead) {
        p = 0;
      } else {
        if (!stuck_set_[i]) stuck_value_[i] = p, stuck_set_[i] = 1;
        p = stuck_value_[i];
      }
    }
    readings[j] = p;
  }
}

void TrialFaults::ApplyWheels(int robot, int step, double* left, double* right) {
  const PseudoReality& reality = config_.reality;
  // a reality's motors: what a set-point achieves on each side
  if (reality.Any()) *left *= reality.LeftGain(), *right *= reality.RightGain();
  if (dead_wheel_[robot] == 0) *left = 0;
  if (dead_wheel_[robot] == 1) *right = 0;
  if (Stopped(robot, step)) *left = *right = 0;
  // latency: the oldest set-point on its way goes to the wheels, this one joins the queue
  const int delay = reality.latency_steps;
  if (delay == 0) return;
  double* queue = pending_.data() + 2 * delay * robot;
  const double out_left = queue[0], out_right = queue[1];
  std::copy(queue + 2, queue + 2 * delay, queue);
  queue[2 * delay - 2] = *left, queue[2 * delay - 1] = *right;
  *left = out_left, *right = out_right;
}

}  // namespace swarmsense
