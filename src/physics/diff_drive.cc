#include "src/physics/diff_drive.h"

#include <algorithm>
#include <cmath>

#include "src/core/input_error.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {

double WheelCommand(double output, double max_speed, double noise, Rng& rng) {
  const double v = (output - 0.5) * 2 * max_speed * (1 + rng.Normal() * noise);
  return std::clamp(v, -max_speed, max_speed);
}

const std::vector<std::string>& FidelityNames() {
  static const std::vector<std::string> names = {"kinematic", "wheeled", "aquatic"};
  return names;
}

const char* FidelityName(Fidelity fidelity) {
  return FidelityNames()[static_cast<int>(fidelity)].c_str();
}

Fidelity FidelityFromName(const std::string& name, const std::string& where) {
  const std::vector<std::string>& names = FidelityNames();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<Fidelity>(i);
  std::string allowed;
  for (const std::string& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
  throw InputError(where + ": unknown fidelity '" + name + "' (allowed: " + allowed + ")");
}

static int Require(const mjModel* m, mjtObj type, const std::string& name,
                   const std::string& source, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(source + ": the robot model has no " + what + " '" + name + "'");
  return id;
}

// Position of `geom` in the frame of its ancestor `body`, from the model's local frames.
static void PositionInBody(const mjModel* m, int geom, int body, mjtNum out[3]) {
  mju_copy3(out, m->geom_pos + 3 * geom);
  for (int b = m->geom_bodyid[geom]; b != body && b > 0; b = m->body_parentid[b]) {
    mjtNum rotated[3];
    mju_rotVecQuat(rotated, out, m->body_quat + 4 * b);
    mju_add3(out, rotated, m->body_pos + 3 * b);
  }
}

// The base's single free joint (wheeled and aquatic fidelities).
static int FreeJoint(const mjModel* m, int base_body, const std::string& source, const char* what) {
  if (m->body_jntnum[base_body] != 1 || m->jnt_type[m->body_jntadr[base_body]] != mjJNT_FREE)
    throw InputError(source + ": the " + what + " robot's base needs exactly one free joint");
  return m->body_jntadr[base_body];
}

// The radius of `body`'s first geom (a capsule's: its radius plus half its length).
static double FirstGeomRadius(const mjModel* m, int body, const std::string& source) {
  const int geom = m->body_geomadr[body];
  if (geom < 0) throw InputError(source + ": the robot's base has no geom");
  const double radius = m->geom_size[3 * geom];
  return m->geom_type[geom] == mjGEOM_CAPSULE ? radius + m->geom_size[3 * geom + 1] : radius;
}

// Distance between two named geoms or sites of the robot, in the base's frame.
static double Spacing(const mjModel* m, mjtObj type, int a, int b, int base_body) {
  mjtNum pa[3], pb[3];
  if (type == mjOBJ_GEOM) {
    PositionInBody(m, a, base_body, pa);
    PositionInBody(m, b, base_body, pb);
  } else {
    mju_copy3(pa, m->site_pos + 3 * a);  // thruster sites sit on the base itself
    mju_copy3(pb, m->site_pos + 3 * b);
  }
  return std::hypot(pa[0] - pb[0], pa[1] - pb[1]);
}

DiffDrive::DiffDrive(const mjModel* m, const std::string& prefix, Fidelity fidelity,
                     const std::string& source, const Water& water, const DiffDrive* same_model)
    : fidelity_(fidelity) {
  base_body_ = Require(m, mjOBJ_BODY, prefix + "base", source, "body");
  // joints and actuators of the fidelity
  if (fidelity == Fidelity::kKinematic) {
    const int jx = Require(m, mjOBJ_JOINT, prefix + "x", source, "slide joint");
    const int jy = Require(m, mjOBJ_JOINT, prefix + "y", source, "slide joint");
    const int jyaw = Require(m, mjOBJ_JOINT, prefix + "yaw", source, "hinge joint");
    qpos_ = m->jnt_qposadr[jx];
    dof_ = m->jnt_dofadr[jx];
    if (m->jnt_qposadr[jy] != qpos_ + 1 || m->jnt_qposadr[jyaw] != qpos_ + 2)
      throw InputError(source + ": joints x, y, yaw must be declared in this order");
  } else {
    const int joint = FreeJoint(m, base_body_, source, FidelityName(fidelity));
    qpos_ = m->jnt_qposadr[joint];
    dof_ = m->jnt_dofadr[joint];
    const char* motor = fidelity == Fidelity::kWheeled ? "motor" : "thruster";
    left_motor_ = Require(m, mjOBJ_ACTUATOR, prefix + "left_" + motor, source, "actuator");
    right_motor_ = Require(m, mjOBJ_ACTUATOR, prefix + "right_" + motor, source, "actuator");
    base_z_ = m->qpos0[qpos_ + 2];
  }
  // wheel base from the wheels (a twin's, when this instance has no decorations), else the
  // model's numeric, else the thrusters' spacing (no mjData: large scenes have many robots)
  const int left = mj_name2id(m, mjOBJ_GEOM, (prefix + "left_wheel").c_str());
  const int right = mj_name2id(m, mjOBJ_GEOM, (prefix + "right_wheel").c_str());
  if (fidelity != Fidelity::kAquatic && same_model) {
    wheel_base_ = same_model->wheel_base_;
    wheel_radius_ = same_model->wheel_radius_;
  } else if (fidelity != Fidelity::kAquatic && left >= 0 && right >= 0) {
    wheel_base_ = Spacing(m, mjOBJ_GEOM, left, right, base_body_);
    wheel_radius_ = m->geom_size[3 * left];
  } else {
    const char* what =
        fidelity == Fidelity::kAquatic ? "site" : "geom left_wheel/right_wheel or site";
    const int ls = Require(m, mjOBJ_SITE, prefix + "left_thruster", source, what);
    const int rs = Require(m, mjOBJ_SITE, prefix + "right_thruster", source, what);
    wheel_base_ = Spacing(m, mjOBJ_SITE, ls, rs, base_body_);
    if (fidelity == Fidelity::kAquatic) left_site_ = ls, right_site_ = rs;
    const int numeric = mj_name2id(m, mjOBJ_NUMERIC, (prefix + "wheel_base").c_str());
    if (numeric >= 0) {
      const double declared =
          m->numeric_size[numeric] >= 1 ? m->numeric_data[m->numeric_adr[numeric]] : 0;
      if (!(declared > 0))
        throw InputError(source + ": the numeric 'wheel_base' must hold one positive number (m)");
      wheel_base_ = declared;
    }
  }
  // the body's radius: its first geom's (the twin's)
  body_radius_ = same_model ? same_model->body_radius_ : FirstGeomRadius(m, base_body_, source);
  if (fidelity == Fidelity::kAquatic) SetUpThrusters(m, prefix, water, source, same_model);
  if (fidelity == Fidelity::kWheeled) SetUpImplicitServos(m, prefix, source);
}

// Rotational inertia of hinge `joint`'s body about the hinge axis, plus the dof's armature.
static double HingeInertia(const mjModel* m, int joint) {
  const int body = m->jnt_bodyid[joint];
  // the axis in the body's inertial frame
  mjtNum axis[3], iquat_inv[4];
  mju_negQuat(iquat_inv, m->body_iquat + 4 * body);
  mju_rotVecQuat(axis, m->jnt_axis + 3 * joint, iquat_inv);
  const mjtNum* inertia = m->body_inertia + 3 * body;
  double about_axis = inertia[0] * axis[0] * axis[0] + inertia[1] * axis[1] * axis[1] +
                      inertia[2] * axis[2] * axis[2];
  // parallel axes: the centre of mass off the hinge line
  mjtNum offset[3], along;
  mju_sub3(offset, m->body_ipos + 3 * body, m->jnt_pos + 3 * joint);
  along = mju_dot3(offset, m->jnt_axis + 3 * joint);
  about_axis += m->body_mass[body] * (mju_dot3(offset, offset) - along * along);
  return about_axis + m->dof_armature[m->jnt_dofadr[joint]];
}

void DiffDrive::SetUpImplicitServos(const mjModel* m, const std::string& prefix,
                                    const std::string& source) {
  const int numeric = mj_name2id(m, mjOBJ_NUMERIC, (prefix + "implicit_servo").c_str());
  if (numeric < 0 || m->numeric_size[numeric] < 1 || m->numeric_data[m->numeric_adr[numeric]] != 1)
    return;
  int* dofs[2] = {&left_wheel_dof_, &right_wheel_dof_};
  const int motors[2] = {left_motor_, right_motor_};
  for (int side = 0; side < 2; ++side) {
    const int a = motors[side];
    // a velocity servo (gain kv, bias -kv) on a hinge
    const int joint = m->actuator_trnid[2 * a];
    const double kv = m->actuator_gainprm[a * mjNGAIN], gear = m->actuator_gear[6 * a];
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->jnt_type[joint] != mjJNT_HINGE || !(kv > 0) ||
        m->actuator_biasprm[a * mjNBIAS + 2] != -kv)
      throw InputError(source + ": implicit_servo needs velocity actuators on the wheel hinges");
    *dofs[side] = m->jnt_dofadr[joint];
    servo_gear_[side] = gear;
    servo_scale_[side] = 1 / (1 + kv * gear * gear * m->opt.timestep / HingeInertia(m, joint));
  }
}

