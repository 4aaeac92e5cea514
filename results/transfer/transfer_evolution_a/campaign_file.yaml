# Issue 30.4 (design: results/transfer/README.md, "Evolution in the high fidelity and across
# pseudo-realities", committed before the first run): experiment A's dynamic sensors (3 hidden
# neurons) evolved three ways on the same budget in generations, genomes and samples:
#   kinematic   the kinematic fidelity's own physics (the way every other campaign evolves)
#   randomised  the kinematic fidelity, each trial in one of 16 pseudo-realities drawn from
#               evolution.reality_seed 2 (docs/fidelities.md, "Evolving across pseudo-realities")
#   wheeled     the wheeled fidelity (wheel-ground contact), 27x the kinematic cost per trial
# 5 runs each (seeds 1-5, the same in every setup), 40 genomes x 3 samples x 50 generations of
# 100 s trials (1,000 steps: a third of the thesis' 300 s, so the wheeled arm fits the machine;
# every arm has the same length); each best genome post-evaluated on 30 samples in its own
# fidelity, then carded (scripts/transfer-study.sh, 30 samples, 8 realities of seed 1).
# Expected on one thread: kinematic and randomised about 1.2 min a run, wheeled about 32 min
# (0.32 s a 100 s wheeled trial), so about 2.9 h in all.
#   build/release/swarmsense campaign configs/campaigns/transfer_evolution_a.yaml --threads 1 --out runs/transfer/transfer_evolution_a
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
  randomised:
    config: configs/foraging/dynamic.yaml
    overrides:
      evolution.pseudo_realities: 16
  wheeled:
    config: configs/foraging/dynamic.yaml
    overrides:
      fidelity: wheeled
video: {seconds: 60, speed: 5, fps: 30, size: 640x360}
