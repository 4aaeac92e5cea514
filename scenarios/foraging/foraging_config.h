// Configuration of experiment A (thesis ch. 3): one robot foraging preys in a walled arena,
// with fixed, genome-encoded or dynamic prey sensors. Defaults are the thesis' values; see
// scenarios/foraging/README.md for every key.
#pragma once

#include <string>

#include "scenarios/common/common_config.h"
#include "src/config/config_node.h"
#include "src/sensors/ray_scanner.h"

namespace swarmsense {

// How the prey sensors' range and opening are set.
enum class SensorSetup {
  kFixed,    // config values for the whole trial
  kGenome,   // two extra genes, fixed for the trial
  kDynamic,  // two extra network outputs, every control step
};

// The common sections (fidelity, water, controller, trial, wheel noise, faults, physics step:
// scenarios/common/common_config.h) and the task's own keys.
struct ForagingConfig : CommonConfig {
  ForagingConfig() : CommonConfig(/*hidden=*/3, /*steps=*/3000) {}
  SensorSetup setup = SensorSetup::kDynamic;
  std::string setup_name = "dynamic";
  // arena
  double arena_size = 8.0;       // m, inner side of the square
  double wall_thickness = 0.05;  // m
  double wall_height = 0.1;      // m
  int preys = 35;
  // robot
  std::string model_path;           // MJCF of the robot for the fidelity
  double max_speed = 0.1;           // m/s per wheel
  double consume_radius = 0.15;     // m, centre to centre
  bool stop_while_picking = false;  // jbot_compat.stop_while_picking
  // sensors (angles in radians here, degrees in the file)
  int prey_sensors = 4;
  double prey_range = 3.0;
  double prey_opening = 90 * M_PI / 180;
  bool prey_occlusion = false;
  int wall_sensors = 4;
  double wall_range = 0.5;
  double wall_opening = 90 * M_PI / 180;
  int wall_rays = 7;
  bool wall_dynamic = false;  // the network sets the wall sensors' range (an extra output)
  // a ray scanner at the robot's centre (issue 18; off when scanner_on is false)
  bool scanner_on = false;
  ScannerShape scanner;
  double scanner_fov = 2 * M_PI;  // rad, its widest (and, not dynamic, its only) field of view
  bool scanner_dynamic = true;    // two extra outputs set its field of view and turn
  // fitness (eq. 3.3-3.5)
  double bootstrap_distance = 1.5;  // m
  double bootstrap_weight = 5e-6;
  double collision_penalty = 1e-6;
};

// Reads the scenario's keys from the config root (throws InputError on bad input).
ForagingConfig ReadForagingConfig(ConfigNode& root);

}  // namespace swarmsense