double DiffDrive::ServoControl(const mjData* d, int side, double w_cmd) const {
  const int dof = side == 0 ? left_wheel_dof_ : right_wheel_dof_;
  if (dof < 0) return w_cmd;
  // the explicit servo at this ctrl gives the torque the implicit one would
  const double w = d->qvel[dof] * servo_gear_[side];
  return w + servo_scale_[side] * (w_cmd - w);
}

void DiffDrive::SetUpThrusters(const mjModel* m, const std::string& prefix, const Water& water,
                               const std::string& source, const DiffDrive* same_model) {
  // the water is the scene's medium (WaterOptionAttributes)
  if (m->opt.density <= 0)
    throw InputError(source +
                     ": the aquatic fidelity needs a scene with water (option density > 0)");
  // MuJoCo's equivalent inertia box of the base: s_x = sqrt(6 (I_y + I_z - I_x) / m), ...
  const mjtNum* inertia = m->body_inertia + 3 * base_body_;
  const double mass = m->body_mass[base_body_];
  double box[3];
  for (int i = 0; i < 3; ++i)
    box[i] = std::sqrt(
        std::max(mjMINVAL, inertia[(i + 1) % 3] + inertia[(i + 2) % 3] - inertia[i]) / mass * 6.0);
  // surge drag: rho s_y s_z / 2 v|v| + 3 pi mu s v; yaw drag: rho s_z (s_x^4 + s_y^4) / 64 w|w|
  // + pi mu s^3 w; s the box's mean side
  const double side = (box[0] + box[1] + box[2]) / 3;
  drag_quadratic_ = 0.5 * m->opt.density * box[1] * box[2];
  drag_linear_ = 3 * M_PI * m->opt.viscosity * side;
  yaw_drag_quadratic_ = m->opt.density * box[2] * (std::pow(box[0], 4) + std::pow(box[1], 4)) / 64;
  yaw_drag_linear_ = M_PI * m->opt.viscosity * side * side * side;
  // each thruster's lateral arm: the left one at +y, the right one at -y of the base
  thruster_arm_ = 0.5 * (m->site_pos[3 * left_site_ + 1] - m->site_pos[3 * right_site_ + 1]);
  if (!(thruster_arm_ > 0))
    throw InputError(source + ": the left thruster must sit left of the right one (site y)");
  if (!m->actuator_ctrllimited[left_motor_])
    throw InputError(source + ": the thruster actuators need a ctrlrange (the maximal thrust)");
  max_thrust_ = m->actuator_ctrlrange[2 * left_motor_ + 1];
  hydrostatics_ = same_model ? same_model->hydrostatics_.OnBody(base_body_)
                             : HullHydrostatics(m, base_body_, prefix, water, source);
}

