seed: 1
runs: 6
samples: 100
overrides:
  evolution.population: 40
  evolution.generations: 150
  evolution.samples: 3
  trial.steps: 3000
  jbot_compat.output_accumulation: true
setups:
  dynamic_h3:
    config: configs/foraging/dynamic.yaml
    overrides:
      controller.hidden: 3
  fixed_h6:
    config: configs/foraging/fixed.yaml
    overrides:
      controller.hidden: 6
  genome_h6:
    config: configs/foraging/genome.yaml
    overrides:
      controller.hidden: 6
video:
  seconds: 60
  speed: 5
  fps: 30
  size: 640x360
