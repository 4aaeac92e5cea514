# The intruder task (thesis ch. 5: aquatic drones detect and follow an intruder boat), with
# onboard sensors only: each drone senses the intruder within 10 m itself, and nothing is
# shared. Evolve in the kinematic fidelity and test on water with `swarmsense transfer RUN --to aquatic`, or evolve on water with
# --fidelity aquatic (about 6x slower). Every key: scenarios/intruder/README.md.
scenario: intruder
setup: onboard             # collective | onboard
fidelity: kinematic        # kinematic | wheeled | aquatic (wheeled has no drone model)
seed: 1
threads: 0
evolution:
  algorithm: ga            # or cmaes, sep_cmaes, openai_es, map_elites, novelty (README)
  population: 60
  generations: 100
  samples: 5
  initial_sd: 2.0
  # the GA's own keys are at their defaults, the thesis' values: elites 5,
  # mutation_rate 0.1, mutation_sd 1.0 (any other algorithm refuses them)
controller:
  hidden: 6
trial:
  steps: 3000              # 300 s
  control_dt: 0.1
area:
  size: 80                 # m, the intruder's waypoints lie in this square of open water
drones:
  count: 8
  max_speed: 1.5           # m/s
  wheel_noise: 0.05
  start_radius: 5          # m, drones start spread in this disc at the centre
  start_spacing: 1.5       # m, least centre distance at the start (at least a drone's 0.8 m)
intruder:
  cruise_speed: 0.9        # m/s (its top speed: 1.1)
  start_distance_min: 10   # m from the centre: often beyond the 10 m sensors
  start_distance_max: 25
  waypoint_radius: 3       # m
sensors:
  intruder: {range: 10, opening_deg: 90}
  robot: {range: 10, opening_deg: 90}
fitness:
  closeness_weight: 0.01
  closeness_range: 40      # m
physics:
  kinematic_timestep: 0.1
  aquatic_timestep: 0.02
water:
  current_x: 0             # m/s
  current_y: 0
  wave_amplitude: 0        # m (0: flat water)
  wave_period: 3           # s
