// The robots of an assembled swarm scene, in the scene MuJoCo steps and in the one drawn.
//
// Every robot of a kind shares its model file and sensor mounts, and the scenarios read the
// mounts (ReadMounts) and the wheel geometry (DiffDrive) from robot 0 of each kind. So the
// scene that is stepped carries robot 0 whole and the others without their sensor sites and
// decorative geoms (MjcfComposer::Parts::kPhysicsOnly): mj_step places every site and geom
// each step, and in experiment B's 30 robots they were most of its cost. The display scene
// (renderers, recordings, `swarmsense scene`) carries every robot whole; both have the same
// bodies and joints, so a state of one is a state of the other.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "src/physics/diff_drive.h"
#include "src/physics/mjcf_composer.h"

namespace swarmsense {

// Which scene a swarm scenario assembles.
enum class SceneUse {
  kPhysics,  // what MuJoCo steps: robots other than 0 of each kind without sites or decorations
  kDisplay,  // what renderers draw: every robot whole
};

// Adds robot `index` of kind `kind` (prefix "<kind><index>_") from `model_path` to `scene`,
// with `sites(prefix)` appended to its base when the scene shows it whole.
void AddSwarmRobot(MjcfComposer& scene, const std::string& model_path, char kind, int index,
                   SceneUse use, const std::function<std::string(const std::string&)>& sites);

// The drives of robots 0 .. count-1 of kind `kind` in a physics scene, the others sharing
// robot 0's wheel and body geometry.
std::vector<DiffDrive> SwarmDrives(const mjModel* m, char kind, int count, Fidelity fidelity,
                                   const std::string& model_path, const Water& water);

}  // namespace swarmsense
