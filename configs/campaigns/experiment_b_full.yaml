# Experiment B at the thesis' scale (thesis ch. 4.2, for a cluster): collective, onboard and
# ideal sensors, 20 runs each of 100 genomes x 9 samples (one per (robots, preys) combination)
# x 5,000 steps x 500 generations; each run's best genome post-evaluated on 100 samples per
# combination (900).
seed: 1
runs: 20
samples: 100
setups:
  collective:
    config: configs/predator_prey/collective.yaml
  onboard:
    config: configs/predator_prey/onboard.yaml
  ideal:
    config: configs/predator_prey/ideal.yaml
video: {seconds: 60, speed: 10, size: 1280x720, fps: 30}
