seed: 1
runs: 10
samples: 100
overrides:
  evolution.population: 40
  evolution.generations: 150
  evolution.samples: 3
  trial.steps: 3000
  controller.hidden: 3
setups:
  dynamic_h3:
    config: configs/foraging/dynamic.yaml
    overrides:
      {}
  dynamic_walls_h3:
    config: configs/foraging/dynamic.yaml
    overrides:
      sensors.wall.dynamic: true
  scanner_h3:
    config: configs/foraging/fixed.yaml
    overrides:
      sensors.prey.count: 0
      sensors.scanner.rays: 16
      sensors.scanner.bins: 4
video:
  seconds: 60
  speed: 5
  fps: 30
  size: 640x360
