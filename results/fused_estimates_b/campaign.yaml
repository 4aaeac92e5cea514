seed: 1
runs: 4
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
  fused_velocity:
    config: configs/predator_prey/collective.yaml
    overrides:
      communication.fusion: kalman
      communication.kalman.velocity: true
  fused_position:
    config: configs/predator_prey/collective.yaml
    overrides:
      communication.fusion: kalman
      communication.kalman.velocity: false
video:
  seconds: 100
  speed: 10
  fps: 30
  size: 640x360
