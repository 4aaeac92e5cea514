// The `faults:` section of a config: sensor noise and failures, robots that stop, lost and
// late messages, wheel noise and dead wheels. Absent, a trial runs exactly as it always did.
//
//   faults:
//     sensors:
//       noise_sd: 0.05             # sd of Gaussian noise added to every reading, every step
//       bias_sd: 0.02              # sd of a constant bias per sensor, drawn per trial
//       range_sd: 0.1              # sd of a per-trial relative error of each sensor's range
//       failure_probability: 0.1   # chance per trial that a sensor fails
//       failure_mode: dead         # dead (reads 0) | stuck (keeps the reading it had)
//       failure_time: 0            # s into the trial when the failed sensors fail
//     robots:
//       stop_fraction: 0.25        # of the swarm stops moving, each at a random time
//       mute_fraction: 0.25        # of the swarm stops sending and receiving, at a random time
//     communication:
//       loss: 0.1                  # chance that one receiver misses one message
//       range_sd: 0.5              # m, sd of the range of each message
//       delay: 1                   # extra control steps before a message arrives
//     actuators:
//       wheel_noise: 0.05          # sd of the multiplicative wheel-speed noise
//       dead_wheel_probability: 0  # chance per robot and trial that one wheel never turns
//     reality:                     # a pseudo-reality (src/physics/pseudo_reality.h)
//       mass_scale: 1.1            # and gain, mismatch, friction_scale, drag_scale, latency_steps
//
// Readings are the network's sensor inputs in [0, 1]; noise, bias and range act before
// clamping to [0, 1], failures after. See src/faults/trial_faults.h for how each is drawn.
#pragma once

#include <string>
#include <vector>

#include "src/comm/channel_faults.h"
#include "src/physics/pseudo_reality.h"

namespace swarmsense {

class ConfigNode;  // src/config/config_node.h: only ReadFaults needs it, so the stepping
                   // path that includes this header for FaultConfig never sees yaml-cpp

enum class SensorFailure { kDead, kStuck };

struct SensorFaults {
  double noise_sd = 0;
  double bias_sd = 0;
  double range_sd = 0;
  double failure_probability = 0;
  SensorFailure failure_mode = SensorFailure::kDead;
  double failure_time = 0;  // s

  bool Any() const {
    return noise_sd > 0 || bias_sd > 0 || range_sd > 0 || failure_probability > 0;
  }
};

struct RobotFaults {
  double stop_fraction = 0;
  double mute_fraction = 0;

  bool Any() const { return stop_fraction > 0 || mute_fraction > 0; }
};

struct ActuatorFaults {
  double wheel_noise = 0.05;
  double dead_wheel_probability = 0;
};

struct FaultConfig {
  SensorFaults sensors;
  RobotFaults robots;
  ChannelFaults communication;
  ActuatorFaults actuators;
  PseudoReality reality;  // the model's own physics unless `faults.reality` is given

  // True when any fault beyond the wheel noise is on.
  bool Any() const {
    return sensors.Any() || robots.Any() || communication.Any() ||
           actuators.dead_wheel_probability > 0 || reality.Any();
  }
};

// The names of SensorFailure, in enum order.
const std::vector<std::string>& SensorFailureNames();

// The `faults:` section of the config's root (every key optional); `wheel_noise` is the
// scenario's own wheel noise, the default of faults.actuators.wheel_noise. InputError on an
// unknown key or a value out of range. Without a `faults:` section nothing is read (the
// effective config stays as it was) and the defaults come back.
FaultConfig ReadFaults(ConfigNode& root, double wheel_noise);

}  // namespace swarmsense
