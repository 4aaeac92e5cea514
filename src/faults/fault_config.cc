#include "src/faults/fault_config.h"

#include "src/config/config_node.h"

namespace swarmsense {

const std::vector<std::string>& SensorFailureNames() {
  static const std::vector<std::string> names = {"dead", "stuck"};
  return names;
}

static SensorFaults ReadSensorFaults(ConfigNode node) {
  SensorFaults s;
  s.noise_sd = node.Number("noise_sd", s.noise_sd, 0, 10);
  s.bias_sd = node.Number("bias_sd", s.bias_sd, 0, 10);
  s.range_sd = node.Number("range_sd", s.range_sd, 0, 10);
  s.failure_probability = node.Number("failure_probability", s.failure_probability, 0, 1);
  const std::string mode = node.Choice("failure_mode", "dead", SensorFailureNames());
  s.failure_mode = mode == "stuck" ? SensorFailure::kStuck : SensorFailure::kDead;
  s.failure_time = node.Number("failure_time", s.failure_time, 0, 1e9);
  return s;
}

static RobotFaults ReadRobotFaults(ConfigNode node) {
  RobotFaults r;
  r.stop_fraction = node.Number("stop_fraction", r.stop_fraction, 0, 1);
  r.mute_fraction = node.Number("mute_fraction", r.mute_fraction, 0, 1);
  return r;
}

static ChannelFaults ReadChannelFaults(ConfigNode node) {
  ChannelFaults c;
  c.loss = node.Number("loss", c.loss, 0, 1);
  c.range_sd = node.Number("range_sd", c.range_sd, 0, 1e4);
  c.delay = static_cast<int>(node.Integer("delay", c.delay, 0, 100));
  return c;
}

static ActuatorFaults ReadActuatorFaults(ConfigNode node, double wheel_noise) {
  ActuatorFaults a;
  a.wheel_noise = node.Number("wheel_noise", wheel_noise, 0, 1);
  a.dead_wheel_probability = node.Number("dead_wheel_probability", a.dead_wheel_probability, 0, 1);
  return a;
}

FaultConfig ReadFaults(ConfigNode& root, double wheel_noise) {
  FaultConfig f;
  f.actuators.wheel_noise = wheel_noise;
  if (!root.Has("faults")) return f;
  ConfigNode node = root.Child("faults");
  f.sensors = ReadSensorFaults(node.Child("sensors"));
  f.robots = ReadRobotFaults(node.Child("robots"));
  f.communication = ReadChannelFaults(node.Child("communication"));
  f.actuators = ReadActuatorFaults(node.Child("actuators"), wheel_noise);
  // read only when given: the effective config of every other faults section stays as it was
  if (node.Has("reality")) {
    ConfigNode reality = node.Child("reality");
    f.reality = ReadPseudoReality(reality);
  }
  return f;
}

}  // namespace swarmsense
