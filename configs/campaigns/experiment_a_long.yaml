# Issue 28, step 5: a direct test of the scale explanation of experiment A's range gap
# (design: docs/campaigns.md, "Experiment A at 1,000 generations"). The dynamic and
# genome-encoded setups at the powered campaign's genomes and samples (40 x 3 samples of 300
# s), but the thesis' 1,000 generations, 5 runs each (seeds 1-5, as experiment_a_powered's runs
# 1-5, whose first 150 generations they repeat bit for bit). Per generation the range gap of
# the dynamic runs' best genomes and the genome-encoded range and opening are read afterwards
# from each run's genomes/ (report/range_gap_runs.py).
# Expected: 10 runs x 3.6e8 control steps = 3.6e9, about 2.1 h on 2 cores.
#   build/release/swarmsense campaign configs/campaigns/experiment_a_long.yaml --threads 2 --out results/experiment_a_long
seed: 1
runs: 5
samples: 100
overrides:
  evolution.population: 40
  evolution.generations: 1000
  evolution.samples: 3
  trial.steps: 3000
setups:
  dynamic_h3:
    config: configs/foraging/dynamic.yaml
    overrides:
      controller.hidden: 3
  genome_h6:
    config: configs/foraging/genome.yaml
    overrides:
      controller.hidden: 6
video: {seconds: 60, speed: 5, fps: 30, size: 640x360}
