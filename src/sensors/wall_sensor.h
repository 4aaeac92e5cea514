// Ray sensors (wall sensors): rays cast from a point on the robot's perimeter.
//
// A sensor with opening A and n rays casts rays at direction - A/2 + k A/(n-1), k = 0..n-1
// (both edges included), all from its mount point; each ray reads (range - dist) / range when
// it hits a geom of the sensed groups within range, else 0; the sensor reads the mean.
// Rays see geoms by geom group (walls are group 1), so the robot's own parts never block them.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "src/core/pose2.h"

namespace swarmsense {

class RaySensor {
 public:
  RaySensor() = default;
  // `direction` and `opening` in rad (robot frame), `range` in m.
  RaySensor(double direction, double range, double opening, int rays);

  double range() const { return range_; }
  // Unit ray directions in the robot frame.
  const std::vector<Vec2>& rays() const { return rays_; }

 private:
  double range_ = 0;
  std::vector<Vec2> rays_;
};

// The geoms rays can hit. When they are all boxes fixed to the world (walls), rays are tested
// with mju_rayGeom against only the boxes within range of the sensor, which gives exactly what
// mj_ray would at a fraction of the cost; otherwise every ray goes through mj_ray.
class RayObstacles {
 public:
  RayObstacles() = default;
  RayObstacles(const mjModel* m, const mjtByte geomgroup[mjNGROUP]);

  // Nearest hit of the ray pnt + x vec (vec a unit vector), -1 if none.
  double Cast(const mjModel* m, const mjData* d, const mjtNum pnt[3], const mjtNum vec[3],
              const std::vector<int>& candidates) const;
  // Fills `candidates` with the boxes within `distance` of `point`; false when no geom can be
  // hit within that distance.
  bool Near(const Vec2& point, double distance, std::vector<int>* candidates) const;

 private:
  struct Box {
    Vec2 lo, hi;  // 2D bounds
    mjtNum pos[3], mat[9], size[3];
  };
  std::vector<Box> boxes_;
  bool static_boxes_only_ = false;
  mjtByte groups_[mjNGROUP] = {0, 0, 0, 0, 0, 0};
};

// Mean reading of a ray sensor mounted at `origin` (world) on a robot with rotation
// (cos, sin of the heading) `c`, `s`, rays at height `z`, against `obstacles`.
double ReadRaySensor(const mjModel* m, const mjData* d, const Vec2& origin, double c, double s,
                     double z, const RaySensor& sensor, const RayObstacles& obstacles);
// The same with the rays cut at `range` (m) in place of the sensor's own: a sensor whose range
// the network sets. A range of 0 reads 0.
double ReadRaySensor(const mjModel* m, const mjData* d, const Vec2& origin, double c, double s,
                     double z, const RaySensor& sensor, const RayObstacles& obstacles,
                     double range);

}  // namespace swarmsense
