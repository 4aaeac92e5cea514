// Config keys every robot scenario reads the same way: the fidelity, the physics time step
// that goes with it, and the robot model file of that fidelity.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "src/config/config_node.h"
#include "src/control/ctrnn.h"
#include "src/physics/diff_drive.h"

namespace swarmsense {

// `setup:` at the config's root: one of the names of `setups` (default `default_name`), into
// `name`; returns the setup of that name.
template <typename Setup>
Setup ReadSetup(ConfigNode& root, const std::string& default_name,
                const std::vector<std::pair<std::string, Setup>>& setups, std::string* name) {
  std::vector<std::string> names;
  for (const auto& setup : setups) names.push_back(setup.first);
  *name = root.Choice("setup", default_name, names);
  for (const auto& setup : setups)
    if (setup.first == *name) return setup.second;
  return setups.front().second;  // not reached: Choice allows only the names
}

// `controller: {hidden, euler_step}`: the hidden layer's size (default `default_hidden`) and
// the CTRNN's integration step, into `hidden` and `options`.
void ReadController(ConfigNode& root, int default_hidden, int* hidden, CtrnnOptions* options);

// `trial: {steps, control_dt}` from the config's `trial` node (which may hold more keys): the
// control steps of a trial and their length (s); the values already there are the defaults.
void ReadTrialLength(ConfigNode& trial, int* steps, double* control_dt);

// `{range, opening_deg}` of one cone-sensor kind, into `range` (m) and `opening` (rad); the
// values already there are the defaults.
void ReadCone(ConfigNode node, double* range, double* opening);

// `fidelity: kinematic | wheeled | aquatic` at the config's root. A scenario that lacks a
// fidelity gives the ones it has in `supported`; the others are refused as "the SCENARIO
// scenario has no F fidelity".
Fidelity ReadFidelity(ConfigNode& root, const std::string& scenario = "",
                      const std::vector<std::string>& supported = {});

// `water: {density, viscosity, current_x, current_y, wave_amplitude, wave_period,
// wave_direction_deg}` at the config's root (used by the aquatic fidelity; src/physics/water.h).
Water ReadWater(ConfigNode& root);

// The scene's <option> attributes for `fidelity`: the water's for the aquatic one,
// kWheeledOptionAttributes for the wheeled one, none for the kinematic one.
std::string FidelityOptionAttributes(Fidelity fidelity, const Water& water);

// The wheeled fidelity's <option> attributes (docs/wheeled-speed.md): a friction-to-normal
// impedance ratio of 30, which keeps the wheels' soft contacts from creeping at the large time
// step the implicit wheel servos allow (src/physics/diff_drive.h).
inline constexpr const char* kWheeledOptionAttributes = "impratio=\"30\"";

// `physics: {kinematic_timestep, wheeled_timestep, aquatic_timestep}`: the MuJoCo step of
// `fidelity` (aquatic defaults to `aquatic_default`, or to the wheeled default when that is 0),
// which must divide `control_dt` a whole number of times (InputError otherwise).
double ReadTimestep(ConfigNode& root, Fidelity fidelity, double control_dt,
                    double kinematic_default, double wheeled_default, double aquatic_default = 0);

// `<node>.<fidelity>_model` (default models/<stem>_<fidelity>.xml):
// the resolved path of `fidelity`'s model, which must exist (InputError otherwise).
std::string ReadModelPath(ConfigNode& node, Fidelity fidelity, const std::string& stem);

}  // namespace swarmsense
