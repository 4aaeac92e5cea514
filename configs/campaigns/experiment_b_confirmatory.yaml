# Experiment B, confirmatory (issue 28, step 4; design committed before the first run in
# docs/campaigns.md, "Step 4: the confirmatory campaigns for B and C"): collective and
# onboard sensors, 21 runs each, at experiment_b_powered's protocol (40 genomes x 9 samples,
# one per (robots, preys) combination, x 1,000 steps (100 s) x 40 generations) on fresh
# evolution seeds 101-121. The ideal setup's 12 runs are experiment_b_confirmatory_ideal.yaml
# (the same seeds 101-112, so run k of the three setups is paired). The confirmatory numbers
# are not this campaign's own evaluation (10 samples per combination of 100 s, which only
# picks the run shown in the video) but every run's best genome post-evaluated on 50 samples
# per combination of 500 s (the thesis' length) with master seeds 10100 + k
# (scripts/replication/queue.sh).
# Expected: 42 runs x 1.0e7 control steps = 4.2e8 plus 42 x 2.25e6 for the post-evaluation,
# about 4.1 h on 2 cores (5.4 min a run in experiment_b_powered, 25 min of post-evaluation).
#   build/release/swarmsense campaign configs/campaigns/experiment_b_confirmatory.yaml --threads 2 --out runs/replication/experiment_b_confirmatory
seed: 101
runs: 21
samples: 10
overrides:
  evolution.population: 40
  evolution.generations: 40
  evolution.samples: 9
  trial.steps: 1000
setups:
  collective:
    config: configs/predator_prey/collective.yaml
  onboard:
    config: configs/predator_prey/onboard.yaml
video: {seconds: 100, speed: 10, size: 640x360, fps: 30}
