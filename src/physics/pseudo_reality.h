// A pseudo-reality: the physical parameters of the robots and their world drawn around the
// model, as Ligot and Birattari (2020) test controllers on (docs/fidelities.md, "Pseudo-
// realities"). A reality changes the world, never what the controller knows of it: the thrust
// allocation, the servos' implicit integration and the hulls' hydrostatics keep the nominal
// model's coefficients, so a drawn reality is a reality gap.
//
//   faults:
//     reality:
//       mass_scale: 1.1       # x every robot's base body mass and inertia
//       gain: 0.95            # x both speed set-points (what a set-point achieves)
//       mismatch: 0.03        # left x (1 + mismatch / 2), right x (1 - mismatch / 2)
//       friction_scale: 1.2   # x every geom's sliding friction (wheeled only)
//       drag_scale: 0.8       # x the water's density and viscosity in MuJoCo's drag (aquatic only)
//       latency_steps: 1      # control steps between a set-point and the wheels (0 or 1 drawn)
//     sensors:
//       noise_sd: 0.02        # the reality's sensor noise is the faults'
//       (src/faults/fault_config.h)
//
// Absent, nothing changes: no parameter is applied and no trial differs by a bit.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "src/physics/diff_drive.h"

namespace swarmsense {

class ConfigNode;  // src/config/config_node.h: only ReadPseudoReality reads one (no YAML here)

struct PseudoReality {
  double mass_scale = 1;      // x base body mass and inertia of every robot
  double gain = 1;            // x both speed set-points
  double mismatch = 0;        // left x (1 + mismatch / 2), right x (1 - mismatch / 2)
  double friction_scale = 1;  // x sliding friction of every geom (wheeled)
  double drag_scale = 1;      // x option density and viscosity (aquatic)
  int latency_steps = 0;      // control steps of actuation latency

  // True when any parameter differs from the model.
  bool Any() const {
    return mass_scale != 1 || gain != 1 || mismatch != 0 || friction_scale != 1 ||
           drag_scale != 1 || latency_steps != 0;
  }
  // What a set-point of the left / right side is multiplied by.
  double LeftGain() const { return gain * (1 + 0.5 * mismatch); }
  double RightGain() const { return gain * (1 - 0.5 * mismatch); }
  // The fastest a set-point becomes, relative to the model (the kinematic speed cap's scale).
  double SpeedScale() const { return LeftGain() > RightGain() ? LeftGain() : RightGain(); }
};

// The ranges a pseudo-reality is drawn from (issue 30): mass +-20 %, gain +-10 %, mismatch up
// to 5 %, friction or drag +-30 %, sensor noise sd up to 0.05, latency 0 or 1 step.
inline constexpr double kRealityMassSpread = 0.2;
inline constexpr double kRealityGainSpread = 0.1;
inline constexpr double kRealityMismatchMax = 0.05;
inline constexpr double kRealityFrictionSpread = 0.3;
inline constexpr double kRealityNoiseMax = 0.05;

// A named, drawn pseudo-reality and its sensor noise (faults.sensors.noise_sd).
struct DrawnReality {
  std::string name;   // "reality_01", ...
  uint64_t seed = 0;  // the seed it was drawn from
  PseudoReality physics;
  double sensor_noise = 0;
};

// Pseudo-reality `index` (0-based, named reality_<index + 1>, two digits) of `fidelity`, drawn
// from DeriveSeed(seed, kPseudoReality, {index}), uniform within the ranges above, in this
// order: mass, gain, mismatch, friction-or-drag, noise, latency (each drawn in every
// fidelity; friction applies only to wheeled, drag only to aquatic, the other stays 1).
DrawnReality DrawPseudoReality(uint64_t seed, int index, Fidelity fidelity);

// The reality's config overrides' keys and values, exact ("faults.reality.mass_scale", ...).
std::vector<std::pair<std::string, std::string>> RealityOverrides(const DrawnReality& reality);

// `faults.reality` (every key optional); InputError on an unknown key or a value out of range.
PseudoReality ReadPseudoReality(ConfigNode& node);

// Applies `reality` to `m`, compiled for `fidelity`, whose evolved robots are `robots` (their
// DiffDrives already built from the nominal model): scales their base bodies' mass and
// inertia, every geom's sliding friction (wheeled) or the medium's density and viscosity
// (aquatic), and recomputes the model's derived constants (mj_setConst). Nothing when
// !reality.Any(). InputError naming the key when it does not apply to the fidelity.
void ApplyPseudoReality(const PseudoReality& reality, Fidelity fidelity,
                        std::span<const DiffDrive> robots, mjModel* m);

}  // namespace swarmsense
