// Where a robot's network outputs come from in a control step (Scenario::Act): its own
// network, or a controller outside the episode.
#pragma once

#include <span>

#include "src/control/ctrnn.h"

namespace swarmsense {

// Robot `robot`'s outputs this step: its row of `external` (robot-major,
// network.layout().outputs per robot) when an outside controller gave them, else its network's
// for `inputs` (stepping the network).
inline std::span<const double> RobotOutputs(Ctrnn& network, std::span<const double> inputs,
                                            std::span<const double> external, int robot) {
  if (external.empty()) return network.Step(inputs);
  const size_t count = network.layout().outputs;
  return external.subspan(robot * count, count);
}

}  // namespace swarmsense
