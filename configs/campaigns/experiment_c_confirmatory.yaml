# Experiment C, confirmatory (issue 28, step 4; design committed before the first run in
# docs/campaigns.md, "Step 4: the confirmatory campaigns for B and C"): collective and
# onboard sensors, 21 runs each, at experiment_c_powered's protocol (40 genomes x 5 samples
# x 5,000 steps (500 s, the thesis' length) x 50 generations) on fresh evolution seeds
# 101-121. The ideal setup's 12 runs are experiment_c_confirmatory_ideal.yaml (the same seeds
# 101-112, so run k of the three setups is paired). The confirmatory numbers are not this
# campaign's own evaluation (10 samples, which only picks the run shown in the video) but
# every run's best genome post-evaluated on 100 samples of 500 s with master seeds 10100 + k
# (scripts/replication/queue.sh).
# Expected: 42 runs x 5.0e7 control steps = 2.1e9 plus 42 x 5e5 for the post-evaluation,
# about 6.7 h on 2 cores (9.4 min a run in experiment_c_powered).
#   build/release/swarmsense campaign configs/campaigns/experiment_c_confirmatory.yaml --threads 2 --out runs/replication/experiment_c_confirmatory
seed: 101
runs: 21
samples: 10
overrides:
  evolution.population: 40
  evolution.generations: 50
  evolution.samples: 5
  trial.steps: 5000
setups:
  collective:
    config: configs/nest_foraging/collective.yaml
  onboard:
    config: configs/nest_foraging/onboard.yaml
video: {seconds: 120, speed: 20, size: 640x360, fps: 30}
