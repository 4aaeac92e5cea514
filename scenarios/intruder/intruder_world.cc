#include "scenarios/intruder/intruder_world.h"

#include <cmath>

#include "scenarios/common/robot_sites.h"
#include "scenarios/common/scenario_config.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/physics/mjcf_composer.h"
#include "src/physics/pseudo_reality.h"
#include "src/physics/scene_xml.h"

namespace swarmsense {

namespace {

constexpr const char* kSource = "intruder scene";

std::string DroneSites(const IntruderConfig& c, const std::string& prefix) {
  std::string xml = SensorSitesXml(prefix, "intruder", EvenDirections(4), 0);
  if (c.sensing == IntruderSensing::kCollective)
    xml += SensorSitesXml(prefix, "collective", EvenDirections(4), 0);
  return xml + SensorSitesXml(prefix, "robot", EvenDirections(4), 0);
}

}  // namespace

std::string IntruderSceneXml(const IntruderConfig& c, SceneUse use) {
  // open water (drawn over the area and a margin), the drones, the intruder
  MjcfComposer scene(
      SceneSkeletonXml("intruder", c.timestep, c.drones + 1, GroundXml(c.area_size, true),
                       FidelityOptionAttributes(c.fidelity, c.water)),
      kSource);
  scene.AddInstance(ResolveDataPath("models/arena.xml"), "");
  for (int i = 0; i < c.drones; ++i)
    AddSwarmRobot(scene, c.drone_model, 'r', i, use,
                  [&](const std::string& prefix) { return DroneSites(c, prefix); });
  scene.AddInstance(c.intruder_model, RobotPrefix('q', 0));
  return scene.Xml();
}

IntruderWorld BuildIntruderWorld(const IntruderConfig& c) {
  IntruderWorld w;
  w.xml = IntruderSceneXml(c, SceneUse::kPhysics);
  w.display_xml = IntruderSceneXml(c, SceneUse::kDisplay);
  w.model = CompileMjcf(w.xml, "intruder.xml", "intruder scene (" + c.drone_model + ")");
  const mjModel* m = w.model.get();
  w.drones = SwarmDrives(m, 'r', c.drones, c.fidelity, c.drone_model, c.water);
  w.intruder = DiffDrive(m, RobotPrefix('q', 0), c.fidelity, c.intruder_model, c.water);
  ApplyPseudoReality(c.faults.reality, c.fidelity, w.drones, w.model.get());
  // the drones' start disc, clear of each other and of the intruder's start ring
  const double drone_radius = w.drones.front().body_radius();
  if (c.start_spacing < 2 * drone_radius)
    throw InputError(c.start_where + ": drones.start_spacing " + ExactDouble(c.start_spacing) +
                     " m is less than a drone's diameter (" + ExactDouble(2 * drone_radius) +
                     " m)");
  w.start = FitStartArea({StartArea::kDisc, c.start_radius}, c.drones, c.start_spacing);
  if (c.start_distance_min < w.start.size + drone_radius + w.intruder.body_radius())
    throw InputError(c.start_where +
                     ": the intruder may start touching a drone: "
                     "intruder.start_distance_min " +
                     ExactDouble(c.start_distance_min) +
                     " m is less than the start disc's radius (" + ExactDouble(w.start.size) +
                     " m) plus both body radii");
  // contacts within the set-points' speed: the intruder's reach 1.5 x its cruise speed
  for (const DiffDrive& drone : w.drones)
    w.speed_limit.Add(drone, c.drone_speed * c.faults.reality.SpeedScale());
  w.speed_limit.Add(w.intruder, kIntruderTurnSpeedUp * c.intruder_speed);
  // mounts, the same on every drone, and the cones' half-angles
  w.intruder_sensors = ReadMounts(m, "r0_", "intruder", 4, kSource);
  if (c.sensing == IntruderSensing::kCollective)
    w.collective = ReadMounts(m, "r0_", "collective", 4, kSource);
  w.robot = ReadMounts(m, "r0_", "robot", 4, kSource);
  w.cos_half_intruder = std::cos(0.5 * c.intruder_opening);
  w.cos_half_collective = std::cos(0.5 * c.collective_opening);
  w.cos_half_robot = std::cos(0.5 * c.robot_opening);
  w.substeps = static_cast<int>(std::lround(c.control_dt / c.timestep));
  return w;
}

}  // namespace swarmsense
