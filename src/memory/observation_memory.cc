#include "src/memory/observation_memory.h"

#include <algorithm>

namespace swarmsense {

void ObservationMemory::Remember(const Observation& observation) {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), observation.object,
                             [](const Observation& e, int object) { return e.object < object; });
  if (it == entries_.end() || it->object != observation.object) {
    entries_.insert(it, observation);
    return;
  }
  // an entry is replaced only by a newer observation
  if (observation.time > it->time) *it = observation;
}

void ObservationMemory::Merge(std::span<const Observation> received) {
  for (const Observation& observation : received) Remember(observation);
}

void ObservationMemory::Expire(double now, double seconds_per_unit) {
  std::erase_if(entries_,
                [&](const Observation& e) { return now >= e.time + e.units * seconds_per_unit; });
}

}  // namespace swarmsense
