#include "src/physics/kinematic_walls.h"

#include <algorithm>
#include <cmath>

namespace swarmsense {

namespace {

constexpr int kPasses = 3;  // a corner's two walls, and once more to settle

}  // namespace

KinematicWalls::KinematicWalls(const mjModel* m, const mjtByte groups[mjNGROUP]) {
  for (int g = 0; g < m->ngeom; ++g) {
    const int group = m->geom_group[g];
    if (group < 0 || group >= mjNGROUP || !groups[group]) continue;
    if (m->geom_bodyid[g] != 0 || m->geom_type[g] != mjGEOM_BOX) continue;
    if (!m->geom_contype[g] && !m->geom_conaffinity[g]) continue;
    mjtNum mat[9];
    mju_quat2Mat(mat, m->geom_quat + 4 * g);
    if (std::fabs(mat[8]) < 1 - 1e-9) continue;  // tilted: MuJoCo's contacts handle it
    const mjtNum* pos = m->geom_pos + 3 * g;
    const mjtNum* size = m->geom_size + 3 * g;
    walls_.push_back({Vec2(pos[0], pos[1]), Vec2(mat[0], mat[3]).normalized(), size[0], size[1]});
  }
}

void KinematicWalls::Add(const DiffDrive& robot) {
  if (robot.fidelity() != Fidelity::kKinematic) return;
  robots_.push_back({robot.qpos_address(), robot.dof_address(), robot.body_radius()});
}

bool KinematicWalls::PushOut(const Wall& wall, double radius, Vec2* end) {
  // the point in the box's frame, and how far outside the box it is along each axis
  const Vec2 offset = *end - wall.centre;
  const Vec2 normal_axis(-wall.axis.y(), wall.axis.x());
  const double x = offset.dot(wall.axis), y = offset.dot(normal_axis);
  const double out_x = std::fabs(x) - wall.half_x, out_y = std::fabs(y) - wall.half_y;
  // outside: push along the line from the box's closest point, to `radius` from it
  if (out_x > 0 || out_y > 0) {
    const double cx = std::clamp(x, -wall.half_x, wall.half_x),
                 cy = std::clamp(y, -wall.half_y, wall.half_y);
    const Vec2 away(x - cx, y - cy);
    const double distance = away.norm();
    if (distance >= radius) return false;
    const Vec2 local = Vec2(cx, cy) + away * (radius / distance);
    *end = wall.centre + local.x() * wall.axis + local.y() * normal_axis;
    return true;
  }
  // inside the box: out through the nearest face
  Vec2 local(x, y);
  if (out_x > out_y)
    local.x() = std::copysign(wall.half_x + radius, x);
  else
    local.y() = std::copysign(wall.half_y + radius, y);
  *end = wall.centre + local.x() * wall.axis + local.y() * normal_axis;
  return true;
}

bool KinematicWalls::Clip(const mjModel* m, mjData* d) const {
  const double dt = m->opt.timestep;
  bool stopped = false;
  for (const Robot& robot : robots_) {
    mjtNum* q = d->qpos + robot.qpos;
    mjtNum* v = d->qvel + robot.dof;
    // where the step would take the robot, pushed out of every wall it would end in
    const Vec2 start(q[0], q[1]);
    Vec2 end = start + dt * Vec2(v[0], v[1]);
    bool moved = false;
    for (int pass = 0; pass < kPasses; ++pass) {
      bool any = false;
      for (const Wall& wall : walls_) any = PushOut(wall, robot.radius, &end) || any;
      moved = moved || any;
      if (!any) break;
    }
    // the velocity that ends the step there
    if (!moved) continue;
    v[0] = (end.x() - start.x()) / dt;
    v[1] = (end.y() - start.y()) / dt;
    stopped = true;
  }
  return stopped;
}

}  // namespace swarmsense
