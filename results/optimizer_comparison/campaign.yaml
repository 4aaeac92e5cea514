seed: 1
runs: 10
samples: 20
overrides:
  evolution.population: 20
  evolution.generations: 20
  evolution.samples: 3
  trial.steps: 1000
setups:
  ga:
    config: configs/foraging/dynamic.yaml
    overrides:
      {}
  cmaes:
    config: configs/foraging/dynamic.yaml
    overrides:
      evolution.algorithm: cmaes
  sep_cmaes:
    config: configs/foraging/dynamic.yaml
    overrides:
      evolution.algorithm: sep_cmaes
  openai_es:
    config: configs/foraging/dynamic.yaml
    overrides:
      evolution.algorithm: openai_es
  map_elites:
    config: configs/foraging/dynamic.yaml
    overrides:
      evolution.algorithm: map_elites
  novelty:
    config: configs/foraging/dynamic.yaml
    overrides:
      evolution.algorithm: novelty
video:
  seconds: 30
  speed: 10
  fps: 30
  size: 640x360
