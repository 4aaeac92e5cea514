scenario: nest_foraging
seed: 10002
threads: 0
evolution:
  algorithm: ga
  population: 40
  elites: 5
  generations: 50
  samples: 5
  mutation_rate: 0.1
  mutation_sd: 1
  initial_sd: 2
  gene_limit: 10
setup: collective
fidelity: kinematic
water:
  density: 1000
  viscosity: 9e-04
  current_x: 0
  current_y: 0
  wave_amplitude: 0
  wave_period: 3
  wave_direction_deg: 0
controller:
  hidden: 10
  euler_step: 0.2
trial:
  steps: 5000
  control_dt: 0.1
  robots: 10
world:
  area: 120
  nest_radius: 3
  cluster_radius: 1.5
  min_units: 5
  max_units: 15
robot:
  kinematic_model: models/forager_kinematic.xml
  wheeled_model: models/forager_wheeled.xml
  aquatic_model: models/forager_aquatic.xml
  max_speed: 1
  wheel_noise: 0.05
  start_gap: 0.1
sensors:
  onboard:
    range: 5
    opening_deg: 90
    direction_deg: 15
  virtual:
    range: 120
    opening_deg: 90
  robot:
    range: 20
    opening_deg: 90
  nest:
    range: 120
    opening_deg: 90
  ideal:
    range: 120
    opening_deg: 90
  units_scale: 15
memory:
  seconds_per_unit: 20
communication:
  range: 20
fitness:
  cluster_weight: 1e-06
  nest_weight: 1e-05
  literal_bootstrap: false
physics:
  kinematic_timestep: 0.1
  wheeled_timestep: 0.01
  aquatic_timestep: 0.01
jbot_compat:
  output_accumulation: true
