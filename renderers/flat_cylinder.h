// MuJoCo's built-in cylinder with fewer triangles where they cannot change a pixel of the fast
// quality.
//
// MuJoCo 2.2.2 draws every cylinder geom (robot chassis and wheels, preys, the renderer's
// minimum-size discs) from one display list: two disks of numstacks / 2 rings and a side of
// numstacks bands, numslices around (28 x 16 by default: 1,344 triangles a cylinder, most of a
// 20-robot frame's vertex work). Under the fast quality's light, straight from above with no
// specular part, a flat disk has one colour everywhere and a side band's colour does not change
// along the axis; seen from above, the side lies inside the top's outline and shows only where it
// meets the top at the same depth. So each disk keeps MuJoCo's outer ring and fills the rest with
// one fan, and the side keeps its top band and merges the others into one: 280 triangles, every
// vertex that can decide a visible pixel computed with MuJoCo's own float expressions, the
// inner ones on MuJoCo's flat faces (tests/renderers/flat_cylinder_test.cc compares frames).
#pragma once

#include <mujoco/mujoco.h>

namespace swarmsense {

// Re-records `context`'s closed-cylinder list (made by mjr_makeContext from `m`, its GL context
// current) as described above; returns false, changing nothing, when the context's built-in lists
// are not laid out as MuJoCo 2.2.2's (8 lists, the closed cylinder the 4th).
bool FlattenCylinderList(const mjModel* m, const mjrContext& context);

}  // namespace swarmsense
