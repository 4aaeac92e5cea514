// A campaign: every evolutionary run of an experiment, read strictly from one YAML file.
//
//   seed: 1                  # run k (1..runs) of every setup evolves with seed + k - 1
//   runs: 30                 # evolutionary runs per setup
//   samples: 100             # post-evaluation samples per condition of each run's best genome
//   overrides:               # config keys set on every setup (scale), e.g.
//     evolution.generations: 100
//   setups:                  # one folder per setup, in this order
//     dynamic_h3:            # the setup's name: letters, digits, '_' and '-'
//       config: configs/foraging/dynamic.yaml   # relative to the swarmsense source folder
//       overrides: {controller.hidden: 3}       # on top of the campaign's overrides
//   video: {seconds: 30, speed: 10, size: 640x360, fps: 30}   # each setup's best run
//   slurm: {partition: batch, time: "1-00:00:00", cpus_per_task: 16}   # campaign --slurm
//                            # (src/run/slurm_options.h; not part of the effective campaign)
//
// `seed` and `threads` cannot be overridden (the campaign sets them). Every setup's config is
// loaded with its overrides before any work, so a wrong key anywhere stops the campaign first.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "src/run/experiment_config.h"
#include "src/run/slurm_options.h"

namespace swarmsense {

struct CampaignSetup {
  std::string name;           // folder name under the campaign folder
  std::string config_given;   // experiment config as the campaign file names it
  std::string config;         // the same, resolved (absolute)
  ConfigOverrides overrides;  // campaign-wide overrides, then the setup's own
};

struct CampaignVideo {
  double seconds = 30;        // simulated seconds shown (0 = the whole trial)
  double speed = 10;          // simulated seconds per video second
  int width = 0, height = 0;  // pixels, even; 0 x 0 = auto: 480 px tall, as wide as the scene
  int fps = 30;               // video frames per second
};

struct Campaign {
  std::string source;  // the campaign file
  uint64_t seed = 1;   // seed of run 1; run k uses seed + k - 1
  int runs = 1;        // evolutionary runs per setup
  int samples = 100;   // post-evaluation samples per condition
  std::vector<CampaignSetup> setups;
  CampaignVideo video;
  SlurmOptions slurm;    // how `campaign --slurm` submits it
  YAML::Node effective;  // every key with defaults filled in, `slurm:` aside
                         // (campaign.yaml)
};

// Master seed of run `run` (1-based) of every setup.
uint64_t CampaignRunSeed(const Campaign& campaign, int run);

// Reads and checks a campaign file. Throws InputError naming file, line, key and what is
// allowed for any bad key or value (setup configs are checked by the caller, see campaign.h).
Campaign LoadCampaign(const std::string& path);

}  // namespace swarmsense
