# Heterogeneous swarms in experiment C (issue 18, thesis ch. 5): 2 of the 10 robots have 20 m
# onboard resource sensors (the communication range), the other 8 the thesis' 5 m; one shared
# genome. Collective (memories shared within 20 m) against onboard sensing, at the thesis' 500 s
# trials with 40 genomes x 5 samples like configs/campaigns/experiment_c_powered.yaml, but 30
# generations (not 50) and 5 runs per setup so that it fits in about an hour here (about 5
# minutes a run on 2 cores); each run's best genome post-evaluated on 100 samples of 500 s.
# Run (re-running the same command resumes it):
#   build/release/swarmsense campaign configs/campaigns/heterogeneous_c.yaml --threads 2 --out runs/campaigns/heterogeneous_c
seed: 1
runs: 5
samples: 100
overrides:
  evolution.population: 40
  evolution.generations: 30
  evolution.samples: 5
  trial.steps: 5000
  sensors.profiles.long_range.fraction: 0.2
  sensors.profiles.long_range.range: 20
setups:
  collective:
    config: configs/nest_foraging/collective.yaml
  onboard:
    config: configs/nest_foraging/onboard.yaml
video: {seconds: 120, speed: 20, size: 640x360, fps: 30}
