# Experiment A at the thesis' scale (thesis ch. 3, for a cluster): fixed, genome-encoded and
# dynamic sensors with 3..10 hidden neurons (24 setups), 30 runs each of 100 genomes x 10
# samples x 3,000 steps x 1,000 generations; each run's best genome post-evaluated on 100
# samples. The thesis compares dynamic_h3 with fixed_h6 and genome_h6 (Figure 3.2).
seed: 1
runs: 30
samples: 100
setups:
  fixed_h3:
    config: configs/foraging/fixed.yaml
    overrides: {controller.hidden: 3}
  fixed_h4:
    config: configs/foraging/fixed.yaml
    overrides: {controller.hidden: 4}
  fixed_h5:
    config: configs/foraging/fixed.yaml
    overrides: {controller.hidden: 5}
  fixed_h6:
    config: configs/foraging/fixed.yaml
    overrides: {controller.hidden: 6}
  fixed_h7:
    config: configs/foraging/fixed.yaml
    overrides: {controller.hidden: 7}
  fixed_h8:
    config: configs/foraging/fixed.yaml
    overrides: {controller.hidden: 8}
  fixed_h9:
    config: configs/foraging/fixed.yaml
    overrides: {controller.hidden: 9}
  fixed_h10:
    config: configs/foraging/fixed.yaml
    overrides: {controller.hidden: 10}
  genome_h3:
    config: configs/foraging/genome.yaml
    overrides: {controller.hidden: 3}
  genome_h4:
    config: configs/foraging/genome.yaml
    overrides: {controller.hidden: 4}
  genome_h5:
    config: configs/foraging/genome.yaml
    overrides: {controller.hidden: 5}
  genome_h6:
    config: configs/foraging/genome.yaml
    overrides: {controller.hidden: 6}
  genome_h7:
    config: configs/foraging/genome.yaml
    overrides: {controller.hidden: 7}
  genome_h8:
    config: configs/foraging/genome.yaml
    overrides: {controller.hidden: 8}
  genome_h9:
    config: configs/foraging/genome.yaml
    overrides: {controller.hidden: 9}
  genome_h10:
    config: configs/foraging/genome.yaml
    overrides: {controller.hidden: 10}
  dynamic_h3:
    config: configs/foraging/dynamic.yaml
    overrides: {controller.hidden: 3}
  dynamic_h4:
    config: configs/foraging/dynamic.yaml
    overrides: {controller.hidden: 4}
  dynamic_h5:
    config: configs/foraging/dynamic.yaml
    overrides: {controller.hidden: 5}
  dynamic_h6:
    config: configs/foraging/dynamic.yaml
    overrides: {controller.hidden: 6}
  dynamic_h7:
    config: configs/foraging/dynamic.yaml
    overrides: {controller.hidden: 7}
  dynamic_h8:
    config: configs/foraging/dynamic.yaml
    overrides: {controller.hidden: 8}
  dynamic_h9:
    config: configs/foraging/dynamic.yaml
    overrides: {controller.hidden: 9}
  dynamic_h10:
    config: configs/foraging/dynamic.yaml
    overrides: {controller.hidden: 10}
video: {seconds: 30, speed: 5, size: 1280x720, fps: 30}
