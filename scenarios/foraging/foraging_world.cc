#include "scenarios/foraging/foraging_world.h"

#include <cmath>

#include "scenarios/common/scenario_config.h"
#include "src/core/files.h"
#include "src/physics/mjcf_composer.h"
#include "src/physics/predefined_pairs.h"
#include "src/physics/pseudo_reality.h"
#include "src/physics/scene_xml.h"
#include "src/sensors/cone_sensor.h"

namespace swarmsense {

static std::string ModelPath(const std::string& file) {
  return std::string(SWARMSENSE_SOURCE_DIR) + "/models/" + file;
}

// Arena, robot and (for display) preys, without sensor sites.
static MjcfComposer ComposeBodies(const ForagingConfig& c, bool with_preys) {
  // the skeleton with the walled arena, room for one robot's contacts
  MjcfComposer scene(SceneSkeletonXml("foraging", c.timestep, 1,
                                      WalledArenaXml(c.arena_size, c.wall_thickness, c.wall_height,
                                                     c.fidelity == Fidelity::kAquatic),
                                      FidelityOptionAttributes(c.fidelity, c.water)),
                     "foraging scene");
  // arena classes, the robot, the preys (mocap bodies: they add no qpos)
  scene.AddInstance(ModelPath("arena.xml"), "");
  scene.AddInstance(c.model_path, "r0_");
  for (int i = 0; with_preys && i < c.preys; ++i)
    scene.AddInstance(ModelPath("prey.xml"), "p" + std::to_string(i) + "_");
  return scene;
}

// One site per sensor: prey sensors at the centre, wall sensors on the perimeter.
static std::string SensorSites(const ForagingConfig& c, double body_radius) {
  std::string sites;
  for (int k = 0; k < c.prey_sensors; ++k)
    sites += SensorSiteXml("r0_prey_sensor_" + std::to_string(k), Vec2::Zero(),
                           EvenDirection(k, c.prey_sensors), 0);
  for (int k = 0; k < c.wall_sensors; ++k) {
    const double direction = EvenDirection(k, c.wall_sensors);
    sites +=
        SensorSiteXml("r0_wall_sensor_" + std::to_string(k),
                      body_radius * Vec2(std::cos(direction), std::sin(direction)), direction, 0);
  }
  return sites;
}

std::string ForagingSceneXml(const ForagingConfig& c, bool with_preys) {
  MjcfComposer scene = ComposeBodies(c, with_preys);
  // the perimeter's radius comes from the compiled robot model
  ModelPtr probe = CompileMjcf(scene.Xml(), "foraging_probe.xml", c.model_path);
  const double radius = DiffDrive(probe.get(), "r0_", c.fidelity, c.model_path).body_radius();
  scene.AppendToBody("r0_base", SensorSites(c, radius));
  return scene.Xml();
}

ForagingWorld BuildForagingWorld(const ForagingConfig& c) {
  ForagingWorld w;
  w.xml = ForagingSceneXml(c, false);
  w.display_xml = ForagingSceneXml(c, true);
  w.model = CompileMjcf(w.xml, "foraging.xml", "foraging scene (" + c.model_path + ")");
  // the kinematic robot's contacts from explicit pairs, without MuJoCo's broadphase (the same
  // contacts: predefined_pairs.h)
  const std::string pairs =
      c.fidelity == Fidelity::kKinematic ? PredefinedPairsXml(w.model.get()) : "";
  if (!pairs.empty()) {
    w.xml = WithPredefinedPairs(w.xml, pairs);
    w.model = CompileMjcf(w.xml, "foraging.xml", "foraging scene (" + c.model_path + ")");
  }
  const mjModel* m = w.model.get();
  w.robot = DiffDrive(m, "r0_", c.fidelity, c.model_path, c.water);
  ApplyPseudoReality(c.faults.reality, c.fidelity, {&w.robot, 1}, w.model.get());
  w.walls = KinematicWalls(m, w.wall_groups);
  w.walls.Add(w.robot);
  w.speed_limit.Add(w.robot, c.max_speed * c.faults.reality.SpeedScale());
  // ids looked up once
  for (int k = 0; k < c.prey_sensors; ++k)
    w.prey_mounts.push_back(
        MountFromSite(m, "r0_prey_sensor_" + std::to_string(k), "foraging scene"));
  for (int k = 0; k < c.wall_sensors; ++k) {
    w.wall_mounts.push_back(
        MountFromSite(m, "r0_wall_sensor_" + std::to_string(k), "foraging scene"));
    w.wall_sensors.emplace_back(w.wall_mounts.back().direction, c.wall_range, c.wall_opening,
                                c.wall_rays);
  }
  w.obstacles = RayObstacles(m, w.wall_groups);
  w.scanner = RayScanner(c.scanner);
  w.prey_z = c.scanner.prey_half_height;  // models/prey.xml: the marker stands on the floor
  w.sensor_height = m->body_pos[3 * w.robot.base_body() + 2];
  w.substeps = static_cast<int>(std::lround(c.control_dt / c.timestep));
  return w;
}

}  // namespace swarmsense
