// How walls stop robots in the kinematic fidelity: at the wall's face, never inside it.
//
// A kinematic robot moves by the velocity its wheels set (diff_drive.h), one MuJoCo step at a
// time. With a 0.1 s step a robot at 10 cm/s would cross 1 cm of a wall before MuJoCo's soft
// contact sees it, and be pushed out over the next 0.8 s. KinematicWalls resolves walls before
// each step instead: the step's planar displacement (timestep x qvel) is clipped so that the
// robot's disc ends the step outside every wall box, pushed out along the wall's normal at the
// point it would have reached. The part of the motion along the wall is kept, so a robot that
// drives into a wall stops at its face and slides along it at the along-wall part of its
// velocity; in a corner it stops. Robots away from walls are not touched (bit for bit).
// Contacts between robots stay MuJoCo's, capped by KinematicSpeedLimit after the step.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "src/core/pose2.h"
#include "src/physics/diff_drive.h"

namespace swarmsense {

class KinematicWalls {
 public:
  KinematicWalls() = default;
  // The walls: boxes of the world body in the geom groups flagged in `groups` that collide with
  // something, upright (a box tilted out of the plane is left to MuJoCo's contacts).
  KinematicWalls(const mjModel* m, const mjtByte groups[mjNGROUP]);
  // Keeps `robot` out of the walls; robots of other fidelities are ignored.
  void Add(const DiffDrive& robot);
  // Call after setting the wheels (DiffDrive::Drive) and before mj_step. True when it stopped
  // a robot at a wall this step (the robot touches it).
  bool Clip(const mjModel* m, mjData* d) const;
  int walls() const { return static_cast<int>(walls_.size()); }

 private:
  struct Wall {
    Vec2 centre, axis;  // in the plane; axis = the box's local x
    double half_x = 0, half_y = 0;
  };
  struct Robot {
    int qpos = -1, dof = -1;  // addresses of the robot's x, y, yaw joints
    double radius = 0;
  };
  // `end` pushed out of `wall` to `radius` from its surface; true when it moved.
  static bool PushOut(const Wall& wall, double radius, Vec2* end);
  std::vector<Wall> walls_;
  std::vector<Robot> robots_;
};

}  // namespace swarmsense
