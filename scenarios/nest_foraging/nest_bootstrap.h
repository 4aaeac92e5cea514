// Experiment C's bootstrap term (thesis eq. 4.5), per robot and control step.
//
// As written, B = (S - D) / S * weight with S = 120 m (the side of the square where clusters
// appear) and D the distance to the closest cluster (weight 1e-6, not carrying) or to the nest
// (1e-5, carrying). On the unbounded plane D can exceed S, and B then turns negative without
// bound: a robot driving straight away scores less than one standing still (a straight-driving
// swarm ended a trial at -0.06, below the fitness of a swarm that never moves). swarmsense
// clamps B at 0 beyond S: the term is the thesis' wherever D <= S, it only stops punishing
// distance beyond S, and a fitness is never negative. `fitness.literal_bootstrap: true`
// restores the term as written.
#pragma once

#include <algorithm>

namespace swarmsense {

// weight * (s - distance) / s, clamped at 0 for distance > s unless `literal` (m, m, -, -).
inline double BootstrapTerm(double distance, double s, double weight, bool literal) {
  const double term = (s - distance) / s * weight;
  return literal ? term : std::max(0.0, term);
}

}  // namespace swarmsense
