# The CI campaign (seconds on 2 cores): experiment A, dynamic vs fixed sensors, 2 runs each of
# 3 generations of 10 genomes x 2 samples x 200 steps (20 s); each run's best genome
# post-evaluated on 5 samples; a 10 s clip of each setup's best run.
seed: 1
runs: 2
samples: 5
overrides:
  evolution.population: 10
  evolution.generations: 3
  evolution.samples: 2
  trial.steps: 200
setups:
  dynamic:
    config: configs/foraging/dynamic.yaml
  fixed:
    config: configs/foraging/fixed.yaml
video: {seconds: 10, speed: 10, size: 320x240, fps: 10}
