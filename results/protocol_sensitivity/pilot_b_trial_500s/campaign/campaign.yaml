seed: 1
runs: 4
samples: 50
overrides:
  evolution.population: 40
  evolution.generations: 40
  evolution.samples: 9
  trial.steps: 5000
setups:
  collective:
    config: configs/predator_prey/collective.yaml
    overrides:
      {}
  onboard:
    config: configs/predator_prey/onboard.yaml
    overrides:
      {}
video:
  seconds: 100
  speed: 10
  fps: 30
  size: 640x360
