#include "scenarios/common/scenario_config.h"

#include <algorithm>
#include <cmath>

#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

void ReadController(ConfigNode& root, int default_hidden, int* hidden, CtrnnOptions* options) {
  ConfigNode controller = root.Child("controller");
  *hidden = static_cast<int>(controller.Integer("hidden", default_hidden, 1, 100));
  options->euler_step = controller.Number("euler_step", options->euler_step, 1e-6, 10);
}

void ReadTrialLength(ConfigNode& trial, int* steps, double* control_dt) {
  *steps = static_cast<int>(trial.Integer("steps", *steps, 1, 10000000));
  *control_dt = trial.Number("control_dt", *control_dt, 1e-3, 10);
}

void ReadCone(ConfigNode node, double* range, double* opening) {
  constexpr double kDeg = M_PI / 180;
  *range = node.Number("range", *range, 1e-3, 100000);
  *opening = node.Number("opening_deg", *opening / kDeg, 1e-3, 360) * kDeg;
}

Fidelity ReadFidelity(ConfigNode& root, const std::string& scenario,
                      const std::vector<std::string>& supported) {
  const std::string name = root.Choice("fidelity", "kinematic", FidelityNames());
  // a fidelity the scenario has no models for
  if (!supported.empty() &&
      std::find(supported.begin(), supported.end(), name) == supported.end()) {
    std::string list;
    for (const std::string& s : supported) list += (list.empty() ? "" : ", ") + s;
    root.Fail("fidelity",
              "the " + scenario + " scenario has no " + name + " fidelity; it has: " + list);
  }
  return FidelityFromName(name, root.Where("fidelity"));
}

Water ReadWater(ConfigNode& root) {
  ConfigNode node = root.Child("water");
  Water water;
  water.density = node.Number("density", water.density, 1, 2000);
  water.viscosity = node.Number("viscosity", water.viscosity, 0, 1);
  water.current_x = node.Number("current_x", water.current_x, -10, 10);
  water.current_y = node.Number("current_y", water.current_y, -10, 10);
  water.wave_amplitude = node.Number("wave_amplitude", water.wave_amplitude, 0, 2);
  water.wave_period = node.Number("wave_period", water.wave_period, 0.5, 30);
  water.wave_direction = node.Number("wave_direction_deg", 0, -360, 360) * M_PI / 180;
  return water;
}

std::string FidelityOptionAttributes(Fidelity fidelity, const Water& water) {
  if (fidelity == Fidelity::kWheeled) return kWheeledOptionAttributes;
  return fidelity == Fidelity::kAquatic ? WaterOptionAttributes(water) : "";
}

double ReadTimestep(ConfigNode& root, Fidelity fidelity, double control_dt,
                    double kinematic_default, double wheeled_default, double aquatic_default) {
  ConfigNode physics = root.Child("physics");
  if (aquatic_default == 0) aquatic_default = wheeled_default;
  const double steps[] = {physics.Number("kinematic_timestep", kinematic_default, 1e-4, 1),
                          physics.Number("wheeled_timestep", wheeled_default, 1e-4, 1),
                          physics.Number("aquatic_timestep", aquatic_default, 1e-4, 1)};
  const double timestep = steps[static_cast<int>(fidelity)];
  // the physics steps must fill a control step exactly
  const double ratio = control_dt / timestep;
  if (std::fabs(ratio - std::round(ratio)) > 1e-9 || ratio < 1)
    throw InputError(physics.Where(std::string(FidelityName(fidelity)) + "_timestep") +
                     ": must divide trial.control_dt (" + ExactDouble(control_dt) +
                     " s) a whole number of times");
  return timestep;
}

std::string ReadModelPath(ConfigNode& node, Fidelity fidelity, const std::string& stem) {
  std::string chosen, key;
  for (const std::string& name : FidelityNames()) {
    const std::string path = node.Text(name + "_model", "models/" + stem + "_" + name + ".xml");
    if (name == FidelityName(fidelity)) chosen = path, key = name + "_model";
  }
  const std::string path = ResolveDataPath(chosen);
  if (!PathExists(path)) throw InputError(node.Where(key) + ": MJCF model file not found: " + path);
  // a regular file of bounded size (not a folder, FIFO or device)
  try {
    RequireRegularFile(path, "MJCF model", kMaxModelFileBytes);
  } catch (const InputError& error) {
    throw InputError(node.Where(key) + ": " + error.what());
  }
  return path;
}

}  // namespace swarmsense
