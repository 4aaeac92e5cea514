// Pieces of MJCF text that every assembled scene shares.
#pragma once

#include <string>

namespace swarmsense {

// A <mujoco> skeleton: radian angles, Euler at `timestep`, contact buffers sized for `robots`
// robots, an off-screen buffer for renderers, a light, and `worldbody_xml` in the worldbody.
// MuJoCo 2.2.2's buffers are fixed (they overflow, or cost memory quadratically in njmax): a
// robot gets room for 8 contacts (4 with the ground, 4 with walls and neighbours) and 24
// constraint rows (ground contacts with friction take 4 rows each), and a solver stack for up to
// 8 degrees of freedom each (MuJoCo's default grows with njmax squared: 690 MB for 150 bodies).
// These are the sizes of the written scene (`swarmsense scene`); swarmsense's own runs fit
// them to the scene's geoms (FitBuffers). `option_attributes` go into <option> (e.g.
// WaterOptionAttributes for the aquatic fidelity).
std::string SceneSkeletonXml(const std::string& model_name, double timestep, int robots,
                             const std::string& worldbody_xml,
                             const std::string& option_attributes = "");

// The ground of a scene, a square of half side `half`: the floor (class "floor"), or for the
// aquatic fidelity the still water surface at z = 0 (class "water": drawn, touches nothing).
std::string GroundXml(double half, bool water);

// Floor and four walls (classes "floor" and "wall" of models/arena.xml) around a square of
// inner side `inner_size` centred at the origin; walls `thickness` thick, `height` tall. On
// water (GroundXml), the walls are a pool's, from 0.5 m below the surface.
std::string WalledArenaXml(double inner_size, double thickness, double height, bool water = false);

}  // namespace swarmsense
