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
//              omega = (vr - vl) / wheel base; contacts may then change it, but never beyond
//              the robot's wheel speed (kinematic_speed_limit.h, applied after every mj_step);
//   wheeled:   wheel angular velocity set-points vl / r, vr / r for the velocity servos; a
//              model with the numeric "implicit_servo" (data 1) has the servos' velocity
//              feedback integrated implicitly (backward Euler on the wheel's own inertia I:
//              ctrl = w + (w_cmd - w) / (1 + kv dt / I), w the wheel's angular velocity before
//              the step), stable at any time step, where MuJoCo's explicit Euler needs
//              I >= kv dt / 2 (MUJOCO-NOTES.md); the actuator's torque limit is unchanged;
//   aquatic:   thrust allocation from the hull's own drag: the thrusters push the surge force
//              that holds v = (vl + vr) / 2 and the yaw moment that holds omega = (vr - vl) / d,
//              in steady state on calm water, as a boat's controller would:
//                F(v) = k2 v|v| + k1 v,       k2 = rho s_y s_z / 2, k1 = 3 pi mu (s_x + s_y + s_z)
//                / 3, M(w) = c2 w|w| + c1 w,       c2 = rho s_z (s_x^4 + s_y^4) / 64, c1 = pi mu
//                s^3, T_left = F / 2 - M / (2 a),  T_right = F / 2 + M / (2 a),
//              MuJoCo's inertia-box drag coefficients of the base body (box s_x, s_y, s_z, mean
//              side s), a the thrusters' lateral arm (half their spacing), each thrust clamped
//              to the actuator's range. Equal set-points v settle at speed v (T = F(v) / 2, as
//              ThrustFor), a pure turn at omega = 2 v / d, a mixed command at both.
// The wheel base d is the distance between the wheel geoms; for a model without wheels, the
// model's numeric "wheel_base" (<custom><numeric name="wheel_base" data="..."/>: the aquatic
// twins' is their kinematic twin's, so that a command turns both alike), else the distance
// between its thruster sites.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/core/pose2.h"
#include "src/core/rng.h"
#include "src/physics/hull_hydrostatics.h"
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
  // `water` is the aquatic fidelity's (waves for the hull's buoyancy). `same_model`: another
  // instance of the same model file in `m` whose wheel and body geometry this one shares, for
  // an instance added without its decorative geoms (MjcfComposer::Parts::kPhysicsOnly).
  DiffDrive(const mjModel* m, const std::string& prefix, Fidelity fidelity,
            const std::string& source, const Water& water = Water(),
            const DiffDrive* same_model = nullptr);

  // Current planar pose, read from qpos.
  Pose2 GetPose(const mjData* d) const;
  // Places the robot at `pose`, at rest (call mj_forward or step afterwards).
  void SetPose(const mjModel* m, mjData* d, const Pose2& pose) const;
  // Commands the two speed set-points (m/s). Call before every mj_step: the kinematic fidelity
  // turns them into joint velocities at the current heading, the aquatic one into thrusts and
  // the hull's buoyancy.
  void Drive(mjData* d, double v_left, double v_right) const;
  // Thrust (N) of one thruster at equal set-points v (aquatic): half the surge drag F(v).
  double ThrustFor(double v) const { return 0.5 * SurgeDrag(v); }
  // Steady surge drag F(v) (N) at forward speed v, and yaw drag M(w) (N m) at yaw rate w
  // (aquatic; MuJoCo's inertia-box coefficients, above).
  double SurgeDrag(double v) const { return drag_quadratic_ * v * std::fabs(v) + drag_linear_ * v; }
  double YawDrag(double w) const {
    return yaw_drag_quadratic_ * w * std::fabs(w) + yaw_drag_linear_ * w;
  }
  // Thrusts (N, unclamped) that hold the set-points (vl, vr) in steady state (aquatic).
  void Thrusts(double v_left, double v_right, double* left, double* right) const;

  int base_body() const { return base_body_; }
  int qpos_address() const { return qpos_; }             // first qpos of the base's joints
  int dof_address() const { return dof_; }               // first dof of the base's joints
  double wheel_base() const { return wheel_base_; }      // m, distance between the wheels
  double wheel_radius() const { return wheel_radius_; }  // m (0 for the aquatic drone)
  // m, radius of the base's first geom (a capsule's: its radius plus half its length)
  double body_radius() const { return body_radius_; }
  double max_thrust() const { return max_thrust_; }  // N per thruster (aquatic)
  double thruster_arm() const {
    return thruster_arm_;
  }                                                  // m, lateral arm of each thruster (aquatic)
  int left_actuator() const { return left_motor_; }  // motor or thruster actuator, or -1
  int right_actuator() const { return right_motor_; }
  int left_thruster_site() const { return left_site_; }  // aquatic, else -1
  int right_thruster_site() const { return right_site_; }
  const HullHydrostatics& hydrostatics() const { return hydrostatics_; }
  Fidelity fidelity() const { return fidelity_; }
  bool implicit_servos() const { return left_wheel_dof_ >= 0; }  // wheeled, "implicit_servo"

 private:
  // Drag coefficients, thrust limit and hydrostatics of the aquatic drone (the hull's of
  // `same_model`, if given).
  void SetUpThrusters(const mjModel* m, const std::string& prefix, const Water& water,
                      const std::string& source, const DiffDrive* same_model);
  // The implicit servos' wheel dofs and scales, when the model asks for them (wheeled).
  void SetUpImplicitServos(const mjModel* m, const std::string& prefix, const std::string& source);
  // The set-point `w_cmd` (rad/s) of motor `side` (0 left, 1 right) as ctrl, implicit when the
  // model asks for it.
  double ServoControl(const mjData* d, int side, double w_cmd) const;

  Fidelity fidelity_ = Fidelity::kKinematic;
  int base_body_ = -1;
  int qpos_ = -1, dof_ = -1;  // first qpos / dof address of the base's joints
  int left_motor_ = -1, right_motor_ = -1;
  int left_wheel_dof_ = -1, right_wheel_dof_ = -1;  // wheeled, with an implicit servo, else -1
  double servo_scale_[2] = {1, 1};                  // 1 / (1 + kv dt / I) per motor (wheeled)
  double servo_gear_[2] = {1, 1};                   // the motors' gears
  int left_site_ = -1, right_site_ = -1;
  double base_z_ = 0;  // initial height of the base (wheeled)
  double wheel_base_ = 0, wheel_radius_ = 0, body_radius_ = 0;
  double drag_quadratic_ = 0, drag_linear_ = 0, max_thrust_ = 0;  // aquatic
  double yaw_drag_quadratic_ = 0, yaw_drag_linear_ = 0, thruster_arm_ = 0;
  HullHydrostatics hydrostatics_;  // aquatic
};

}  // namespace swarmsense
