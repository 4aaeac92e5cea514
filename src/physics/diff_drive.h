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
//   aquatic:   a free joint on "base", which floats (box geom "hull", hull_hydrostatics.h);
//              sites and motor actuators "left_thruster", "right_thruster" (site transmission:
//              ctrl = thrust in N along the site's x axis); no wheels
// The same two speed set-points (m/s; at the wheel rim, or of the thruster's side) drive every
// fidelity:
//   kinematic: the planar velocity of exact differential drive, v = (vl + vr) / 2,
//              omega = (vr - vl) / wheel base;
//   wheeled:   wheel angular velocity set-points vl / r, vr / r for the velocity servos;
//   aquatic:   each thruster pushes half the drag of the hull at its set-point,
//              T(v) = (k2 v |v| + k1 v) / 2 with MuJoCo's inertia-box drag coefficients of the
//              base body (k2 = rho s_y s_z / 2, k1 = 3 pi mu (s_x + s_y + s_z) / 3), clamped to
//              the actuator's range; equal set-points v so settle at speed v, and a pure turn
//              at a yaw rate proportional to v.
// The wheel base is the distance between the wheel geoms, or between the thruster sites when
// the model has no wheels.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>

#include <string>
#include <vector>

#include "src/core/rng.h"
#include "src/physics/hull_hydrostatics.h"
#include "src/physics/pose2.h"
#include "src/physics/water.h"

namespace swarmsense {

enum class Fidelity { kKinematic, kWheeled, kAquatic };

// Wheel speed (m/s) of a network output o in [0, 1] (SPEC): v = (o - 0.5) * 2 * max_speed,
// times 1 + N(0, 1) * noise, clamped to +-max_speed. Draws one normal from `rng` every call.
double WheelCommand(double output, double max_speed, double noise, Rng& rng);

// "kinematic" / "wheeled" / "aquatic".
const char* FidelityName(Fidelity fidelity);
// Every fidelity's name, in enum order.
const std::vector<std::string>& FidelityNames();
// The fidelity named `name` (one of FidelityNames(); InputError naming `where` otherwise).
Fidelity FidelityFromName(const std::string& name, const std::string& where);

class DiffDrive {
 public:
  DiffDrive() = default;
  // Looks up the robot `prefix` in `m`; throws InputError naming `source` if a part is missing.
  // `water` is the aquatic fidelity's (waves for the hull's buoyancy).
  DiffDrive(const mjModel* m, const std::string& prefix, Fidelity fidelity,
            const std::string& source, const Water& water = Water());

  // Current planar pose, read from qpos.
  Pose2 GetPose(const mjData* d) const;
  // Places the robot at `pose`, at rest (call mj_forward or step afterwards).
  void SetPose(const mjModel* m, mjData* d, const Pose2& pose) const;
  // Commands the two speed set-points (m/s). Call before every mj_step: the kinematic fidelity
  // turns them into joint velocities at the current heading, the aquatic one into thrusts and
  // the hull's buoyancy.
  void Drive(mjData* d, double v_left, double v_right) const;
  // Thrust (N) of one thruster at speed set-point v (aquatic), before clamping.
  double ThrustFor(double v) const { return 0.5 * (drag_quadratic_ * v * std::fabs(v) + drag_linear_ * v); }

  int base_body() const { return base_body_; }
  double wheel_base() const { return wheel_base_; }      // m, distance between the wheels
  double wheel_radius() const { return wheel_radius_; }  // m (0 for the aquatic drone)
  // m, radius of the base's first geom (a capsule's: its radius plus half its length)
  double body_radius() const { return body_radius_; }
  double max_thrust() const { return max_thrust_; }  // N per thruster (aquatic)
  int left_actuator() const { return left_motor_; }  // motor or thruster actuator, or -1
  int right_actuator() const { return right_motor_; }
  int left_thruster_site() const { return left_site_; }  // aquatic, else -1
  int right_thruster_site() const { return right_site_; }
  const HullHydrostatics& hydrostatics() const { return hydrostatics_; }
  Fidelity fidelity() const { return fidelity_; }

 private:
  // Drag coefficients, thrust limit and hydrostatics of the aquatic drone.
  void SetUpThrusters(const mjModel* m, const std::string& prefix, const Water& water,
                      const std::string& source);

  Fidelity fidelity_ = Fidelity::kKinematic;
  int base_body_ = -1;
  int qpos_ = -1, dof_ = -1;           // first qpos / dof address of the base's joints
  int left_motor_ = -1, right_motor_ = -1;
  int left_site_ = -1, right_site_ = -1;
  double base_z_ = 0;                  // initial height of the base (wheeled)
  double wheel_base_ = 0, wheel_radius_ = 0, body_radius_ = 0;
  double drag_quadratic_ = 0, drag_linear_ = 0, max_thrust_ = 0;  // aquatic
  HullHydrostatics hydrostatics_;                                 // aquatic
};

}  // namespace swarmsense
