# Issue 28, protocol-sensitivity pilot (design: docs/campaigns.md, "Protocol sensitivity"):
# experiment A at the powered campaign's scale with the original code's
# jbot_compat.output_accumulation on (each output is fed back into itself with weight 1: the
# original never reset the output sum). Runs 1-6 share their seeds with experiment_a_powered's
# runs 1-6, so each pilot run is paired with a baseline run that differs only in this departure.
# Expected: 18 runs x 1.8e7 control steps = 3.3e8, about 30 min on 2 quiet cores (a run 90-105 s).
#   build/release/swarmsense campaign configs/campaigns/pilot_a_output_accumulation.yaml --threads 2 --out results/protocol_sensitivity/pilot_a_output_accumulation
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
video: {seconds: 60, speed: 5, fps: 30, size: 640x360}
