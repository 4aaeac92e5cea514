#include "scenarios/intruder/intruder_config.h"

#include "scenarios/common/common_config.h"
#include "scenarios/common/scenario_config.h"

namespace swarmsense {

IntruderConfig ReadIntruderConfig(ConfigNode& root) {
  IntruderConfig c;
  c.sensing = ReadSetup<IntruderSensing>(
      root, "collective",
      {{"collective", IntruderSensing::kCollective}, {"onboard", IntruderSensing::kOnboard}},
      &c.setup_name);
  // boats: a kinematic twin and the hull on water, no wheels; controller, trial and area
  ReadCommonSections(root, c.hidden, &c, "intruder", IntruderFidelities());
  c.area_size = root.Child("area").Number("size", c.area_size, 1, 100000);
  // the swarm and the intruder
  ConfigNode drones = root.Child("drones");
  c.drones = static_cast<int>(drones.Integer("count", c.drones, 1, 10000));
  ReadRobotDrive(drones, root, "drone", &c.drone_model, &c.drone_speed, &c);
  c.start_radius = drones.Number("start_radius", c.start_radius, 0, 10000);
  c.start_where = drones.Where("start_radius");
  c.start_spacing = drones.Number("start_spacing", c.start_spacing, 0, 100);
  ConfigNode intruder = root.Child("intruder");
  c.intruder_model = ReadModelPath(intruder, c.fidelity, "intruder");
  c.intruder_speed = intruder.Number("cruise_speed", c.intruder_speed, 0, 100);
  c.start_distance_min = intruder.Number("start_distance_min", c.start_distance_min, 0, 100000);
  c.start_distance_max =
      intruder.Number("start_distance_max", c.start_distance_max, c.start_distance_min, 100000);
  c.waypoint_radius = intruder.Number("waypoint_radius", c.waypoint_radius, 0.01, 1000);
  // sensors, communication, fitness, physics
  ConfigNode sensors = root.Child("sensors");
  ReadCone(sensors.Child("intruder"), &c.intruder_range, &c.intruder_opening);
  ReadCone(sensors.Child("collective"), &c.collective_range, &c.collective_opening);
  ReadCone(sensors.Child("robot"), &c.robot_range, &c.robot_opening);
  c.comm_range = root.Child("communication").Number("range", c.comm_range, 0, 100000);
  ConfigNode fitness = root.Child("fitness");
  c.closeness_weight = fitness.Number("closeness_weight", c.closeness_weight, 0, 1);
  c.closeness_range = fitness.Number("closeness_range", c.closeness_range, 1e-3, 100000);
  c.timestep = ReadTimestep(root, c.fidelity, c.control_dt, 0.1, 0.02);
  return c;
}

}  // namespace swarmsense
