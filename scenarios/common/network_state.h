// Filling a TrialState's per-robot network rows from a robot's controller.
#pragma once

#include <span>

#include "src/control/ctrnn.h"
#include "src/eval/trial_state.h"

namespace swarmsense {

// Appends one robot's inputs, then its network's last outputs and hidden states, to `state`.
inline void AddNetworkState(std::span<const double> inputs, const Ctrnn& network,
                            TrialState* state) {
  state->inputs.insert(state->inputs.end(), inputs.begin(), inputs.end());
  state->outputs.insert(state->outputs.end(), network.outputs().begin(), network.outputs().end());
  state->hidden.insert(state->hidden.end(), network.hidden_states().begin(),
                       network.hidden_states().end());
}

}  // namespace swarmsense
