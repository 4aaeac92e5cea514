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
    overrides:
      {}
  onboard:
    config: configs/nest_foraging/onboard.yaml
    overrides:
      {}
video:
  seconds: 120
  speed: 20
  fps: 30
  size: 640x360
