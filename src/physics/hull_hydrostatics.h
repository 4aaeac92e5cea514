// Buoyancy and restoring forces of a surface hull, which MuJoCo 2.2.2 does not compute.
//
// The hull is the box geom "hull" of the drone's base body (models/README.md): its bottom face
// is the waterplane (length L, beam B, area A = L B). Archimedes over four vertical columns of
// area A / 4 under the points (+-L/(2 sqrt 3), +-B/(2 sqrt 3)) of the bottom face; these points
// give the rectangle's area and its first and second moments exactly, so the four columns
// reproduce the hull's heave stiffness rho g A and its waterplane restoring moments. Each
// column pushes up with rho g (A / 4) depth at the centre of its wetted part, where depth is
// how far the column's bottom lies below the local water surface (capped at the hull's
// height). MuJoCo's fluid model has no free surface and so no wave-making damping: a linear
// heave, roll and pitch damping at `damping_ratio` of critical stands in for it. Drag in the
// plane (surge, sway, yaw) is MuJoCo's own fluid model.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "src/physics/water.h"

namespace swarmsense {

class HullHydrostatics {
 public:
  HullHydrostatics() = default;
  // The hull of `base_body` (its geom prefix + "hull"); throws InputError naming `source` if
  // it is missing or not a box. The water's density is the model's (option density); `water`
  // gives its waves.
  HullHydrostatics(const mjModel* m, int base_body, const std::string& prefix, const Water& water,
                   const std::string& source, double damping_ratio = 0.3);

  // The same hull on `base_body`, another instance of the same model (one without its
  // decorative geoms, the hull among them: MjcfComposer::Parts::kPhysicsOnly).
  HullHydrostatics OnBody(int base_body) const {
    HullHydrostatics twin = *this;
    twin.body_ = base_body;
    return twin;
  }

  // Writes the buoyancy and damping of the hull's state in `d` (qpos, qvel of its free joint
  // at `qpos_address` / `dof_address`) into d->xfrc_applied. Call before every mj_step.
  void Apply(mjData* d, int qpos_address, int dof_address) const;

  // The depth of the hull's bottom below still water when it floats at rest: m / (rho A).
  double design_draft() const { return mass_ / (water_.density * area_); }
  // Height of the hull's bottom above the base body's origin (negative: below it).
  double bottom_z() const { return bottom_z_; }

 private:
  Water water_;
  int body_ = -1;
  double mass_ = 0, gravity_ = 9.81;
  double area_ = 0, height_ = 0, bottom_z_ = 0;
  double column_x_ = 0, column_y_ = 0, column_centre_x_ = 0, column_centre_y_ = 0;
  double com_[3] = {0, 0, 0};                    // centre of mass in the body frame
  double heave_damping_ = 0;                     // N s/m
  double roll_damping_ = 0, pitch_damping_ = 0;  // N m s/rad
};

}  // namespace swarmsense
