#include "scenarios/common/sensor_profiles.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "src/core/input_error.h"

namespace swarmsense {

int SwarmProfiles::Of(int robot, int robots) const {
  double sum = 0;
  for (int k = 1; k < Count(); ++k) {
    sum += profiles[k].fraction;
    if (robot < std::lround(sum * robots)) return k;
  }
  return 0;
}

std::vector<int> SwarmProfiles::Assign(int robots) const {
  std::vector<int> of(robots);
  for (int r = 0; r < robots; ++r) of[r] = Of(r, robots);
  return of;
}

double SwarmProfiles::MaxRange() const {
  double longest = 0;
  for (const SensorProfile& p : profiles) longest = std::max(longest, p.range);
  return longest;
}

int SwarmProfiles::GenomeLength(int network_genes) const {
  return per_profile_genome ? network_genes * Count() : network_genes;
}

std::span<const double> SwarmProfiles::NetworkGenes(std::span<const double> genome,
                                                    int profile) const {
  if (!per_profile_genome) return genome;
  const size_t genes = genome.size() / Count();
  return genome.subspan(profile * genes, genes);
}

std::vector<std::string> SwarmProfiles::GeneRoles(
    const std::vector<std::string>& network_roles) const {
  if (!per_profile_genome) return network_roles;
  std::vector<std::string> roles;
  for (const SensorProfile& p : profiles)
    for (const std::string& role : network_roles) roles.push_back(p.name + ": " + role);
  return roles;
}

// A profile name: letters, digits and '_', not "default".
static void CheckName(ConfigNode& node, const std::string& name) {
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char ch) {
    return std::isalnum(ch) || ch == '_';
  });
  if (!plain || name == "default")
    node.Fail(name,
              "a profile name may hold only letters, digits and '_', and may not be 'default'");
}

SwarmProfiles ReadSwarmProfiles(ConfigNode& sensors, double base_range, double base_opening,
                                double max_range) {
  SwarmProfiles s;
  s.profiles.push_back({"default", 1, base_range, base_opening});
  // the named profiles, in file order
  ConfigNode node = sensors.Child("profiles");
  double sum = 0;
  for (const std::string& name : node.Keys()) {
    CheckName(node, name);
    ConfigNode p = node.Child(name);
    SensorProfile profile{name, 0, base_range, base_opening};
    if (!p.Has("fraction")) node.Fail(name, "needs fraction: its share of every swarm, in (0, 1]");
    profile.fraction = p.Number("fraction", 1, 1e-9, 1);
    profile.range = p.Number("range", base_range, 0, max_range);
    profile.opening = p.Number("opening_deg", base_opening * 180 / M_PI, 1e-3, 360) * M_PI / 180;
    sum += profile.fraction;
    if (sum > 1 + 1e-12)
      node.Fail(name, "the profiles' fractions sum to " + std::to_string(sum) + ", more than 1");
    s.profiles.push_back(profile);
  }
  // one network for all, or one per profile
  s.per_profile_genome =
      sensors.Choice("profile_genomes", "shared", {"shared", "per_profile"}) == "per_profile";
  return s;
}

std::string SwarmProfiles::RangesText() const {
  double lo = INFINITY, hi = 0;
  for (const SensorProfile& p : profiles)
    if (p.range > 0) lo = std::min(lo, p.range), hi = std::max(hi, p.range);
  char text[64];
  if (hi == 0) return "0 m";
  if (lo == hi)
    std::snprintf(text, sizeof(text), "%.3g m", hi);
  else
    std::snprintf(text, sizeof(text), "%.3g-%.3g m", lo, hi);
  return text;
}

}  // namespace swarmsense
