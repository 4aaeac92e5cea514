// A robot's memory of timestamped observations of task objects (e.g. resource clusters),
// shared by merging: the newer observation of an object wins.
//
// An entry (object id, time observed, units seen, global position) expires `units *
// seconds_per_unit` after it was observed: at time t it is kept while t < time + units * spu.
// Entries are kept sorted by object id, so merging and reading do not depend on the order in
// which observations arrived.
#pragma once

#include <span>
#include <vector>

#include "src/core/pose2.h"

namespace swarmsense {

struct Observation {
  int object = -1;               // which object (simulator identity; data association)
  double time = 0;               // s, when it was observed
  int units = 0;                 // what was left of it then
  Vec2 position = Vec2::Zero();  // m, world frame (robots know their global pose)
};

class ObservationMemory {
 public:
  // Forgets everything.
  void Clear() { entries_.clear(); }
  // Stores `observation` unless the memory holds a newer (or equally new) one of that object.
  void Remember(const Observation& observation);
  // Merges another robot's entries, each by the same rule.
  void Merge(std::span<const Observation> received);
  // Drops the entries that have expired at time `now`.
  void Expire(double now, double seconds_per_unit);

  std::span<const Observation> entries() const { return entries_; }

 private:
  std::vector<Observation> entries_;  // sorted by object
};

}  // namespace swarmsense
