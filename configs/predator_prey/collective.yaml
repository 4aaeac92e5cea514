# Experiment B, collective sensors (thesis ch. 4.2): predators share prey sightings over
# local situated communication (3 m) and read "collective" prey sensors built from the
# estimates. Thesis' scale: 9 samples per genome (one per combination of robots {5, 10, 20}
# x preys {2, 5, 10}), 5,000 steps, 500 generations, 10 hidden neurons.
# Shrink it with flags: --generations 20 --steps 1000.
scenario: predator_prey
setup: collective          # collective | onboard | ideal
fidelity: kinematic        # kinematic | wheeled
seed: 1
threads: 0
evolution:
  algorithm: ga            # or cmaes, sep_cmaes, openai_es, map_elites, novelty (README)
  population: 100
  generations: 500
  samples: 9               # sample k runs combination k % 9 (robots-major order)
  initial_sd: 2.0
  # the GA's own keys are at their defaults, the thesis' values: elites 5,
  # mutation_rate 0.1, mutation_sd 1.0 (any other algorithm refuses them)
controller:
  hidden: 10
trial:
  steps: 5000              # 500 s
combinations:
  robots: [5, 10, 20]
  preys: [2, 5, 10]
arena:
  size: 10.0               # m, walled square
predator:
  max_speed: 0.1           # m/s
  wheel_noise: 0.05
  capture_radius: 0.15     # m, centre to centre
  start_square: 0.5        # m, predators start spread in it, at the centre, no two overlapping
                           # (it grows for swarms that do not fit: scaled.yaml)
  start_gap: 0.01          # m, least gap between two bodies at the start
  prey_clearance: 1.0      # m, preys start this far from the start square, reappear this far from predators
prey:
  max_speed: 0.15          # m/s
  robot_sensor_range: 0.5  # m
  wall_sensor_range: 0.2   # m
  spin_steps: 3
sensors:
  eyes: {range: 0.8, opening_deg: 90, direction_deg: 15}
  collective: {range: 3.0, opening_deg: 90}
  robot: {range: 3.0, opening_deg: 90}
  wall: {range: 0.5, opening_deg: 90, rays: 7}
communication:
  range: 3.0               # m
  assumed_distance: 0.55   # m, a lone observer's estimate along its bearing
fitness:
  bootstrap_weight: 1.0e-5
jbot_compat:
  output_accumulation: false
  exact_triangulation: false
  unlimited_communication: false  # true: no range limit, as the original code
