#include "scenarios/predator_prey/predator_prey_world.h"

#include <algorithm>
#include <cmath>

#include "scenarios/common/robot_sites.h"
#include "scenarios/common/scenario_config.h"
#include "scenarios/common/swarm_scene.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/physics/mjcf_composer.h"
#include "src/physics/pseudo_reality.h"
#include "src/physics/scene_xml.h"
#include "src/sensors/cone_sensor.h"

namespace swarmsense {

namespace {

constexpr double kPreyWallDirection = 15 * M_PI / 180;  // the prey's wall sensors at +-15 deg

constexpr const char* kSource = "predator-prey scene";

// Every predator site its setup uses.
std::string PredatorSites(const PredatorPreyConfig& c, const std::string& prefix, double radius) {
  std::string xml;
  if (c.sensing != PreySensing::kIdeal)
    xml += SensorSitesXml(prefix, "eye", {c.eye_direction, -c.eye_direction}, 0);
  if (c.sensing == PreySensing::kCollective)
    xml += SensorSitesXml(prefix, "collective", EvenDirections(4), 0);
  if (c.sensing == PreySensing::kIdeal)
    xml += SensorSitesXml(prefix, "ideal", EvenDirections(4), 0);
  xml += SensorSitesXml(prefix, "robot", EvenDirections(4), 0);
  xml += SensorSitesXml(prefix, "wall", EvenDirections(4), radius);
  return xml;
}

// Body radius of a robot model, from a probe compile of the model alone.
double BodyRadius(const std::string& model_path, Fidelity fidelity) {
  ModelPtr probe = LoadMjcfFile(model_path);
  return DiffDrive(probe.get(), "", fidelity, model_path).body_radius();
}

// The variant's start square, which must fit in the arena and leave room for the preys.
StartArea FitPredatorStart(const PredatorPreyConfig& c, int robots, double spacing, double radius) {
  const StartArea start = FitStartArea({StartArea::kSquare, c.start_square}, robots, spacing);
  const double half_arena = 0.5 * c.arena_size;
  const std::string what = "the start square (side " + ExactDouble(start.size) + " m for " +
                           std::to_string(robots) + " robots)";
  if (0.5 * start.size + radius > half_arena)
    throw InputError(c.start_where + ": " + what + " does not fit in the arena (arena.size " +
                     ExactDouble(c.arena_size) + " m)");
  if (0.5 * start.size + c.prey_clearance >= half_arena - kPreyWallMargin)
    throw InputError(c.start_where + ": " + what + " leaves no room for preys " +
                     ExactDouble(c.prey_clearance) +
                     " m from it (predator.prey_clearance) in the arena");
  return start;
}

}  // namespace

std::string PredatorPreySceneXml(const PredatorPreyConfig& c, const Combination& combination,
                                 SceneUse use) {
  MjcfComposer scene(
      SceneSkeletonXml("predator_prey", c.timestep, combination.robots + combination.preys,
                       WalledArenaXml(c.arena_size, c.wall_thickness, c.wall_height,
                                      c.fidelity == Fidelity::kAquatic),
                       FidelityOptionAttributes(c.fidelity, c.water)),
      "predator-prey scene");
  scene.AddInstance(ResolveDataPath("models/arena.xml"), "");
  // predators, then preys, each with its sensor sites
  const double predator_radius = BodyRadius(c.predator_model, c.fidelity);
  const double prey_radius = BodyRadius(c.prey_model, c.fidelity);
  for (int i = 0; i < combination.robots; ++i)
    AddSwarmRobot(scene, c.predator_model, 'r', i, use, [&](const std::string& prefix) {
      return PredatorSites(c, prefix, predator_radius);
    });
  for (int j = 0; j < combination.preys; ++j)
    AddSwarmRobot(scene, c.prey_model, 'q', j, use, [&](const std::string& prefix) {
      return SensorSitesXml(prefix, "wall", {kPreyWallDirection, -kPreyWallDirection}, prey_radius);
    });
  return scene.Xml();
}

PredatorPreyWorld BuildPredatorPreyWorld(const PredatorPreyConfig& c) {
  PredatorPreyWorld w;
  for (const Combination& combination : c.combinations) {
    // one compiled scene per combination
    PredatorPreyVariant v;
    v.combination = combination;
    v.xml = PredatorPreySceneXml(c, combination, SceneUse::kPhysics);
    v.display_xml = PredatorPreySceneXml(c, combination, SceneUse::kDisplay);
    v.model =
        CompileMjcf(v.xml, "predator_prey.xml", "predator-prey scene (" + c.predator_model + ")");
    v.predators =
        SwarmDrives(v.model.get(), 'r', combination.robots, c.fidelity, c.predator_model, c.water);
    v.preys = SwarmDrives(v.model.get(), 'q', combination.preys, c.fidelity, c.prey_model, c.water);
    ApplyPseudoReality(c.faults.reality, c.fidelity, v.predators, v.model.get());
    v.obstacles = RayObstacles(v.model.get(), w.wall_groups);
    // where the predators start; every robot within its wheels' speed in contacts
    const double radius = v.predators.front().body_radius();
    w.predator_spacing = 2 * radius + c.start_gap;
    w.prey_spacing = 2 * v.preys.front().body_radius() + c.start_gap;
    v.start = FitPredatorStart(c, combination.robots, w.predator_spacing, radius);
    v.walls = KinematicWalls(v.model.get(), w.wall_groups);
    for (const DiffDrive& robot : v.predators) v.walls.Add(robot);
    for (const DiffDrive& robot : v.preys) v.walls.Add(robot);
    for (const DiffDrive& predator : v.predators)
      v.speed_limit.Add(predator, c.predator_speed * c.faults.reality.SpeedScale());
    for (const DiffDrive& prey : v.preys) v.speed_limit.Add(prey, c.prey_speed);
    w.variants.push_back(std::move(v));
  }
  // sensor mounts, the same on every robot: read from the first predator and prey
  const mjModel* m = w.variants.front().model.get();
  if (c.sensing != PreySensing::kIdeal) w.eyes = ReadMounts(m, "r0_", "eye", 2, kSource);
  if (c.sensing == PreySensing::kCollective)
    w.collective = ReadMounts(m, "r0_", "collective", 4, kSource);
  if (c.sensing == PreySensing::kIdeal) w.ideal = ReadMounts(m, "r0_", "ideal", 4, kSource);
  w.robot = ReadMounts(m, "r0_", "robot", kRobotSensors, kSource);
  w.wall = ReadMounts(m, "r0_", "wall", 4, kSource);
  for (const SensorMount& mount : w.wall)
    w.wall_rays.emplace_back(mount.direction, c.wall_range, c.wall_opening, c.wall_rays);
  w.prey_wall = ReadMounts(m, "q0_", "wall", 2, kSource);
  for (const SensorMount& mount : w.prey_wall)
    w.prey_wall_rays.emplace_back(mount.direction, c.prey_wall_range, c.wall_opening, c.wall_rays);
  for (double direction : EvenDirections(kRobotSensors))
    w.prey_robot.push_back(
        {Vec2::Zero(), direction, Vec2(std::cos(direction), std::sin(direction))});
  // how far from a predator's centre its prey sensors reach: the preys' grid cell
  const double longest = c.profiles.MaxRange();  // every profile's eyes or ideal sensors
  for (const SensorMount& mount : w.eyes)
    w.prey_reach = std::max(w.prey_reach, longest + mount.offset.norm());
  for (const SensorMount& mount : w.ideal)
    w.prey_reach = std::max(w.prey_reach, longest + mount.offset.norm());
  for (const SensorProfile& p : c.profiles.profiles)
    w.cos_half_profile.push_back(std::cos(0.5 * p.opening));
  w.cos_half_eye = std::cos(0.5 * c.eye_opening);
  w.cos_half_collective = std::cos(0.5 * c.collective_opening);
  w.cos_half_robot = std::cos(0.5 * c.robot_opening);
  w.cos_half_ideal = std::cos(0.5 * c.ideal_opening);
  w.cos_half_prey_robot = std::cos(0.5 * M_PI / 2);
  w.sensor_height = m->body_pos[3 * w.variants.front().predators.front().base_body() + 2];
  w.substeps = static_cast<int>(std::lround(c.control_dt / c.timestep));
  return w;
}

}  // namespace swarmsense
