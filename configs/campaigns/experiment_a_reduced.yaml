# Experiment A at a reduced scale for a 2-core machine: about 45 minutes on 2 idle cores (one
# run measured at 360 CPU seconds; README, Campaigns): the thesis' three compared setups
# (dynamic sensors with 3 hidden neurons, fixed and genome-encoded with 6), 5 runs each of
# 50 genomes x 4 samples x 1,500 steps (150 s) x 80 generations; each run's best genome
# post-evaluated on 100 samples of 150 s.
seed: 1
runs: 5
samples: 100
overrides:
  evolution.population: 50
  evolution.generations: 80
  evolution.samples: 4
  trial.steps: 1500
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
