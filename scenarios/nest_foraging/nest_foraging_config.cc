#include "scenarios/nest_foraging/nest_foraging_config.h"

#include "scenarios/common/common_config.h"
#include "scenarios/common/scenario_config.h"
#include "src/core/input_error.h"

namespace swarmsense {

static constexpr double kDeg = M_PI / 180;

NestForagingConfig ReadNestForagingConfig(ConfigNode& root) {
  NestForagingConfig c;
  c.sensing = ReadSetup<ResourceSensing>(root, "collective",
                                         {{"collective", ResourceSensing::kCollective},
                                          {"onboard", ResourceSensing::kOnboard},
                                          {"ideal", ResourceSensing::kIdeal}},
                                         &c.setup_name);
  // fidelity, water, controller, trial and its swarm
  ConfigNode trial = ReadCommonSections(root, c.hidden, &c);
  c.robots = static_cast<int>(trial.Integer("robots", c.robots, 1, 10000));
  c.start_where = trial.Where("robots");
  // the world: nest, clusters and the square they appear in
  ConfigNode world = root.Child("world");
  c.area = world.Number("area", c.area, 1, 100000);
  c.nest_radius = world.Number("nest_radius", c.nest_radius, 0.01, 1000);
  c.cluster_radius = world.Number("cluster_radius", c.cluster_radius, 0.01, 1000);
  c.min_units = static_cast<int>(world.Integer("min_units", c.min_units, 1, 100000));
  c.max_units = static_cast<int>(world.Integer("max_units", c.max_units, c.min_units, 100000));
  ConfigNode robot = root.Child("robot");
  ReadRobotDrive(robot, root, "forager", &c.model, &c.max_speed, &c);
  c.start_gap = robot.Number("start_gap", c.start_gap, 0, 100);
  // sensors
  ConfigNode sensors = root.Child("sensors");
  ConfigNode onboard = sensors.Child("onboard");
  ReadCone(onboard, &c.onboard_range, &c.onboard_opening);
  c.onboard_direction = onboard.Number("direction_deg", c.onboard_direction / kDeg, 0, 90) * kDeg;
  ReadCone(sensors.Child("virtual"), &c.virtual_range, &c.virtual_opening);
  ReadCone(sensors.Child("robot"), &c.robot_range, &c.robot_opening);
  ReadCone(sensors.Child("nest"), &c.nest_range, &c.nest_opening);
  ReadCone(sensors.Child("ideal"), &c.ideal_range, &c.ideal_opening);
  const bool ideal = c.sensing == ResourceSensing::kIdeal;
  c.profiles = ReadSwarmProfiles(sensors, ideal ? c.ideal_range : c.onboard_range,
                                 ideal ? c.ideal_opening : c.onboard_opening, 100000);
  c.units_scale = sensors.Number("units_scale", c.units_scale, 1e-3, 1e6);
  ConfigNode memory = root.Child("memory");
  c.seconds_per_unit = memory.Number("seconds_per_unit", c.seconds_per_unit, 0, 1e6);
  ConfigNode comm = root.Child("communication");
  c.comm_range = comm.Number("range", c.comm_range, 0, 100000);
  ConfigNode fitness = root.Child("fitness");
  c.cluster_weight = fitness.Number("cluster_weight", c.cluster_weight, 0, 1);
  c.nest_weight = fitness.Number("nest_weight", c.nest_weight, 0, 1);
  c.literal_bootstrap = fitness.Flag("literal_bootstrap", c.literal_bootstrap);
  c.timestep = ReadTimestep(root, c.fidelity, c.control_dt, 0.1, 0.01);
  ConfigNode compat = root.Child("jbot_compat");
  c.ctrnn.output_accumulation = compat.Flag("output_accumulation", false);
  return c;
}

}  // namespace swarmsense
