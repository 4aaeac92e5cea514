# Optimizers compared as a campaign (issue 16; README "Optimizers"): experiment A's dynamic
# sensors with each algorithm at the same population, so the same evaluations per generation
# (20 genomes x 3 samples x 1,000 steps, 20 generations: 1,200 trials per run); each run's best
# genome post-evaluated on 20 samples. scripts/optimizer-benchmark.sh draws the curves against
# the evaluations used; this campaign gives the report's per-setup tables and videos.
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
  cmaes:
    config: configs/foraging/dynamic.yaml
    overrides: {evolution.algorithm: cmaes}
  sep_cmaes:
    config: configs/foraging/dynamic.yaml
    overrides: {evolution.algorithm: sep_cmaes}
  openai_es:
    config: configs/foraging/dynamic.yaml
    overrides: {evolution.algorithm: openai_es}
  map_elites:
    config: configs/foraging/dynamic.yaml
    overrides: {evolution.algorithm: map_elites}
  novelty:
    config: configs/foraging/dynamic.yaml
    overrides: {evolution.algorithm: novelty}
video: {seconds: 30, speed: 10, size: 640x360, fps: 30}
