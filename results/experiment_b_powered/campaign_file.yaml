# Experiment B, powered for this 2-core machine (issue 14; design and arithmetic in
# docs/campaigns.md, power table from report/power_analysis.py): collective, onboard and ideal
# sensors, 9 runs each (the simulated Mann-Whitney n for 80 % power for ideal > collective,
# the thesis' means and sds taken as run-level) of 40 genomes x 9 samples (one per (robots,
# preys) combination) x 1,000 steps (100 s; the thesis' 500 s does not fit) x 40 generations;
# each run's best genome post-evaluated on 50 samples per combination (450) of 100 s.
# Expected: 4.01e8 control steps, about 2.1 h on 2 cores (1.7 h at bench's rate),
# plus about 7 min for the evaluations after it.
# Run (re-running the same command resumes it):
#   build/release/swarmsense campaign configs/campaigns/experiment_b_powered.yaml --threads 2 --out results/experiment_b_powered
# Then, outside the campaign (the format cannot post-evaluate in another config), the
# scalability test and the thesis-length (500 s) post-evaluation: docs/campaigns.md.
seed: 1
runs: 9
samples: 50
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
  ideal:
    config: configs/predator_prey/ideal.yaml
video: {seconds: 100, speed: 10, size: 640x360, fps: 30}
