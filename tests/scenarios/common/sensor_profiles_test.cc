// Heterogeneous swarms: which robots a profile takes, the genome split per profile, and the
// config's errors.
#include "scenarios/common/sensor_profiles.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "src/core/input_error.h"

namespace swarmsense {
namespace {

using ::testing::HasSubstr;

SwarmProfiles Read(const std::string& yaml) {
  ConfigNode root(YAML::Load(yaml), "p.yaml");
  ConfigNode sensors = root.Child("sensors");
  SwarmProfiles profiles = ReadSwarmProfiles(sensors, 0.8, M_PI / 2, 100);
  root.Finish();
  return profiles;
}

std::string Error(const std::string& yaml) {
  try {
    Read(yaml);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(SensorProfiles, NoProfilesIsOneDefaultProfileWithTheConfigsSensor) {
  const SwarmProfiles p = Read("sensors: {}");
  ASSERT_EQ(p.Count(), 1);
  EXPECT_FALSE(p.Heterogeneous());
  EXPECT_EQ(p.profiles[0].name, "default");
  EXPECT_EQ(p.profiles[0].range, 0.8);
  EXPECT_EQ(p.Assign(5), (std::vector<int>{0, 0, 0, 0, 0}));
  EXPECT_EQ(p.GenomeLength(242), 242);
}

TEST(SensorProfiles, ProfilesTakeTheLowestIndicesInFileOrderRoundedToTheNearestRobot) {
  // long: 0.25 of 5 = 1.25 -> 1 robot, of 10 = 2.5 -> 3 (half rounds up), of 20 = 5;
  // blind: 0.1 more, so up to round(0.35 n): 5 -> 2 (robot 1), 10 -> 4 (robot 3), 20 -> 7
  const SwarmProfiles p = Read(
      "sensors:\n  profiles:\n    long: {fraction: 0.25, range: 3}\n    blind: {fraction: 0.1, "
      "range: 0}\n");
  ASSERT_EQ(p.Count(), 3);
  EXPECT_EQ(p.profiles[1].name, "long");
  EXPECT_EQ(p.profiles[1].range, 3.0);
  EXPECT_DOUBLE_EQ(p.profiles[1].opening, M_PI / 2);  // the default's opening when not given
  EXPECT_EQ(p.profiles[2].range, 0.0);
  EXPECT_EQ(p.Assign(5), (std::vector<int>{1, 2, 0, 0, 0}));
  EXPECT_EQ(p.Assign(10), (std::vector<int>{1, 1, 1, 2, 0, 0, 0, 0, 0, 0}));
  const std::vector<int> twenty = p.Assign(20);
  EXPECT_EQ(std::count(twenty.begin(), twenty.end(), 1), 5);
  EXPECT_EQ(std::count(twenty.begin(), twenty.end(), 2), 2);
  EXPECT_EQ(twenty[4], 1);
  EXPECT_EQ(twenty[6], 2);
  EXPECT_EQ(twenty[7], 0);
  EXPECT_EQ(p.MaxRange(), 3.0);
}

TEST(SensorProfiles, PerProfileGenomesAreOneNetworkPerProfileInProfileOrder) {
  const SwarmProfiles p = Read(
      "sensors:\n  profiles:\n    long: {fraction: 0.5, range: 3, opening_deg: 45}\n  "
      "profile_genomes: per_profile\n");
  EXPECT_DOUBLE_EQ(p.profiles[1].opening, M_PI / 4);
  EXPECT_EQ(p.GenomeLength(3), 6);
  const std::vector<double> genome = {1, 2, 3, 4, 5, 6};
  const std::span<const double> own = p.NetworkGenes(genome, 0), longer = p.NetworkGenes(genome, 1);
  EXPECT_EQ(std::vector<double>(own.begin(), own.end()), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(std::vector<double>(longer.begin(), longer.end()), (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(p.GeneRoles({"w", "b"}),
            (std::vector<std::string>{"default: w", "default: b", "long: w", "long: b"}));
}

TEST(SensorProfiles, BadProfilesAreInputErrorsNamingTheKey) {
  EXPECT_THAT(Error("sensors:\n  profiles:\n    long: {range: 3}\n"),
              HasSubstr("p.yaml:3: sensors.profiles.long: needs fraction"));
  EXPECT_THAT(Error("sensors:\n  profiles:\n    a: {fraction: 0.6}\n    b: {fraction: 0.5}\n"),
              HasSubstr("sensors.profiles.b: the profiles' fractions sum to 1.1"));
  EXPECT_THAT(Error("sensors:\n  profiles:\n    default: {fraction: 0.5}\n"),
              HasSubstr("may not be 'default'"));
  EXPECT_THAT(Error("sensors:\n  profiles:\n    long: {fraction: 0.5, rnage: 3}\n"),
              HasSubstr("unknown key 'sensors.profiles.long.rnage'"));
  EXPECT_THAT(Error("sensors:\n  profiles:\n    long: {fraction: 0.5, range: 300}\n"),
              HasSubstr("sensors.profiles.long.range"));
  EXPECT_THAT(Error("sensors:\n  profile_genomes: each\n"),
              HasSubstr("allowed: shared, per_profile"));
}

}  // namespace
}  // namespace swarmsense
