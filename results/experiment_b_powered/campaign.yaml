seed: 1
runs: 9
samples: 50
overrides:
  evolution.population: 40
  evolution.generations: 40
  evolution.samples: 9
  trial.steps: 1000
setups:
  collective:
    config: configs/predator_prey/collective.yaml
    overrides:
      {}
  onboard:
    config: configs/predator_prey/onboard.yaml
    overrides:
      {}
  ideal:
    config: configs/predator_prey/ideal.yaml
    overrides:
      {}
video:
  seconds: 100
  speed: 10
  fps: 30
  size: 640x360
