// Pieces of MJCF text that every assembled scene shares.
#pragma once

#include <string>

namespace swarmsense {

// A <mujoco> skeleton: radian angles, Euler at `timestep`, contact buffers sized for
// `bodies` bodies (MuJoCo 2.2.2's fixed buffers overflow otherwise), an off-screen buffer for
// renderers, a light, and `worldbody_xml` inside the worldbody.
std::string SceneSkeletonXml(const std::string& model_name, double timestep, int bodies,
                             const std::string& worldbody_xml);

// Floor and four walls (classes "floor" and "wall" of models/arena.xml) around a square of
// inner side `inner_size` centred at the origin; walls `thickness` thick, `height` tall.
std::string WalledArenaXml(double inner_size, double thickness, double height);

}  // namespace swarmsense
