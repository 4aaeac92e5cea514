// A differential-drive robot in MuJoCo, in one of several dynamics fidelities.
//
// Model conventions (see models/README.md), names after the instance prefix:
//   body  "base"                 the chassis; its pose is the robot's pose
//   geoms "left_wheel", "right_wheel"   their distance is the wheel base, their size[0] the
//                                        wheel radius
//   kinematic: joints "x", "y" (slide) and "yaw" (hinge) on "base"; velocity-controlled by
//              setting qvel before every physics step (exact planar differential drive)
//   wheeled:   a free joint on "base"; velocity actuators "left_motor", "right_motor" on the
//              wheel hinges; ctrl = wheel angular velocity (rad/s)
// The same two wheel speeds (m/s at the wheel rim) drive every fidelity.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "src/core/rng.h"
#include "src/physics/pose2.h"

namespace swarmsense {

enum class Fidelity { kKinematic, kWheeled };

// Wheel speed (m/s) of a network output o in [0, 1] (SPEC): v = (o - 0.5) * 2 * max_speed,
// times 1 + N(0, 1) * noise, clamped to +-max_speed. Draws one normal from `rng` every call.
double WheelCommand(double output, double max_speed, double noise, Rng& rng);

// "kinematic" / "wheeled".
const char* FidelityName(Fidelity fidelity);

class DiffDrive {
 public:
  DiffDrive() = default;
  // Looks up the robot `prefix` in `m`; throws InputError naming `source` if a part is missing.
  DiffDrive(const mjModel* m, const std::string& prefix, Fidelity fidelity,
            const std::string& source);

  // Current planar pose, read from qpos.
  Pose2 GetPose(const mjData* d) const;
  // Places the robot at `pose`, at rest (call mj_forward or step afterwards).
  void SetPose(const mjModel* m, mjData* d, const Pose2& pose) const;
  // Commands wheel rim speeds (m/s). Call before every mj_step: the kinematic fidelity turns
  // them into joint velocities at the current heading.
  void Drive(mjData* d, double v_left, double v_right) const;

  int base_body() const { return base_body_; }
  double wheel_base() const { return wheel_base_; }      // m, distance between the wheels
  double wheel_radius() const { return wheel_radius_; }  // m
  double body_radius() const { return body_radius_; }    // m, radius of the base's first geom
  Fidelity fidelity() const { return fidelity_; }

 private:
  Fidelity fidelity_ = Fidelity::kKinematic;
  int base_body_ = -1;
  int qpos_ = -1, dof_ = -1;           // first qpos / dof address of the base's joints
  int left_motor_ = -1, right_motor_ = -1;
  double base_z_ = 0;                  // initial height of the base (wheeled)
  double wheel_base_ = 0, wheel_radius_ = 0, body_radius_ = 0;
};

}  // namespace swarmsense
