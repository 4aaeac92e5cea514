#include "src/physics/kinematic_speed_limit.h"

#include <cmath>

namespace swarmsense {

namespace {

// Relative excess left alone: set-points clamped to the top speed come out of cos and sin a
// few ulps above it, and capping those would only add rounding noise to every trajectory.
constexpr double kSlack = 1e-9;

}  // namespace

void KinematicSpeedLimit::Add(const DiffDrive& robot, double max_speed) {
  if (robot.fidelity() != Fidelity::kKinematic) return;
  limits_.push_back(
      {robot.qpos_address(), robot.dof_address(), max_speed, 2 * max_speed / robot.wheel_base()});
}

void KinematicSpeedLimit::Apply(const mjModel* m, mjData* d) const {
  const double dt = m->opt.timestep;
  for (const Limit& limit : limits_) {
    mjtNum* q = d->qpos + limit.qpos;
    mjtNum* v = d->qvel + limit.dof;
    // planar speed over the step, scaled down along its own direction
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1]);
    if (speed > limit.speed * (1 + kSlack)) {
      const double cut = 1 - limit.speed / speed;
      for (int i = 0; i < 2; ++i) {
        q[i] -= dt * v[i] * cut;
        v[i] -= v[i] * cut;
      }
    }
    // yaw rate within the wheels' fastest turn
    if (std::fabs(v[2]) > limit.yaw_rate * (1 + kSlack)) {
      const double capped = std::copysign(limit.yaw_rate, v[2]);
      q[2] -= dt * (v[2] - capped);
      v[2] = capped;
    }
  }
}

}  // namespace swarmsense
