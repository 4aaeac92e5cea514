#include "scenarios/nest_foraging/nest_foraging_world.h"

#include <algorithm>
#include <cmath>

#include "scenarios/common/robot_sites.h"
#include "scenarios/common/scenario_config.h"
#include "src/core/files.h"
#include "src/physics/mjcf_composer.h"
#include "src/physics/pseudo_reality.h"
#include "src/physics/scene_xml.h"
#include "src/sensors/cone_sensor.h"

namespace swarmsense {

namespace {

constexpr const char* kSource = "nest-foraging scene";

std::string RobotSites(const NestForagingConfig& c, const std::string& prefix) {
  std::string xml;
  if (c.sensing == ResourceSensing::kIdeal) {
    xml += SensorSitesXml(prefix, "ideal", EvenDirections(4), 0);
  } else {
    xml += SensorSitesXml(prefix, "onboard", {c.onboard_direction, -c.onboard_direction}, 0);
    xml += SensorSitesXml(prefix, "virtual", EvenDirections(4), 0);
  }
  xml += SensorSitesXml(prefix, "robot", EvenDirections(4), 0) +
         SensorSitesXml(prefix, "nest", EvenDirections(4), 0);
  return xml;
}

}  // namespace

std::string NestForagingSceneXml(const NestForagingConfig& c, SceneUse use) {
  // an unbounded plane (drawn over the foraging square and a margin), then the robots
  MjcfComposer scene(SceneSkeletonXml("nest_foraging", c.timestep, c.robots,
                                      GroundXml(c.area, c.fidelity == Fidelity::kAquatic),
                                      FidelityOptionAttributes(c.fidelity, c.water)),
                     "nest-foraging scene");
  scene.AddInstance(ResolveDataPath("models/arena.xml"), "");
  for (int i = 0; i < c.robots; ++i)
    AddSwarmRobot(scene, c.model, 'r', i, use,
                  [&](const std::string& prefix) { return RobotSites(c, prefix); });
  if (use == SceneUse::kDisplay) {
    scene.AddInstance(ResolveDataPath("models/nest.xml"), "nest_");
    scene.AddInstance(ResolveDataPath("models/resource_cluster.xml"), "cluster_");
  }
  return scene.Xml();
}

NestForagingWorld BuildNestForagingWorld(const NestForagingConfig& c) {
  NestForagingWorld w;
  w.xml = NestForagingSceneXml(c, SceneUse::kPhysics);
  w.display_xml = NestForagingSceneXml(c, SceneUse::kDisplay);
  w.model = CompileMjcf(w.xml, "nest_foraging.xml", "nest-foraging scene (" + c.model + ")");
  const mjModel* m = w.model.get();
  w.robots = SwarmDrives(m, 'r', c.robots, c.fidelity, c.model, c.water);
  ApplyPseudoReality(c.faults.reality, c.fidelity, w.robots, w.model.get());
  // robots start in the nest, apart; contacts within the wheels' speed
  const double radius = w.robots.front().body_radius();
  w.start_spacing = 2 * radius + c.start_gap;
  w.start = FitStartArea({StartArea::kDisc, std::max(0.0, c.nest_radius - radius)}, c.robots,
                         w.start_spacing);
  for (const DiffDrive& robot : w.robots)
    w.speed_limit.Add(robot, c.max_speed * c.faults.reality.SpeedScale());
  // mounts, the same on every robot, and the cones' half-angles
  if (c.sensing == ResourceSensing::kIdeal) {
    w.ideal = ReadMounts(m, "r0_", "ideal", 4, kSource);
  } else {
    w.onboard = ReadMounts(m, "r0_", "onboard", 2, kSource);
    w.virtual_sensors = ReadMounts(m, "r0_", "virtual", 4, kSource);
  }
  w.robot = ReadMounts(m, "r0_", "robot", 4, kSource);
  w.nest = ReadMounts(m, "r0_", "nest", 4, kSource);
  w.cos_half_onboard = std::cos(0.5 * c.onboard_opening);
  for (const SensorProfile& p : c.profiles.profiles)
    w.cos_half_profile.push_back(std::cos(0.5 * p.opening));
  w.cos_half_virtual = std::cos(0.5 * c.virtual_opening);
  w.cos_half_robot = std::cos(0.5 * c.robot_opening);
  w.cos_half_nest = std::cos(0.5 * c.nest_opening);
  w.cos_half_ideal = std::cos(0.5 * c.ideal_opening);
  w.substeps = static_cast<int>(std::lround(c.control_dt / c.timestep));
  return w;
}

}  // namespace swarmsense
