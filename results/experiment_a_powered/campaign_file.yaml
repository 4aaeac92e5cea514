# Experiment A, powered for this 2-core machine (issue 14; design and arithmetic in
# docs/campaigns.md, power table from report/power_analysis.py): the thesis' three compared
# setups (dynamic sensors with 3 hidden neurons, fixed and genome-encoded with 6), 21 runs
# each (the simulated Mann-Whitney n for 80 % power at the run level from the thesis' means
# and sds) of 40 genomes x 3 samples x 3,000 steps (300 s, the thesis' length) x 150
# generations; each run's best genome post-evaluated on 100 samples of 300 s.
# Expected: 3.42e9 control steps, about 2.0 h on 2 cores at the planning rate (1.8 h from the
# measured 195 s per run on one thread; 1.7 h at bench's rate).
# Run (re-running the same command resumes it):
#   build/release/swarmsense campaign configs/campaigns/experiment_a_powered.yaml --threads 2 --out results/experiment_a_powered
seed: 1
runs: 21
samples: 100
overrides:
  evolution.population: 40
  evolution.generations: 150
  evolution.samples: 3
  trial.steps: 3000
setups:
  dynamic_h3:
    config: configs/foraging/dynamic.yaml
    overrides: {controller.hidden: 3}
  fixed_h6:
    config: configs/foraging/fixed.yaml
    overrides: {controller.hidden: 6}
  genome_h6:
    config: configs/foraging/genome.yaml
    overrides: {controller.hidden: 6}
video: {seconds: 60, speed: 5, size: 640x360, fps: 30}
