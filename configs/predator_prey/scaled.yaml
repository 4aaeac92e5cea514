# Experiment B scalability test (thesis ch. 4.2): the arena scaled by five in area
# (22.3 x 22.3 m), 100 robots, 50 preys, 500 s. Post-evaluate any collective run with it:
#   swarmsense evaluate RUN_DIR --config configs/predator_prey/scaled.yaml --samples 10
# The thesis: 44.6 preys consumed (vs 14.8 in the original setup with 20 robots and 10 preys).
# The 100 robots start in a 1.20 x 1.20 m square at the centre, about as dense as 20 robots in the
# 0.5 m square (their bodies alone would cover three times the 0.5 m square).
scenario: predator_prey
setup: collective          # collective | onboard | ideal
fidelity: kinematic        # kinematic | wheeled
seed: 1
threads: 0
evolution:
  algorithm: ga            # or cmaes, sep_cmaes, openai_es, map_elites, novelty (README)
  population: 100
  generations: 500
  samples: 1
  initial_sd: 2.0
  # the GA's own keys are at their defaults, the thesis' values: elites 5,
  # mutation_rate 0.1, mutation_sd 1.0 (any other algorithm refuses them)
controller:
  hidden: 10
trial:
  steps: 5000              # 500 s
combinations:
  robots: [100]
  preys: [50]
arena:
  size: 22.3               # m: five times the area of the 10 x 10 m arena
predator:
  max_speed: 0.1           # m/s
  wheel_noise: 0.05
  capture_radius: 0.15     # m, centre to centre
  start_square: 0.5        # m, predators start spread in it, at the centre; 100 robots do not
                           # fit: they start in a 1.20 m square (scenarios/predator_prey/README.md)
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
