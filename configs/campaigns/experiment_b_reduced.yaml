# Experiment B at a reduced scale for a 2-core machine (about an hour, estimated from the
# reduced experiment A's measured time and `swarmsense bench`): collective, onboard and ideal
# sensors, 3 runs each of 50 genomes x 9 samples (one per (robots, preys) combination) x
# 1,000 steps (100 s) x 35 generations; each run's best genome post-evaluated on 100 samples
# per combination (900) of 100 s.
seed: 1
runs: 3
samples: 100
overrides:
  evolution.population: 50
  evolution.generations: 35
  trial.steps: 1000
setups:
  collective:
    config: configs/predator_prey/collective.yaml
  onboard:
    config: configs/predator_prey/onboard.yaml
  ideal:
    config: configs/predator_prey/ideal.yaml
video: {seconds: 100, speed: 10, size: 640x360, fps: 30}
