// The config sections every scenario has alike: the fidelity and its water, the controller,
// the trial's length, the robots' wheel noise and faults, and the physics step. A scenario's
// config derives from CommonConfig and adds its own keys; the readers below take the sections
// in the order every scenario's file has them, so the effective config keeps its order.
#pragma once

#include <string>
#include <vector>

#include "src/control/ctrnn.h"
#include "src/faults/fault_config.h"
#include "src/physics/diff_drive.h"

namespace swarmsense {

class ConfigNode;  // src/config/config_node.h: only the readers need it

struct CommonConfig {
  // The task's defaults of the two keys whose defaults differ between tasks.
  CommonConfig(int default_hidden, int default_steps)
      : hidden(default_hidden), steps(default_steps) {}

  Fidelity fidelity = Fidelity::kKinematic;
  Water water;  // the aquatic fidelity's (src/physics/water.h)
  // controller
  int hidden;          // neurons of the CTRNN's hidden layer
  CtrnnOptions ctrnn;  // its integration step, jbot_compat.output_accumulation
  // trial
  int steps;                // control steps of a trial
  double control_dt = 0.1;  // s, one control step
  // robots
  double wheel_noise = 0.05;  // sd of the multiplicative wheel-speed (set-point) noise
  FaultConfig faults;         // the faults: section (src/faults/fault_config.h)
  // physics
  double timestep = 0.1;  // s, the MuJoCo step of the fidelity (kinematic: one a control step)
};

// `fidelity`, `water`, `controller: {hidden, euler_step}` (hidden defaults to
// `default_hidden`) and `trial: {steps, control_dt}` at the config's root, into `c`; the
// fidelities a scenario lacks are refused as ReadFidelity does (`scenario`, `supported`).
// Returns the root's `trial` node, for the scenario's own trial keys.
ConfigNode ReadCommonSections(ConfigNode& root, int default_hidden, CommonConfig* c,
                              const std::string& scenario = "",
                              const std::vector<std::string>& supported = {});

// A robot's drive from its node `robot`: `<fidelity>_model` (default models/<stem>_<fidelity>.xml)
// into `model`, `max_speed` (m/s, default the value already there) into `max_speed`,
// `wheel_noise`; then the root's `faults:` section, whose actuators.wheel_noise wins.
void ReadRobotDrive(ConfigNode& robot, ConfigNode& root, const std::string& stem,
                    std::string* model, double* max_speed, CommonConfig* c);

}  // namespace swarmsense
