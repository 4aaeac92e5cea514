# Several sensors under the network's control in experiment A (issue 18, thesis ch. 5:
# "multiple sensors could potentially be controlled simultaneously by including additional
# outputs in the network", with the most potential for "multidimensional inputs such as laser
# scanners"). Three setups, 3 hidden neurons each:
#   dynamic_h3        the thesis' dynamic setup: the network sets the prey cones' range and opening
#   dynamic_walls_h3  the same, plus one output that sets the wall sensors' range (0..0.5 m)
#   scanner_h3        no prey cones: a 16-ray, 3 m scanner pooled into 4 inputs whose field of
#                     view (0..360 deg) and turn the network sets (src/sensors/ray_scanner.h)
# At experiment A's powered scale (configs/campaigns/experiment_a_powered.yaml: 40 genomes x 3
# samples x 300 s x 150 generations) with 10 runs per setup, so that dynamic_h3 repeats that
# campaign's first 10 dynamic_h3 runs; about 100 s a run on 2 cores (the scanner's a little
# more), about 55 minutes in all.
# Run (re-running the same command resumes it):
#   build/release/swarmsense campaign configs/campaigns/dynamic_sensors_a.yaml --threads 2 --out runs/campaigns/dynamic_sensors_a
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
  scanner_h3:
    config: configs/foraging/fixed.yaml
    overrides: {sensors.prey.count: 0, sensors.scanner.rays: 16, sensors.scanner.bins: 4}
video: {seconds: 60, speed: 5, size: 640x360, fps: 30}
