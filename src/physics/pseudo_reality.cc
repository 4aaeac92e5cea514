#include "src/physics/pseudo_reality.h"

#include <cstdio>

#include "src/config/config_node.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/core/rng.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {

DrawnReality DrawPseudoReality(uint64_t seed, int index, Fidelity fidelity) {
  DrawnReality r;
  char name[32];
  std::snprintf(name, sizeof(name), "reality_%02d", index + 1);
  r.name = name;
  r.seed = DeriveSeed(seed, RngPurpose::kPseudoReality, {static_cast<uint64_t>(index)});
  Rng rng(r.seed);
  // every draw in every fidelity, so that one index means the same draws everywhere
  r.physics.mass_scale = rng.Uniform(1 - kRealityMassSpread, 1 + kRealityMassSpread);
  r.physics.gain = rng.Uniform(1 - kRealityGainSpread, 1 + kRealityGainSpread);
  r.physics.mismatch = rng.Uniform(-kRealityMismatchMax, kRealityMismatchMax);
  const double medium = rng.Uniform(1 - kRealityFrictionSpread, 1 + kRealityFrictionSpread);
  r.sensor_noise = rng.Uniform(0, kRealityNoiseMax);
  r.physics.latency_steps = static_cast<int>(rng.Below(2));
  // ground friction on wheels, drag on water, neither in the kinematic fidelity
  if (fidelity == Fidelity::kWheeled) r.physics.friction_scale = medium;
  if (fidelity == Fidelity::kAquatic) r.physics.drag_scale = medium;
  return r;
}

std::vector<std::pair<std::string, std::string>> RealityOverrides(const DrawnReality& reality) {
  const PseudoReality& p = reality.physics;
  return {{"faults.reality.mass_scale", ExactDouble(p.mass_scale)},
          {"faults.reality.gain", ExactDouble(p.gain)},
          {"faults.reality.mismatch", ExactDouble(p.mismatch)},
          {"faults.reality.friction_scale", ExactDouble(p.friction_scale)},
          {"faults.reality.drag_scale", ExactDouble(p.drag_scale)},
          {"faults.reality.latency_steps", std::to_string(p.latency_steps)},
          {"faults.sensors.noise_sd", ExactDouble(reality.sensor_noise)}};
}

PseudoReality ReadPseudoReality(ConfigNode& node) {
  PseudoReality p;
  p.mass_scale = node.Number("mass_scale", p.mass_scale, 0.01, 100);
  p.gain = node.Number("gain", p.gain, 0, 10);
  p.mismatch = node.Number("mismatch", p.mismatch, -1, 1);
  p.friction_scale = node.Number("friction_scale", p.friction_scale, 0, 100);
  p.drag_scale = node.Number("drag_scale", p.drag_scale, 0, 100);
  p.latency_steps = static_cast<int>(node.Integer("latency_steps", p.latency_steps, 0, 100));
  return p;
}

// InputError when `key` is set (not `nominal`) in a fidelity it does not apply to.
static void RequireFidelity(double value, double nominal, const char* key, Fidelity wanted,
                            Fidelity fidelity) {
  if (value == nominal || fidelity == wanted) return;
  throw InputError(std::string("faults.reality.") + key + ": applies only to the " +
                   FidelityName(wanted) + " fidelity, this scene is " + FidelityName(fidelity) +
                   " (leave it at " + ExactDouble(nominal) + "; docs/fidelities.md)");
}

void ApplyPseudoReality(const PseudoReality& reality, Fidelity fidelity,
                        std::span<const DiffDrive> robots, mjModel* m) {
  if (!reality.Any()) return;
  RequireFidelity(reality.friction_scale, 1, "friction_scale", Fidelity::kWheeled, fidelity);
  RequireFidelity(reality.drag_scale, 1, "drag_scale", Fidelity::kAquatic, fidelity);
  // the robots' base bodies: mass and inertia scale together (the same shape, denser)
  for (const DiffDrive& robot : robots) {
    const int b = robot.base_body();
    m->body_mass[b] *= reality.mass_scale;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= reality.mass_scale;
  }
  // ground friction: every contact's sliding friction is the larger of its geoms'
  for (int g = 0; g < m->ngeom; ++g) m->geom_friction[3 * g] *= reality.friction_scale;
  // water drag: MuJoCo's inertia-box drag is linear in density and in viscosity
  m->opt.density *= reality.drag_scale;
  m->opt.viscosity *= reality.drag_scale;
  // the constants the compiler derived from the masses (subtree masses, inverse weights)
  if (reality.mass_scale != 1) {
    DataPtr d = MakeData(m);
    mj_setConst(m, d.get());
  }
}

}  // namespace swarmsense
