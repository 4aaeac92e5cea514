// Trial results made by hand for the tests of transfer and robustness rows.
#pragma once

#include <vector>

#include "src/eval/scenario.h"

namespace swarmsense::testing {

// One sound trial per value, with that fitness and nothing else set.
inline std::vector<TrialResult> FitnessTrials(const std::vector<double>& fitness) {
  std::vector<TrialResult> trials;
  for (double f : fitness) {
    TrialResult t;
    t.fitness = f;
    trials.push_back(t);
  }
  return trials;
}

}  // namespace swarmsense::testing
