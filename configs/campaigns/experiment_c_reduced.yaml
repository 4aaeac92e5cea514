# Experiment C at a reduced scale for a 2-core machine (about an hour, estimated from the
# reduced experiment A's measured time and `swarmsense bench`): collective, onboard and ideal
# sensors, 3 runs each of 50 genomes x 5 samples x 2,000 steps (200 s) x 15 generations; each
# run's best genome post-evaluated on 100 samples of 200 s.
seed: 1
runs: 3
samples: 100
overrides:
  evolution.population: 50
  evolution.generations: 15
  evolution.samples: 5
  trial.steps: 2000
setups:
  collective:
    config: configs/nest_foraging/collective.yaml
  onboard:
    config: configs/nest_foraging/onboard.yaml
  ideal:
    config: configs/nest_foraging/ideal.yaml
video: {seconds: 120, speed: 20, size: 640x360, fps: 30}
