# Fused estimates of moving preys in experiment B (issue 18, thesis end of 4.3.2.2: "such
# estimates could be obtained by combining the sensory readings of multiple robots"): each
# predator runs a Kalman filter per prey over every bearing it sees or hears, step after step
# (communication.fusion: kalman; docs/fused-estimates.md), and its collective sensors read the
# filter's positions: with velocity (constant-velocity model: the estimate moves with a fleeing
# prey and outlives its sightings by the 1 s timeout) and without (position only), against the
# thesis' collective sensors (each step's bearings alone). At experiment B's powered scale
# (40 genomes x 9 samples x 100 s x 40 generations) so that its runs sit beside
# results/experiment_b_powered's (whose onboard setup is the baseline without sharing); 4 runs
# per setup, the most that fits in about an hour here (about 5 minutes a run on 2 cores).
# Run (re-running the same command resumes it):
#   build/release/swarmsense campaign configs/campaigns/fused_estimates_b.yaml --threads 2 --out runs/campaigns/fused_estimates_b
seed: 1
runs: 4
samples: 50
overrides:
  evolution.population: 40
  evolution.generations: 40
  evolution.samples: 9
  trial.steps: 1000
setups:
  collective:
    config: configs/predator_prey/collective.yaml
  fused_velocity:
    config: configs/predator_prey/collective.yaml
    overrides: {communication.fusion: kalman, communication.kalman.velocity: true}
  fused_position:
    config: configs/predator_prey/collective.yaml
    overrides: {communication.fusion: kalman, communication.kalman.velocity: false}
video: {seconds: 100, speed: 10, size: 640x360, fps: 30}
