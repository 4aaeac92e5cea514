// Cone sensors: "is there a target within this range and opening, and how close/aligned?"
//
// Geometry (SPEC, resolved details): distance and bearing are measured centre to centre from
// the robot's centre; a target counts if d < range and |bearing - direction| < opening / 2.
// Readings are in [0, 1]:
//   proximity (prey, robot, nest, resource sensors): (range - d) / range of the closest target
//   bearing   (experiment B's eyes): (opening/2 - |off axis|) / (opening/2) of the best-aligned
// and 0 when no target counts. Walls can occlude a target (optional, by raycast).
#pragma once

#include <mujoco/mujoco.h>

#include <span>

#include "src/core/pose2.h"
#include "src/sensors/sensor_mount.h"

namespace swarmsense {

// One cone sensor on a robot.
struct ConeSensor {
  double direction = 0;  // rad, sensor axis in the robot frame (0 ahead, counter-clockwise)
  double range = 1;      // m
  double opening = 0;    // rad, full opening angle
};

// The target a cone sensor picked.
struct ConeHit {
  int target = -1;      // index into the target list, -1 when none
  double distance = 0;  // m, centre to centre
  double off_axis = 0;  // rad, |bearing - direction|
};

// Optional wall occlusion: a target hidden behind a geom of `geomgroup` does not count.
struct Occlusion {
  const mjModel* model = nullptr;  // null: no occlusion
  const mjData* data = nullptr;
  const mjtByte* geomgroup = nullptr;  // mjNGROUP flags of the groups that occlude
  double height = 0;                   // m, z of the sight lines
};

// A cone in the world frame, ready for many targets (no trigonometry per target).
struct ConeQuery {
  Vec2 origin = Vec2::Zero();  // m, world
  Vec2 axis = Vec2::UnitX();   // unit vector, world
  double range = 0;            // m
  double cos_half = 1;         // cosine of half the opening
  // The cone of `sensor` on a robot at `pose` (sensor at the robot's centre).
  static ConeQuery Of(const Pose2& pose, const ConeSensor& sensor);
};

// The cone of a sensor at `mount` on a robot at `pose` (rotation precomputed), world frame.
ConeQuery MountedCone(const Pose2& pose, const Rotation2& rotation, const SensorMount& mount,
                      double range, double cos_half);

// Closest target inside the cone.
ConeHit ClosestInCone(const ConeQuery& cone, std::span<const Vec2> targets,
                      const Occlusion& occlusion = {});
// The closest target inside each of `cones` (hits[k] for cones[k], as many), in one pass over
// the targets, no occlusion. Each distance equals ClosestInCone's; between targets at exactly
// the same distance the pick may depend on the targets' order.
void ClosestInCones(std::span<const ConeQuery> cones, std::span<const Vec2> targets,
                    std::span<ConeHit> hits);
// Best-aligned target (smallest |off axis|, then closest) inside the cone.
ConeHit BestAlignedInCone(const ConeQuery& cone, std::span<const Vec2> targets,
                          const Occlusion& occlusion = {});

// (range - d) / range for a hit, 0 for none.
double ProximityReading(const ConeHit& hit, double range);
// (opening/2 - off axis) / (opening/2) for a hit, 0 for none.
double BearingReading(const ConeHit& hit, double opening);

// Evenly spaced sensor directions: k * 360 / count deg, k = 0 .. count-1 (0 ahead, CCW).
double EvenDirection(int k, int count);

}  // namespace swarmsense
