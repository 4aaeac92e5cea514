# Issue 28, protocol-sensitivity pilot (design: docs/campaigns.md, "Protocol sensitivity"):
# experiment C with the thesis' 30 samples per genome instead of the powered campaign's 5,
# everything else at the powered campaign's scale (40 genomes x 50 generations x 500 s),
# collective and onboard only (ideal is settled). Runs 1-3 share their seeds with
# experiment_c_powered's runs 1-3. Each run's best genome post-evaluated on 100 samples.
# Expected: 6 runs x 3.0e8 control steps = 1.8e9, about 5 h on 2 cores.
#   build/release/swarmsense campaign configs/campaigns/pilot_c_samples_30.yaml --threads 2 --out results/protocol_sensitivity/pilot_c_samples_30
seed: 1
runs: 3
samples: 100
overrides:
  evolution.population: 40
  evolution.generations: 50
  evolution.samples: 30
  trial.steps: 5000
setups:
  collective:
    config: configs/nest_foraging/collective.yaml
  onboard:
    config: configs/nest_foraging/onboard.yaml
video: {seconds: 120, speed: 20, size: 640x360, fps: 30}