Pose2 DiffDrive::GetPose(const mjData* d) const {
  const mjtNum* q = d->qpos + qpos_;
  if (fidelity_ == Fidelity::kKinematic) return {q[0], q[1], q[2]};
  // yaw of the free body's quaternion (w, x, y, z)
  const double yaw =
      std::atan2(2 * (q[3] * q[6] + q[4] * q[5]), 1 - 2 * (q[5] * q[5] + q[6] * q[6]));
  return {q[0], q[1], yaw};
}

void DiffDrive::SetPose(const mjModel* m, mjData* d, const Pose2& pose) const {
  mjtNum* q = d->qpos + qpos_;
  if (fidelity_ == Fidelity::kKinematic) {
    q[0] = pose.x;
    q[1] = pose.y;
    q[2] = pose.heading;
    for (int i = 0; i < 3; ++i) d->qvel[dof_ + i] = 0;
    return;
  }
  // free joint: position at the model's height (the aquatic hull at its waterline), yaw-only
  // orientation, all of it at rest
  q[0] = pose.x;
  q[1] = pose.y;
  q[2] = base_z_;
  q[3] = std::cos(pose.heading / 2);
  q[4] = 0;
  q[5] = 0;
  q[6] = std::sin(pose.heading / 2);
  for (int i = 0; i < m->nv; ++i)
    if (m->dof_bodyid[i] == base_body_ || m->body_rootid[m->dof_bodyid[i]] == base_body_)
      d->qvel[i] = 0;
}

void DiffDrive::Thrusts(double v_left, double v_right, double* left, double* right) const {
  // the surge force shared, the yaw moment as a thrust difference over the arms
  const double surge = SurgeDrag(0.5 * (v_left + v_right));
  const double turn = YawDrag((v_right - v_left) / wheel_base_) / (2 * thruster_arm_);
  *left = 0.5 * surge - turn;
  *right = 0.5 * surge + turn;
}

void DiffDrive::Drive(mjData* d, double v_left, double v_right) const {
  if (fidelity_ == Fidelity::kKinematic) {
    // exact planar differential drive at the current heading
    const double v = 0.5 * (v_left + v_right);
    const double heading = d->qpos[qpos_ + 2];
    d->qvel[dof_] = v * std::cos(heading);
    d->qvel[dof_ + 1] = v * std::sin(heading);
    d->qvel[dof_ + 2] = (v_right - v_left) / wheel_base_;
    return;
  }
  if (fidelity_ == Fidelity::kWheeled) {
    // wheel rim speed to wheel angular velocity
    d->ctrl[left_motor_] = ServoControl(d, 0, v_left / wheel_radius_);
    d->ctrl[right_motor_] = ServoControl(d, 1, v_right / wheel_radius_);
    return;
  }
  // aquatic: the thrusts that hold the set-points' surge speed and yaw rate, and the water's lift
  double left = 0, right = 0;
  Thrusts(v_left, v_right, &left, &right);
  d->ctrl[left_motor_] = std::clamp(left, -max_thrust_, max_thrust_);
  d->ctrl[right_motor_] = std::clamp(right, -max_thrust_, max_thrust_);
  hydrostatics_.Apply(d, qpos_, dof_);
}

}  // namespace swarmsense
