#include "scenarios/foraging/foraging_config.h"

#include <algorithm>
#include <cmath>

#include "scenarios/common/common_config.h"
#include "scenarios/common/scenario_config.h"
#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

static constexpr double kDeg = M_PI / 180;

// sensors.scanner: off unless it has rays; its rays split evenly into its bins.
static void ReadScanner(ConfigNode node, ForagingConfig& c) {
  const int rays = static_cast<int>(node.Integer("rays", 0, 0, 3600));
  c.scanner_on = rays > 0;
  c.scanner.rays = std::max(rays, 1);
  c.scanner.bins = static_cast<int>(node.Integer("bins", c.scanner.bins, 1, 64));
  if (c.scanner_on && rays % c.scanner.bins != 0)
    node.Fail("rays", "must be a multiple of sensors.scanner.bins (" +
                          std::to_string(c.scanner.bins) + "), got " + std::to_string(rays));
  c.scanner.range = node.Number("range", c.scanner.range, 1e-3, 1000);
  c.scanner_fov = node.Number("fov_deg", c.scanner_fov / kDeg, 1e-3, 360) * kDeg;
  c.scanner_dynamic = node.Flag("dynamic", c.scanner_dynamic);
  c.scanner.prey_radius = node.Number("prey_radius", c.scanner.prey_radius, 1e-4, 10);
}

ForagingConfig ReadForagingConfig(ConfigNode& root) {
  ForagingConfig c;
  c.setup = ReadSetup<SensorSetup>(root, "dynamic",
                                   {{"fixed", SensorSetup::kFixed},
                                    {"genome", SensorSetup::kGenome},
                                    {"dynamic", SensorSetup::kDynamic}},
                                   &c.setup_name);
  // fidelity, water, controller, trial
  ReadCommonSections(root, c.setup == SensorSetup::kDynamic ? 3 : 6, &c);
  // arena
  ConfigNode arena = root.Child("arena");
  c.arena_size = arena.Number("size", c.arena_size, 0.5, 1000);
  c.wall_thickness = arena.Number("wall_thickness", c.wall_thickness, 0.001, 10);
  c.wall_height = arena.Number("wall_height", c.wall_height, 0.01, 10);
  c.preys = static_cast<int>(arena.Integer("preys", c.preys, 1, 10000));
  // robot
  ConfigNode robot = root.Child("robot");
  ReadRobotDrive(robot, root, "foraging_robot", &c.model_path, &c.max_speed, &c);
  c.consume_radius = robot.Number("consume_radius", c.consume_radius, 0, 100);
  // sensors
  ConfigNode sensors = root.Child("sensors");
  ConfigNode prey = sensors.Child("prey");
  c.prey_sensors = static_cast<int>(prey.Integer("count", c.prey_sensors, 0, 64));
  c.prey_range = prey.Number("range", c.prey_range, 1e-3, 1000);
  c.prey_opening = prey.Number("opening_deg", c.prey_opening / kDeg, 0, 360) * kDeg;
  c.prey_occlusion = prey.Flag("occlusion", c.prey_occlusion);
  ConfigNode wall = sensors.Child("wall");
  c.wall_sensors = static_cast<int>(wall.Integer("count", c.wall_sensors, 0, 64));
  c.wall_range = wall.Number("range", c.wall_range, 1e-3, 1000);
  c.wall_opening = wall.Number("opening_deg", c.wall_opening / kDeg, 0, 360) * kDeg;
  c.wall_rays = static_cast<int>(wall.Integer("rays", c.wall_rays, 1, 100));
  c.wall_dynamic = wall.Flag("dynamic", c.wall_dynamic);
  ReadScanner(sensors.Child("scanner"), c);
  if (c.prey_sensors == 0 && !c.scanner_on)
    prey.Fail("count",
              "0 leaves the robot blind to preys: give it sensors.scanner (rays > 0) in their "
              "place, or count >= 1");
  // fitness
  ConfigNode fitness = root.Child("fitness");
  c.bootstrap_distance = fitness.Number("bootstrap_distance", c.bootstrap_distance, 1e-3, 1000);
  c.bootstrap_weight = fitness.Number("bootstrap_weight", c.bootstrap_weight, 0, 1);
  c.collision_penalty = fitness.Number("collision_penalty", c.collision_penalty, 0, 1);
  c.timestep = ReadTimestep(root, c.fidelity, c.control_dt, 0.1, 0.01);
  // options that reproduce quirks of the original code
  ConfigNode compat = root.Child("jbot_compat");
  c.ctrnn.output_accumulation = compat.Flag("output_accumulation", false);
  c.stop_while_picking = compat.Flag("stop_while_picking", false);
  return c;
}

}  // namespace swarmsense
