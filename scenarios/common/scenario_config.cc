#include "scenarios/common/scenario_config.h"

#include <cmath>

#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

void ReadController(ConfigNode& root, int default_hidden, int* hidden, CtrnnOptions* options) {
  ConfigNode controller = root.Child("controller");
  *hidden = static_cast<int>(controller.Integer("hidden", default_hidden, 1, 100));
  options->euler_step = controller.Number("euler_step", options->euler_step, 1e-6, 10);
}

void ReadCone(ConfigNode node, double* range, double* opening) {
  constexpr double kDeg = M_PI / 180;
  *range = node.Number("range", *range, 1e-3, 100000);
  *opening = node.Number("opening_deg", *opening / kDeg, 1e-3, 360) * kDeg;
}

Fidelity ReadFidelity(ConfigNode& root) {
  return root.Choice("fidelity", "kinematic", {"kinematic", "wheeled"}) == "kinematic"
             ? Fidelity::kKinematic
             : Fidelity::kWheeled;
}

double ReadTimestep(ConfigNode& root, Fidelity fidelity, double control_dt,
                    double kinematic_default, double wheeled_default) {
  ConfigNode physics = root.Child("physics");
  const double kinematic = physics.Number("kinematic_timestep", kinematic_default, 1e-4, 1);
  const double wheeled = physics.Number("wheeled_timestep", wheeled_default, 1e-4, 1);
  const double timestep = fidelity == Fidelity::kKinematic ? kinematic : wheeled;
  // the physics steps must fill a control step exactly
  const double ratio = control_dt / timestep;
  if (std::fabs(ratio - std::round(ratio)) > 1e-9 || ratio < 1)
    throw InputError(physics.Where(std::string(FidelityName(fidelity)) + "_timestep") +
                     ": must divide trial.control_dt (" + ExactDouble(control_dt) +
                     " s) a whole number of times");
  return timestep;
}

std::string ReadModelPath(ConfigNode& node, Fidelity fidelity, const std::string& stem) {
  const std::string kinematic = node.Text("kinematic_model", "models/" + stem + "_kinematic.xml");
  const std::string wheeled = node.Text("wheeled_model", "models/" + stem + "_wheeled.xml");
  const bool is_kinematic = fidelity == Fidelity::kKinematic;
  const std::string path = ResolveDataPath(is_kinematic ? kinematic : wheeled);
  if (!PathExists(path))
    throw InputError(node.Where(is_kinematic ? "kinematic_model" : "wheeled_model") +
                     ": MJCF model file not found: " + path);
  return path;
}

}  // namespace swarmsense
