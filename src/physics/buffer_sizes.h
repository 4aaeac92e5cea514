// How much room a scene's mjData needs for contacts, constraint rows and solver scratch.
// MuJoCo 2.2.2 allocates these once per mjData, from mjModel's nconmax, njmax and nstack; its
// default stack grows with njmax squared (690 MB for the 150-body scalability scene), and
// mj_makeData writes every byte of it.
#pragma once

#include <mujoco/mujoco.h>

namespace swarmsense {

struct BufferSizes {
  int contacts = 0;  // nconmax
  int rows = 0;      // njmax: scalar constraint rows
  int stack = 0;     // nstack: mjtNums of solver scratch
};

// The bound for `m`, from its geoms. Every free body (a robot, a prey, a hull) touches:
//  - each static plane it collides with once per contact point of its geoms (sphere 1,
//    capsule 2, other shapes 4);
//  - at most 2 static non-plane geoms at once (walls meeting at a corner);
//  - at most 8 other bodies (4 pairs of its own), one contact point each per geom pair.
// Rows per contact: 1 for condim 1, else 2 (condim - 1) (pyramidal friction). The stack holds
// the solver's scratch: Newton about 3 nv^2 (kinematic robots) to 5.1 nv^2 (wheeled ones), PGS
// also about 4 nv per row (measured in jammed scenes, tests/physics/buffer_sizes_test.cc); the
// bound takes about twice that: 10 nv^2 + 200 per row + 100 per dof, and 5 nv per row more for
// PGS. Too small a stack is a MuJoCo error (exit 3), too
// few contacts a "contact buffer full" warning that fails the trial.
BufferSizes NeededBuffers(const mjModel* m);

// Sets m's nconmax, njmax and nstack to NeededBuffers(m): the next mj_makeData allocates that.
void FitBuffers(mjModel* m);

}  // namespace swarmsense
