# Issue 30.3's intruder campaign (design: results/transfer/README.md, committed before its
# first run): the intruder task's collective and onboard drones evolved in the kinematic
# fidelity, to be carded on water and in 8 pseudo-realities (scripts/transfer-study.sh, 30
# samples). Smaller than the configs' defaults (60 genomes x 5 samples x 100 generations, 90
# min a run here) so that it fits beside the replication: 5 runs a setup (seeds 1-5, shared)
# of 40 genomes x 3 samples x 50 generations of 300 s trials, each best genome post-evaluated
# on 30 samples.
# Expected on one thread: about 18 min a run (0.18 s a 300 s kinematic trial), 3 h in all.
#   build/release/swarmsense campaign configs/campaigns/transfer_intruder.yaml --threads 1 --out runs/transfer/transfer_intruder
seed: 1
runs: 5
samples: 30
overrides:
  evolution.population: 40
  evolution.generations: 50
  evolution.samples: 3
  trial.steps: 3000
setups:
  collective:
    config: configs/intruder/collective.yaml
  onboard:
    config: configs/intruder/onboard.yaml
video: {seconds: 60, speed: 5, fps: 30, size: 640x360}
