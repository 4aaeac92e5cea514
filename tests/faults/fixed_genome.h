// The genome the faults tests run (no_fault_baseline_test.cc, scenario_faults_test.cc).
#pragma once

#include "src/core/rng.h"
#include "src/evolution/genome.h"

namespace swarmsense::testing {

// Gene i = 2 N(0, 1) from Rng(5) (src/core/rng.h, the same on every machine).
inline Genome FixedGenome(int length) {
  Genome g(length);
  Rng rng(5);
  for (int i = 0; i < length; ++i) g[i] = 2 * rng.Normal();
  return g;
}

}  // namespace swarmsense::testing
