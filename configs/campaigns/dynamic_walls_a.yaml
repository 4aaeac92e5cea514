# Several sensors controlled at once in experiment A (issue 18, thesis ch. 5: "multiple sensors
# could potentially be controlled simultaneously by including additional outputs in the
# network"): the dynamic setup, whose network sets its prey sensors' range and opening, against
# the same with one more output that sets the four wall sensors' range (sensors.wall.dynamic:
# o x 0.5 m). At experiment A's powered scale (configs/campaigns/experiment_a_powered.yaml: 40
# genomes x 3 samples x 300 s x 150 generations, 3 hidden neurons) with 10 runs per setup, so
# that the thesis-setup runs repeat that campaign's first 10 dynamic_h3 runs and the new setup
# sits beside them; about 100 s a run on 2 cores, 35 minutes in all.
# Run (re-running the same command resumes it):
#   build/release/swarmsense campaign configs/campaigns/dynamic_walls_a.yaml --threads 2 --out runs/campaigns/dynamic_walls_a
seed: 1
runs: 10
samples: 100
overrides:
  evolution.population: 40
  evolution.generations: 150
  evolution.samples: 3
  trial.steps: 3000
  controller.hidden: 3
setups:
  dynamic_h3:
    config: configs/foraging/dynamic.yaml
  dynamic_walls_h3:
    config: configs/foraging/dynamic.yaml
    overrides: {sensors.wall.dynamic: true}
video: {seconds: 60, speed: 5, size: 640x360, fps: 30}
