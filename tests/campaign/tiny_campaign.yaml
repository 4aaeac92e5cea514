# The tiny campaign the shell tests start from (1 setup x 1 run x 2 generations, seconds);
# tests edit copies of it with sed.
seed: 1
runs: 1
samples: 2
overrides:
  evolution.population: 6
  evolution.elites: 1
  evolution.generations: 2
  evolution.samples: 1
  trial.steps: 20
setups:
  dynamic:
    config: configs/foraging/dynamic.yaml
video: {seconds: 1, speed: 10, size: 64x48, fps: 5}
