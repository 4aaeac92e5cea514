// Configuration of the intruder task (the thesis' conclusion, ch. 5: "a group of aquatic
// drones must detect and follow an intruder boat"): a swarm of surface drones keeps an
// intruder boat, which cruises between random waypoints, within the sensing range of at least
// one drone, with onboard or collective intruder sensors. Every key and choice:
// scenarios/intruder/README.md.
#pragma once

#include <string>
#include <vector>

#include "scenarios/common/common_config.h"
#include "src/config/config_node.h"

namespace swarmsense {

// The fidelities the intruder task has (no wheels on water).
inline const std::vector<std::string>& IntruderFidelities() {
  static const std::vector<std::string> names = {"kinematic", "aquatic"};
  return names;
}

// Which intruder sensors the drones have.
enum class IntruderSensing {
  kCollective,  // 4 onboard sensors + 4 collective sensors fed by neighbours' sightings
  kOnboard,     // 4 onboard sensors only
};

// The intruder's fastest set-point over its cruise speed: it steers with cruise * (1 -+ turn / 2).
inline constexpr double kIntruderTurnSpeedUp = 1.5;

// The common sections (fidelity, water, controller, trial, wheel noise, faults, physics step:
// scenarios/common/common_config.h) and the task's own keys; a trial is 3000 steps (300 s).
struct IntruderConfig : CommonConfig {
  IntruderConfig() : CommonConfig(/*hidden=*/6, /*steps=*/3000) {}
  IntruderSensing sensing = IntruderSensing::kCollective;
  std::string setup_name = "collective";
  double area_size = 80;  // m, the square the intruder's waypoints lie in (open water)
  // drones
  int drones = 8;
  std::string drone_model;
  double drone_speed = 1.5;    // m/s, set-points at most this
  double start_radius = 5;     // m, drones start uniformly in this disc at the centre
  double start_spacing = 1.5;  // m, at least this far apart (centre to centre)
  std::string start_where;     // "file:line: drones.start_radius", for messages
  // intruder
  std::string intruder_model;
  double intruder_speed = 0.9;     // m/s, cruising set-point
  double start_distance_min = 10;  // m from the centre
  double start_distance_max = 25;
  double waypoint_radius = 3;  // m, a waypoint is reached within this distance
  // drone sensors (angles in radians here, degrees in the file)
  double intruder_range = 10, intruder_opening = 90 * M_PI / 180;
  double collective_range = 40, collective_opening = 90 * M_PI / 180;
  double robot_range = 10, robot_opening = 90 * M_PI / 180;
  // communication
  double comm_range = 20;  // m
  // fitness: the fraction of steps the intruder is within intruder_range of a drone, plus
  // closeness_weight * the mean over steps of max(0, 1 - closest drone distance / closeness_range)
  double closeness_weight = 0.01;
  double closeness_range = 40;
};

// Reads the scenario's keys from the config root (throws InputError on bad input).
IntruderConfig ReadIntruderConfig(ConfigNode& root);

}  // namespace swarmsense
