#include "scenarios/common/thrust_view.h"

namespace swarmsense {

void AddThrusts(const DiffDrive& drive, const mjData* d, SceneView* view) {
  if (drive.fidelity() != Fidelity::kAquatic || drive.max_thrust() <= 0) return;
  const double heading = drive.GetPose(d).heading;
  // the sites' last computed positions and this step's commanded thrusts
  const int sites[2] = {drive.left_thruster_site(), drive.right_thruster_site()};
  const int actuators[2] = {drive.left_actuator(), drive.right_actuator()};
  for (int i = 0; i < 2; ++i) {
    const mjtNum* p = d->site_xpos + 3 * sites[i];
    view->thrusts.push_back(
        {Vec2(p[0], p[1]), p[2], heading, d->ctrl[actuators[i]] / drive.max_thrust()});
  }
}

}  // namespace swarmsense
