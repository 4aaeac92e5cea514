#include "scenarios/nest_foraging/nest_foraging_world.h"

#include <cmath>

#include "src/core/files.h"
#include "src/physics/mjcf_composer.h"
#include "src/physics/scene_xml.h"
#include "src/sensors/cone_sensor.h"

namespace swarmsense {

namespace {

std::string Prefix(int i) { return "r" + std::to_string(i) + "_"; }

std::vector<double> Even(int count) {
  std::vector<double> directions;
  for (int k = 0; k < count; ++k) directions.push_back(EvenDirection(k, count));
  return directions;
}

// Sites of one kind at `directions`, all at the robot's centre.
std::string Sites(const std::string& prefix, const std::string& kind,
                  const std::vector<double>& directions) {
  std::string xml;
  for (size_t k = 0; k < directions.size(); ++k)
    xml += SensorSiteXml(prefix + kind + "_" + std::to_string(k), Vec2::Zero(), directions[k], 0);
  return xml;
}

std::string RobotSites(const NestForagingConfig& c, const std::string& prefix) {
  std::string xml;
  if (c.sensing == ResourceSensing::kIdeal) {
    xml += Sites(prefix, "ideal", Even(4));
  } else {
    xml += Sites(prefix, "onboard", {c.onboard_direction, -c.onboard_direction});
    xml += Sites(prefix, "virtual", Even(4));
  }
  xml += Sites(prefix, "robot", Even(4)) + Sites(prefix, "nest", Even(4));
  return xml;
}

std::vector<SensorMount> Mounts(const mjModel* m, const std::string& kind, int count) {
  std::vector<SensorMount> mounts;
  for (int k = 0; k < count; ++k)
    mounts.push_back(MountFromSite(m, "r0_" + kind + "_" + std::to_string(k), "nest-foraging scene"));
  return mounts;
}

}  // namespace

std::string NestForagingSceneXml(const NestForagingConfig& c, bool with_markers) {
  // an unbounded plane (drawn over the foraging square and a margin), then the robots
  const std::string half = ExactDouble(c.area);
  MjcfComposer scene(SceneSkeletonXml("nest_foraging", c.timestep, c.robots,
                                      "<geom name=\"floor\" class=\"floor\" size=\"" + half + " " +
                                          half + " 0.1\"/>"),
                     "nest-foraging scene");
  scene.AddInstance(ResolveDataPath("models/arena.xml"), "");
  for (int i = 0; i < c.robots; ++i) {
    scene.AddInstance(c.model, Prefix(i));
    scene.AppendToBody(Prefix(i) + "base", RobotSites(c, Prefix(i)));
  }
  if (with_markers) {
    scene.AddInstance(ResolveDataPath("models/nest.xml"), "nest_");
    scene.AddInstance(ResolveDataPath("models/resource_cluster.xml"), "cluster_");
  }
  return scene.Xml();
}

NestForagingWorld BuildNestForagingWorld(const NestForagingConfig& c) {
  NestForagingWorld w;
  w.xml = NestForagingSceneXml(c, false);
  w.display_xml = NestForagingSceneXml(c, true);
  w.model = CompileMjcf(w.xml, "nest_foraging.xml", "nest-foraging scene (" + c.model + ")");
  const mjModel* m = w.model.get();
  for (int i = 0; i < c.robots; ++i) w.robots.emplace_back(m, Prefix(i), c.fidelity, c.model);
  // mounts, the same on every robot, and the cones' half-angles
  if (c.sensing == ResourceSensing::kIdeal) {
    w.ideal = Mounts(m, "ideal", 4);
  } else {
    w.onboard = Mounts(m, "onboard", 2);
    w.virtual_sensors = Mounts(m, "virtual", 4);
  }
  w.robot = Mounts(m, "robot", 4);
  w.nest = Mounts(m, "nest", 4);
  w.cos_half_onboard = std::cos(0.5 * c.onboard_opening);
  w.cos_half_virtual = std::cos(0.5 * c.virtual_opening);
  w.cos_half_robot = std::cos(0.5 * c.robot_opening);
  w.cos_half_nest = std::cos(0.5 * c.nest_opening);
  w.cos_half_ideal = std::cos(0.5 * c.ideal_opening);
  w.substeps = static_cast<int>(std::lround(c.control_dt / c.timestep));
  return w;
}

}  // namespace swarmsense
