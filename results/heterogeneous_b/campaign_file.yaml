# Heterogeneous swarms in experiment B (issue 18, thesis ch. 5: "some robots could be equipped
# with better, long-range sensors than the rest of the swarm ... and share their location with
# the robots with lower-range sensors"): a quarter of every swarm (1 of 5, 3 of 10, 5 of 20
# robots) has 3 m eyes (the range of the collective sensors and of communication), the rest
# the thesis' 0.8 m; one shared genome. Collective against onboard sensing, at experiment B's
# powered scale (configs/campaigns/experiment_b_powered.yaml: 40 genomes x 9 samples x 100 s x
# 40 generations), so its runs sit beside that campaign's homogeneous ones; 6 runs per setup
# (the n for collective > onboard in docs/campaigns.md is 7 at the thesis' effect: 6 is what
# fits in an hour here, about 5 minutes a run on 2 cores).
# Run (re-running the same command resumes it):
#   build/release/swarmsense campaign configs/campaigns/heterogeneous_b.yaml --threads 2 --out runs/campaigns/heterogeneous_b
seed: 1
runs: 6
samples: 50
overrides:
  evolution.population: 40
  evolution.generations: 40
  evolution.samples: 9
  trial.steps: 1000
  sensors.profiles.long_range.fraction: 0.25
  sensors.profiles.long_range.range: 3
setups:
  collective:
    config: configs/predator_prey/collective.yaml
  onboard:
    config: configs/predator_prey/onboard.yaml
video: {seconds: 100, speed: 10, size: 640x360, fps: 30}
