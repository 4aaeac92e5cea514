#include "src/physics/hull_hydrostatics.h"

#include <algorithm>
#include <cmath>

#include "src/core/input_error.h"

namespace swarmsense {

HullHydrostatics::HullHydrostatics(const mjModel* m, int base_body, const std::string& prefix,
                                   const Water& water, const std::string& source,
                                   double damping_ratio)
    : water_(water), body_(base_body) {
  water_.density = m->opt.density;  // the scene's medium is the one truth
  const int hull = mj_name2id(m, mjOBJ_GEOM, (prefix + "hull").c_str());
  if (hull < 0 || m->geom_bodyid[hull] != base_body || m->geom_type[hull] != mjGEOM_BOX)
    throw InputError(source + ": the aquatic robot needs a box geom 'hull' on its base body");
  // waterplane and column points from the hull box (assumed aligned with the body frame)
  const mjtNum* half = m->geom_size + 3 * hull;
  const mjtNum* centre = m->geom_pos + 3 * hull;
  area_ = 4 * half[0] * half[1];
  height_ = 2 * half[2];
  bottom_z_ = centre[2] - half[2];
  column_centre_x_ = centre[0];
  column_centre_y_ = centre[1];
  column_x_ = half[0] / std::sqrt(3.0);
  column_y_ = half[1] / std::sqrt(3.0);
  // mass, centre of mass and gravity of the whole drone
  mass_ = m->body_subtreemass[base_body];
  mju_copy3(com_, m->body_ipos + 3 * base_body);
  gravity_ = -m->opt.gravity[2];
  // damping at a fraction of critical: 2 zeta sqrt(stiffness * inertia)
  const double rho_g = water_.density * gravity_;
  const double heave_stiffness = rho_g * area_;
  const double roll_stiffness = rho_g * area_ * half[1] * half[1] / 3;   // rho g I_wp about x
  const double pitch_stiffness = rho_g * area_ * half[0] * half[0] / 3;  // rho g I_wp about y
  const mjtNum* inertia = m->body_inertia + 3 * base_body;
  heave_damping_ = 2 * damping_ratio * std::sqrt(heave_stiffness * mass_);
  roll_damping_ = 2 * damping_ratio * std::sqrt(roll_stiffness * inertia[0]);
  pitch_damping_ = 2 * damping_ratio * std::sqrt(pitch_stiffness * inertia[1]);
}

void HullHydrostatics::Apply(mjData* d, int qpos_address, int dof_address) const {
  const mjtNum* position = d->qpos + qpos_address;
  mjtNum rotation[9];
  mju_quat2Mat(rotation, d->qpos + qpos_address + 3);
  mjtNum com[3];
  mju_rotVecMat(com, com_, rotation);
  mju_addTo3(com, position);
  mjtNum* wrench = d->xfrc_applied + 6 * body_;
  mju_zero(wrench, 6);
  // buoyancy of the four columns, at the centres of their wetted parts
  const double column_area = area_ / 4;
  for (int i = 0; i < 4; ++i) {
    const mjtNum local[3] = {column_centre_x_ + (i & 1 ? column_x_ : -column_x_),
                             column_centre_y_ + (i & 2 ? column_y_ : -column_y_), bottom_z_};
    mjtNum bottom[3];
    mju_rotVecMat(bottom, local, rotation);
    mju_addTo3(bottom, position);
    const double surface = WaterSurfaceHeight(water_, bottom[0], bottom[1], d->time);
    const double depth = std::clamp(surface - bottom[2], 0.0, height_);
    const double lift = water_.density * gravity_ * column_area * depth;
    const mjtNum arm[3] = {bottom[0] - com[0], bottom[1] - com[1],
                           bottom[2] + 0.5 * depth - com[2]};
    wrench[2] += lift;
    wrench[3] += arm[1] * lift;  // (arm x (0, 0, lift))
    wrench[4] -= arm[0] * lift;
  }
  // heave damping, and roll and pitch damping about the hull's own axes (a free joint's
  // angular velocity is in the body frame)
  const mjtNum* velocity = d->qvel + dof_address;
  const mjtNum body_torque[3] = {-roll_damping_ * velocity[3], -pitch_damping_ * velocity[4], 0};
  mjtNum torque[3];
  mju_rotVecMat(torque, body_torque, rotation);
  wrench[2] -= heave_damping_ * velocity[2];
  mju_addTo3(wrench + 3, torque);
}

}  // namespace swarmsense
