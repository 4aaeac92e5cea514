#include "src/sensors/wall_sensor.h"

#include <cmath>

namespace swarmsense {

RaySensor::RaySensor(double direction, double range, double opening, int rays) : range_(range) {
  // one ray per step of the spread, both edges included
  for (int k = 0; k < rays; ++k) {
    const double offset = rays == 1 ? 0.0 : -0.5 * opening + opening * k / (rays - 1);
    rays_.emplace_back(std::cos(direction + offset), std::sin(direction + offset));
  }
}

RayObstacles::RayObstacles(const mjModel* m, const mjtByte geomgroup[mjNGROUP]) {
  for (int i = 0; i < mjNGROUP; ++i) groups_[i] = geomgroup[i];
  static_boxes_only_ = true;
  for (int g = 0; g < m->ngeom; ++g) {
    const int group = m->geom_group[g];
    if (group < 0 || group >= mjNGROUP || !geomgroup[group] || m->geom_rgba[4 * g + 3] == 0)
      continue;
    // only boxes of the world body can be bounded once and for all
    if (m->geom_bodyid[g] != 0 || m->geom_type[g] != mjGEOM_BOX) {
      static_boxes_only_ = false;
      boxes_.clear();
      return;
    }
    Box box;
    mju_copy3(box.pos, m->geom_pos + 3 * g);
    mju_copy3(box.size, m->geom_size + 3 * g);
    mju_quat2Mat(box.mat, m->geom_quat + 4 * g);
    // 2D bounds of the rotated box: |R| * half-sizes
    double ex = 0, ey = 0;
    for (int k = 0; k < 3; ++k) {
      ex += std::fabs(box.mat[k]) * box.size[k];
      ey += std::fabs(box.mat[3 + k]) * box.size[k];
    }
    box.lo = Vec2(box.pos[0] - ex, box.pos[1] - ey);
    box.hi = Vec2(box.pos[0] + ex, box.pos[1] + ey);
    boxes_.push_back(box);
  }
}

bool RayObstacles::Near(const Vec2& point, double distance, std::vector<int>* candidates) const {
  candidates->clear();
  if (!static_boxes_only_) return true;
  for (size_t i = 0; i < boxes_.size(); ++i) {
    // distance from the point to the box, 0 inside
    const Vec2 nearest = point.cwiseMax(boxes_[i].lo).cwiseMin(boxes_[i].hi);
    if ((nearest - point).squaredNorm() <= distance * distance)
      candidates->push_back(static_cast<int>(i));
  }
  return !candidates->empty();
}

double RayObstacles::Cast(const mjModel* m, const mjData* d, const mjtNum pnt[3],
                          const mjtNum vec[3], const std::vector<int>& candidates) const {
  if (!static_boxes_only_) {
    int geom = -1;
    return mj_ray(m, d, pnt, vec, groups_, 1, -1, &geom);
  }
  // the nearest hit among the candidate boxes
  double best = -1;
  for (int i : candidates) {
    const Box& box = boxes_[i];
    const double x = mju_rayGeom(box.pos, box.mat, box.size, pnt, vec, mjGEOM_BOX);
    if (x >= 0 && (best < 0 || x < best)) best = x;
  }
  return best;
}

double ReadRaySensor(const mjModel* m, const mjData* d, const Vec2& origin, double c, double s,
                     double z, const RaySensor& sensor, const RayObstacles& obstacles) {
  return ReadRaySensor(m, d, origin, c, s, z, sensor, obstacles, sensor.range());
}

double ReadRaySensor(const mjModel* m, const mjData* d, const Vec2& origin, double c, double s,
                     double z, const RaySensor& sensor, const RayObstacles& obstacles,
                     double range) {
  thread_local std::vector<int> candidates;
  if (range <= 0 || !obstacles.Near(origin, range, &candidates)) return 0.0;
  // rotate the robot-frame rays by the heading and cast them
  const mjtNum point[3] = {origin.x(), origin.y(), z};
  double sum = 0;
  for (const Vec2& ray : sensor.rays()) {
    const mjtNum vec[3] = {c * ray.x() - s * ray.y(), s * ray.x() + c * ray.y(), 0};
    const double dist = obstacles.Cast(m, d, point, vec, candidates);
    if (dist >= 0 && dist < range) sum += (range - dist) / range;
  }
  return sum / sensor.rays().size();
}

}  // namespace swarmsense
