# Issue 28, protocol-sensitivity pilot (design: docs/campaigns.md, "Protocol sensitivity"):
# experiment B evolved on the thesis' 500 s trials (5,000 steps) instead of the powered
# campaign's 100 s, everything else at the powered campaign's scale (40 genomes x 9 samples x
# 40 generations), collective and onboard only (ideal is settled). Runs 1-4 share their seeds
# with experiment_b_powered's runs 1-4. Each run's best genome post-evaluated on 50 samples
# per combination of 500 s.
# Expected: 8 runs x 7.2e7 control steps = 5.8e8, about 3 h on 2 cores.
#   build/release/swarmsense campaign configs/campaigns/pilot_b_trial_500s.yaml --threads 2 --out results/protocol_sensitivity/pilot_b_trial_500s
seed: 1
runs: 4
samples: 50
overrides:
  evolution.population: 40
  evolution.generations: 40
  evolution.samples: 9
  trial.steps: 5000
setups:
  collective:
    config: configs/predator_prey/collective.yaml
  onboard:
    config: configs/predator_prey/onboard.yaml
video: {seconds: 100, speed: 10, fps: 30, size: 640x360}
