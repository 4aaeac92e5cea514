// Heterogeneous swarms (thesis ch. 5: "some robots could be equipped with better, long-range
// sensors than the rest of the swarm"): named robot profiles, each giving a share of every
// swarm its own range and opening of the task's target sensor (predator-prey: the eyes or the
// ideal prey sensors; nest foraging: the onboard resource sensors), and whether each profile
// evolves a network of its own or all share one.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "src/config/config_node.h"
#include "src/control/ctrnn.h"

namespace swarmsense {

// One profile: its name, its share of the swarm and its target sensor.
struct SensorProfile {
  std::string name;
  double fraction = 1;  // of every swarm's robots
  double range = 0;     // m; 0: no such sensor (its readings stay 0)
  double opening = 0;   // rad
};

// The profiles of a swarm. Profile 0 ("default") is the config's own sensor; profile k >= 1
// takes the robots from round(F_{k-1} n) to round(F_k n) - 1 of a swarm of n, where F_k is the
// sum of the first k profiles' fractions, so the lowest indices go to the first profile listed
// and every robot no profile claims is a default one.
struct SwarmProfiles {
  std::vector<SensorProfile> profiles;
  bool per_profile_genome = false;  // true: one network's genes per profile, in profile order

  int Count() const { return static_cast<int>(profiles.size()); }
  bool Heterogeneous() const { return profiles.size() > 1; }
  // The profile of robot `robot` in a swarm of `robots`.
  int Of(int robot, int robots) const;
  // The profile of every robot of a swarm of `robots`.
  std::vector<int> Assign(int robots) const;
  // The longest range of any profile (m).
  double MaxRange() const;
  // The profiles' ranges for a legend: "0.8 m", or "0.4-1.6 m" when they differ (0 m skipped).
  std::string RangesText() const;
  // Genes of the whole genome for a network of `network_genes`, and robot profile k's share.
  int GenomeLength(int network_genes) const;
  std::span<const double> NetworkGenes(std::span<const double> genome, int profile) const;
  // Gene roles: the network's, once, or once per profile prefixed "<profile>: ".
  std::vector<std::string> GeneRoles(const std::vector<std::string>& network_roles) const;
};

// Reads `profiles:` (a map of name -> {fraction, range, opening_deg}) and `profile_genomes:`
// (shared or per_profile) from a config's sensors map. The default profile has `base_range`
// and `base_opening`; a profile's range may be 0 (no sensor) up to `max_range`. Throws
// InputError naming the key for a bad name, a fraction outside (0, 1], or fractions that sum
// above 1.
SwarmProfiles ReadSwarmProfiles(ConfigNode& sensors, double base_range, double base_opening,
                                double max_range);

}  // namespace swarmsense
