// How contacts resolve in the kinematic fidelity: within the robots' own speed.
//
// A kinematic robot's joint velocities are set to the exact differential-drive velocity before
// every mj_step (diff_drive.h). MuJoCo's frictionless soft contacts then change the velocity
// that the step integrates: they remove the part that drives into a wall or another body (so a
// robot slides along what it touches), but they also push penetrating bodies apart, and that
// push can carry a robot faster than its wheels go (robots started overlapping were ejected
// at up to 6x their top speed; robots shoving each other at 1.02-1.04x).
//
// KinematicSpeedLimit caps what contacts may do, once, after every mj_step: each robot's
// planar velocity of the step is scaled down, keeping its direction, to at most the robot's
// maximal wheel speed, and its yaw rate to its wheels' fastest turn, 2 max_speed / wheel base;
// the step's displacement (qpos += timestep * qvel) is taken back by the same amount, so qpos
// and qvel stay consistent. Walls stop and slide robots before the step (kinematic_walls.h), so
// what is left here are robot-robot contacts; whatever penetration the cap leaves is resolved
// by the contacts of the next steps, no faster than the wheels allow. Robots of the wheeled and
// aquatic fidelities are real dynamics and are not limited.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "src/physics/diff_drive.h"

namespace swarmsense {

class KinematicSpeedLimit {
 public:
  // Limits `robot` to `max_speed` (m/s, its fastest wheel set-point); robots of other
  // fidelities are ignored.
  void Add(const DiffDrive& robot, double max_speed);
  // Call after every mj_step: caps each added robot's velocity and displacement of that step.
  void Apply(const mjModel* m, mjData* d) const;
  // Robots it limits.
  int size() const { return static_cast<int>(limits_.size()); }

 private:
  struct Limit {
    int qpos = -1, dof = -1;  // addresses of the robot's x, y, yaw joints
    double speed = 0;         // m/s, in the plane
    double yaw_rate = 0;      // rad/s
  };
  std::vector<Limit> limits_;
};

}  // namespace swarmsense
