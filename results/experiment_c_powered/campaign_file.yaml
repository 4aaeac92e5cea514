# Experiment C, powered for this 2-core machine (issue 14; design and arithmetic in
# docs/campaigns.md, power table from report/power_analysis.py): collective, onboard and ideal
# sensors, 5 runs each (the Mann-Whitney n for 80 % power for collective > onboard, ARE 3/pi;
# 4 is the least n at which a two-sided Mann-Whitney U test can reach p < 0.05) of 40 genomes
# x 5 samples x 5,000 steps (500 s, the thesis' length) x 50 generations; each run's best
# genome post-evaluated on 100 samples of 500 s.
# Expected: 7.58e8 control steps, about 2.05 h on 2 cores (1.7 h at bench's rate).
# Run (re-running the same command resumes it):
#   build/release/swarmsense campaign configs/campaigns/experiment_c_powered.yaml --threads 2 --out results/experiment_c_powered
seed: 1
runs: 5
samples: 100
overrides:
  evolution.population: 40
  evolution.generations: 50
  evolution.samples: 5
  trial.steps: 5000
setups:
  collective:
    config: configs/nest_foraging/collective.yaml
  onboard:
    config: configs/nest_foraging/onboard.yaml
  ideal:
    config: configs/nest_foraging/ideal.yaml
video: {seconds: 120, speed: 20, size: 640x360, fps: 30}
