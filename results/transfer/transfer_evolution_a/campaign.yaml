seed: 1
runs: 5
samples: 30
overrides:
  evolution.population: 40
  evolution.generations: 50
  evolution.samples: 3
  trial.steps: 1000
  controller.hidden: 3
setups:
  kinematic:
    config: configs/foraging/dynamic.yaml
    overrides:
      {}
  randomised:
    config: configs/foraging/dynamic.yaml
    overrides:
      evolution.pseudo_realities: 16
  wheeled:
    config: configs/foraging/dynamic.yaml
    overrides:
      fidelity: wheeled
video:
  seconds: 60
  speed: 5
  fps: 30
  size: 640x360
