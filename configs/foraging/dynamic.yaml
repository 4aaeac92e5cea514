# Experiment A, dynamic sensors (thesis ch. 3): the network sets the range (0..3 m) and the
# opening (0..90 deg) of its 4 prey sensors every control step. Thesis' full scale:
# 100 genomes, 10 samples x 3,000 steps, 1,000 generations; 3 hidden neurons were best
# (59 genes). Shrink it with flags: --generations 30 --samples 3 --steps 1000.
scenario: foraging
setup: dynamic
fidelity: kinematic        # kinematic | wheeled
seed: 1
threads: 0                 # 0 = every hardware thread; results do not depend on it
evolution:
  algorithm: ga            # or cmaes, sep_cmaes, openai_es, map_elites, novelty (README)
  population: 100
  generations: 1000
  samples: 10
  initial_sd: 2.0
  # the GA's own keys are at their defaults, the thesis' values: elites 5,
  # mutation_rate 0.1, mutation_sd 1.0 (any other algorithm refuses them)
controller:
  hidden: 3
trial:
  steps: 3000              # 300 s at 0.1 s per control step
arena:
  size: 8.0                # m, walled square
  preys: 35                # kept constant: a consumed prey reappears elsewhere
robot:
  max_speed: 0.1           # m/s
  wheel_noise: 0.05
  consume_radius: 0.15     # m
sensors:
  prey: {count: 4, range: 3.0, opening_deg: 90, occlusion: false}
  wall: {count: 4, range: 0.5, opening_deg: 90, rays: 7}
fitness:
  bootstrap_distance: 1.5  # m, eq. 3.4
  bootstrap_weight: 5.0e-6
  collision_penalty: 1.0e-6
jbot_compat:
  output_accumulation: false
  stop_while_picking: false
