// Reading campaign files (src/run/campaign_config.h): seeds per run, the order of overrides,
// and errors that name the file, line, key and what is allowed.
#include "src/run/campaign_config.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenarios/registry.h"
#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/run/campaign.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::SourcePath;
using testing::TempDir;

// Writes `text` as a campaign file in `tmp` and returns its path.
std::string CampaignFile(const TempDir& tmp, const std::string& text) {
  const std::string path = tmp.path("campaign.yaml");
  WriteFileAtomically(path, text);
  return path;
}

// The message of the InputError LoadCampaign throws for `text`.
std::string LoadError(const TempDir& tmp, const std::string& text) {
  try {
    LoadCampaign(CampaignFile(tmp, text));
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(CampaignConfig, SetupsInFileOrderWithCampaignOverridesFirst) {
  TempDir tmp;
  const Campaign c = LoadCampaign(CampaignFile(tmp,
                                               "seed: 7\n"
                                               "runs: 3\n"
                                               "samples: 20\n"
                                               "overrides: {evolution.generations: 4}\n"
                                               "setups:\n"
                                               "  z_first:\n"
                                               "    config: configs/foraging/fixed.yaml\n"
                                               "    overrides: {controller.hidden: 5}\n"
                                               "  a_second:\n"
                                               "    config: configs/foraging/dynamic.yaml\n"));
  EXPECT_EQ(c.runs, 3);
  EXPECT_EQ(c.samples, 20);
  ASSERT_EQ(c.setups.size(), 2u);
  EXPECT_EQ(c.setups[0].name, "z_first");
  EXPECT_EQ(c.setups[0].config, SourcePath("configs/foraging/fixed.yaml"));
  const ConfigOverrides first = {{"evolution.generations", "4"}, {"controller.hidden", "5"}};
  EXPECT_EQ(c.setups[0].overrides, first);
  EXPECT_EQ(c.setups[1].name, "a_second");
  const ConfigOverrides second = {{"evolution.generations", "4"}};
  EXPECT_EQ(c.setups[1].overrides, second);
  // run k evolves with seed + k - 1
  EXPECT_EQ(CampaignRunSeed(c, 1), 7u);
  EXPECT_EQ(CampaignRunSeed(c, 3), 9u);
  // defaults of the video: size auto (0 x 0: 480 px tall, as wide as the scene)
  EXPECT_EQ(c.video.width, 0);
  EXPECT_EQ(c.video.height, 0);
}

TEST(CampaignConfig, UnknownKeyNamesFileLineKeyAndAllowedKeys) {
  TempDir tmp;
  const std::string file = tmp.path("campaign.yaml");
  EXPECT_EQ(LoadError(tmp, "runs: 2\nsetups:\n  a:\n    config: x.yaml\n    overides: {}\n"),
            file +
                ":5: unknown key 'setups.a.overides' (did you mean 'overrides'?); allowed "
                "here: config, faults, overrides");
  EXPECT_EQ(LoadError(tmp, "run: 2\nsetups:\n  a: {config: x.yaml}\n"),
            file +
                ":1: unknown key 'run' (did you mean 'runs'?); allowed here: overrides, runs, "
                "samples, seed, setups, slurm, video");
}

TEST(CampaignConfig, BadValuesAreInputErrors) {
  TempDir tmp;
  const std::string file = tmp.path("campaign.yaml");
  EXPECT_EQ(LoadError(tmp, "runs: 0\nsetups:\n  a: {config: x.yaml}\n"),
            file + ":1: runs: must be an integer in [1, 100000], got 0");
  EXPECT_EQ(LoadError(tmp, "overrides: {seed: 3}\nsetups:\n  a: {config: x.yaml}\n"),
            file +
                ":1: overrides.seed: is set by the campaign (seed: and --threads), not by "
                "overrides");
  EXPECT_EQ(LoadError(tmp, "setups:\n  a: {overrides: {}}\n"),
            file + ": setups.a.config: is required (a config file)");
  EXPECT_EQ(LoadError(tmp, "runs: 2\n"),
            file + ": setups: is required: a map of setup name -> {config, overrides}");
  EXPECT_NE(LoadError(tmp, "setups:\n  a/b: {config: x.yaml}\n").find("names a folder"),
            std::string::npos);
}

TEST(CampaignConfig, EveryShippedCampaignAndItsSetupsLoad) {
  // configs/campaigns/*.yaml: the campaign, and every setup's config with its overrides
  CampaignServices services;
  services.load = [](const std::string& config, const ConfigOverrides& overrides) {
    return LoadExperiment(config, overrides, ScenarioNames(), MakeScenario);
  };
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SourcePath("configs/campaigns"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Campaign c = LoadCampaign(entry.path().string());
    // one setup is a campaign too: the confirmatory ideal campaigns (issue 28) pair their runs
    // with another campaign's by seed
    EXPECT_GE(c.setups.size(), 1u);
    EXPECT_GE(c.runs, 1);
    EXPECT_NO_THROW(CheckCampaign(c, services));
    ++files;
  }
  EXPECT_GE(files, 7);
}

}  // namespace
}  // namespace swarmsense
