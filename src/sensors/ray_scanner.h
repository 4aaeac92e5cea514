// A ray scanner whose field of view the network narrows, widens and turns (issue 18, thesis
// ch. 5: dynamic control is most promising for "multidimensional inputs such as laser
// scanners"): `rays` horizontal rays spread evenly over the current field of view, each hitting
// the nearest prey (a vertical cylinder) unless a wall is nearer, pooled into `bins` inputs.
//
// Ray i of N points at turn + fov ((i + 0.5) / N - 0.5) from the robot's heading. Ray i reads
// (range - d) / range for the nearest prey at distance d < range along it, 0 if a wall comes
// first or nothing is in range. Bin b (of B, N a multiple of B) holds rays b N/B .. (b+1) N/B - 1
// and reads the largest of their readings: the closest prey in that part of the view.
// Distances are MuJoCo's own ray-geom intersections (mju_rayGeom: cylinders for preys, the
// walls' boxes through RayObstacles), so a scene with the preys as cylinder geoms gives the
// same readings through mj_ray (tests/sensors/ray_scanner_test.cc).
#pragma once

#include <span>
#include <vector>

#include "src/core/pose2.h"
#include "src/sensors/wall_sensor.h"

namespace swarmsense {

struct ScannerShape {
  int rays = 16;
  int bins = 4;
  double range = 3.0;          // m
  double prey_radius = 0.025;  // m, the preys' cylinders (models/prey.xml's marker)
  double prey_half_height = 0.01;
};

class RayScanner {
 public:
  RayScanner() = default;
  explicit RayScanner(const ScannerShape& shape) : shape_(shape) {}

  // The bins' readings (`out`, shape.bins values) of a scanner at `origin` (world, at height
  // `z`) looking `heading + turn` with field of view `fov` (rad), over `preys` (centres at the
  // height of their cylinders' middle, `prey_z`) and the walls in `obstacles`.
  void Read(const mjModel* m, const mjData* d, const Vec2& origin, double z, double heading,
            double fov, double turn, std::span<const Vec2> preys, double prey_z,
            const RayObstacles& obstacles, std::span<double> out) const;
  // The world direction (rad) of ray i.
  double RayAngle(int i, double heading, double fov, double turn) const;
  const ScannerShape& shape() const { return shape_; }

 private:
  ScannerShape shape_;
};

}  // namespace swarmsense
