// What the renderer draws of a drone's thrusters (SceneView::thrusts), shared by every
// scenario that can run in the aquatic fidelity.
#pragma once

#include "src/eval/scene_view.h"
#include "src/physics/diff_drive.h"

namespace swarmsense {

// Appends the two thrusts of `drive` in state `d` (nothing unless it is aquatic).
void AddThrusts(const DiffDrive& drive, const mjData* d, SceneView* view);

}  // namespace swarmsense
