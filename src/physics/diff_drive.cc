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

const char* FidelityName(Fidelity fidelity) {
  return fidelity == Fidelity::kKinematic ? "kinematic" : "wheeled";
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

DiffDrive::DiffDrive(const mjModel* m, const std::string& prefix, Fidelity fidelity,
                     const std::string& source)
    : fidelity_(fidelity) {
  base_body_ = Require(m, mjOBJ_BODY, prefix + "base", source, "body");
  // joints of the fidelity
  if (fidelity == Fidelity::kKinematic) {
    const int jx = Require(m, mjOBJ_JOINT, prefix + "x", source, "slide joint");
    const int jy = Require(m, mjOBJ_JOINT, prefix + "y", source, "slide joint");
    const int jyaw = Require(m, mjOBJ_JOINT, prefix + "yaw", source, "hinge joint");
    qpos_ = m->jnt_qposadr[jx];
    dof_ = m->jnt_dofadr[jx];
    if (m->jnt_qposadr[jy] != qpos_ + 1 || m->jnt_qposadr[jyaw] != qpos_ + 2)
      throw InputError(source + ": joints x, y, yaw must be declared in this order");
  } else {
    if (m->body_jntnum[base_body_] != 1 || m->jnt_type[m->body_jntadr[base_body_]] != mjJNT_FREE)
      throw InputError(source + ": the wheeled robot's base needs exactly one free joint");
    qpos_ = m->jnt_qposadr[m->body_jntadr[base_body_]];
    dof_ = m->jnt_dofadr[m->body_jntadr[base_body_]];
    left_motor_ = Require(m, mjOBJ_ACTUATOR, prefix + "left_motor", source, "actuator");
    right_motor_ = Require(m, mjOBJ_ACTUATOR, prefix + "right_motor", source, "actuator");
    base_z_ = m->qpos0[qpos_ + 2];
  }
  // geometry from the model's body tree (no mjData: large scenes have many robots)
  const int left = Require(m, mjOBJ_GEOM, prefix + "left_wheel", source, "geom");
  const int right = Require(m, mjOBJ_GEOM, prefix + "right_wheel", source, "geom");
  mjtNum pl[3], pr[3];
  PositionInBody(m, left, base_body_, pl);
  PositionInBody(m, right, base_body_, pr);
  wheel_base_ = std::hypot(pl[0] - pr[0], pl[1] - pr[1]);
  wheel_radius_ = m->geom_size[3 * left];
  body_radius_ = m->geom_size[3 * m->body_geomadr[base_body_]];
}

Pose2 DiffDrive::GetPose(const mjData* d) const {
  const mjtNum* q = d->qpos + qpos_;
  if (fidelity_ == Fidelity::kKinematic) return {q[0], q[1], q[2]};
  // yaw of the free body's quaternion (w, x, y, z)
  const double yaw = std::atan2(2 * (q[3] * q[6] + q[4] * q[5]), 1 - 2 * (q[5] * q[5] + q[6] * q[6]));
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
  // free joint: position at the model's height, yaw-only orientation, all of it at rest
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
  // wheel rim speed to wheel angular velocity
  d->ctrl[left_motor_] = v_left / wheel_radius_;
  d->ctrl[right_motor_] = v_right / wheel_radius_;
}

}  // namespace swarmsense
