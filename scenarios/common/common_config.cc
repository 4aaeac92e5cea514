#include "scenarios/common/common_config.h"

#include "scenarios/common/scenario_config.h"
#include "src/config/config_node.h"

namespace swarmsense {

ConfigNode ReadCommonSections(ConfigNode& root, int default_hidden, CommonConfig* c,
                              const std::string& scenario,
                              const std::vector<std::string>& supported) {
  c->fidelity = ReadFidelity(root, scenario, supported);
  c->water = ReadWater(root);
  ReadController(root, default_hidden, &c->hidden, &c->ctrnn);
  ConfigNode trial = root.Child("trial");
  ReadTrialLength(trial, &c->steps, &c->control_dt);
  return trial;
}

void ReadRobotDrive(ConfigNode& robot, ConfigNode& root, const std::string& stem,
                    std::string* model, double* max_speed, CommonConfig* c) {
  *model = ReadModelPath(robot, c->fidelity, stem);
  *max_speed = robot.Number("max_speed", *max_speed, 1e-4, 100);
  c->wheel_noise = robot.Number("wheel_noise", c->wheel_noise, 0, 1);
  // faults.actuators.wheel_noise wins over the robot's
  c->faults = ReadFaults(root, c->wheel_noise);
  c->wheel_noise = c->faults.actuators.wheel_noise;
}

}  // namespace swarmsense
