# Experiment C, ideal sensors (thesis ch. 4.3): 10 robots forage resource units into a
# nest; 4 resource sensors of 120 m all around see the cluster directly (no memory, no
# communication).
# Thesis' scale: 30 samples x 5,000 steps, 500
# generations, 30 runs. Shrink it with flags: --generations 20 --samples 5 --steps 2000.
scenario: nest_foraging
setup: ideal              # collective | onboard | ideal
fidelity: kinematic        # kinematic | wheeled
seed: 1
threads: 0
evolution:
  algorithm: ga            # or cmaes, sep_cmaes, openai_es, map_elites, novelty (README)
  population: 100
  generations: 500
  samples: 30
  initial_sd: 2.0
  # the GA's own keys are at their defaults, the thesis' values: elites 5,
  # mutation_rate 0.1, mutation_sd 1.0 (any other algorithm refuses them)
controller:
  hidden: 10
trial:
  steps: 5000              # 500 s
  robots: 10
world:
  area: 120.0              # m, side of the square around the nest where clusters appear
  nest_radius: 3.0         # m, a unit counts when its carrier's centre enters this disc
  cluster_radius: 1.5      # m, a robot picks a unit with its centre inside this disc
  min_units: 5
  max_units: 15
robot:
  max_speed: 1.0           # m/s (1 m robots)
  wheel_noise: 0.05
  start_gap: 0.1           # m, least gap between two robots as they start, spread in the nest
sensors:
  ideal: {range: 120.0, opening_deg: 90}
  robot: {range: 20.0, opening_deg: 90}
  nest: {range: 120.0, opening_deg: 90}
  units_scale: 15          # units input = units left / 15
fitness:
  cluster_weight: 1.0e-6   # (S - DC) / S * 1e-6 per robot and step when not carrying
  nest_weight: 1.0e-5      # (S - DN) / S * 1e-5 when carrying
  literal_bootstrap: false # true: eq. 4.5 as written, negative beyond S = 120 m (default: 0 there)
jbot_compat:
  output_accumulation: false
