// Behaviour descriptors (MAP-Elites, novelty search): a few numbers that say what a genome's
// trials did, e.g. experiment A's mean sensor range and mean opening, each on a known axis.
#pragma once

#include <string>
#include <vector>

namespace swarmsense {

// One descriptor dimension: its name and the interval every trial's value lies in.
struct DescriptorAxis {
  std::string name;
  double lo = 0, hi = 1;
};

// One genome's descriptor (the mean of its trials'), one value per axis.
using Descriptor = std::vector<double>;

}  // namespace swarmsense
