# Experiment C at the thesis' scale (thesis ch. 4.3, for a cluster): collective, onboard and
# ideal sensors, 30 runs each of 100 genomes x 30 samples x 5,000 steps x 500 generations;
# each run's best genome post-evaluated on 100 samples.
seed: 1
runs: 30
samples: 100
setups:
  collective:
    config: configs/nest_foraging/collective.yaml
  onboard:
    config: configs/nest_foraging/onboard.yaml
  ideal:
    config: configs/nest_foraging/ideal.yaml
video: {seconds: 120, speed: 20, size: 1280x720, fps: 30}
