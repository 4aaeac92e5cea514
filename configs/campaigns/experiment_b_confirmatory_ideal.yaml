# Experiment B, confirmatory, the ideal setup (issue 28, step 4; design committed before the
# first run in docs/campaigns.md, "Step 4: the confirmatory campaigns for B and C"): 12 runs
# on seeds 101-112, paired with runs 1-12 of experiment_b_confirmatory.yaml's collective
# setup for the claim ideal > collective (12 pairs give it a simulated power of at least 0.86
# at step 1's effect, report/confirmatory_power.py). Protocol, post-evaluation and seeds as in
# experiment_b_confirmatory.yaml.
# Expected: 12 runs, about 1.2 h on 2 cores.
#   build/release/swarmsense campaign configs/campaigns/experiment_b_confirmatory_ideal.yaml --threads 2 --out runs/replication/experiment_b_confirmatory_ideal
seed: 101
runs: 12
samples: 10
overrides:
  evolution.population: 40
  evolution.generations: 40
  evolution.samples: 9
  trial.steps: 1000
setups:
  ideal:
    config: configs/predator_prey/ideal.yaml
video: {seconds: 100, speed: 10, size: 640x360, fps: 30}
