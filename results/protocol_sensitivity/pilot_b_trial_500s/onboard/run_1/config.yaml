scenario: predator_prey
seed: 10001
threads: 0
evolution:
  algorithm: ga
  population: 40
  elites: 5
  generations: 40
  samples: 9
  mutation_rate: 0.1
  mutation_sd: 1
  initial_sd: 2
  gene_limit: 10
setup: onboard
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
combinations:
  robots: [5, 10, 20]
  preys: [2, 5, 10]
arena:
  size: 10
  wall_thickness: 0.05
  wall_height: 0.1
predator:
  kinematic_model: models/epuck_kinematic.xml
  wheeled_model: models/epuck_wheeled.xml
  aquatic_model: models/epuck_aquatic.xml
  max_speed: 0.1
  wheel_noise: 0.05
  capture_radius: 0.15
  start_square: 0.5
  start_gap: 0.01
  prey_clearance: 1
prey:
  kinematic_model: models/prey_robot_kinematic.xml
  wheeled_model: models/prey_robot_wheeled.xml
  aquatic_model: models/prey_robot_aquatic.xml
  max_speed: 0.15
  robot_sensor_range: 0.5
  wall_sensor_range: 0.2
  spin_steps: 3
sensors:
  eyes:
    range: 0.8
    opening_deg: 90
    direction_deg: 15
  collective:
    range: 3
    opening_deg: 90
  robot:
    range: 3
    opening_deg: 90
  wall:
    range: 0.5
    opening_deg: 90
    rays: 7
  ideal:
    range: 3
    opening_deg: 90
  profiles:
    {}
  profile_genomes: shared
communication:
  range: 3
  assumed_distance: 0.55
  fusion: none
  kalman:
    velocity: true
    bearing_sd_deg: 5
    accel_sd: 0.1
    position_sd: 0.5
    speed_sd: 0.15
    timeout_s: 1
fitness:
  bootstrap_weight: 1e-05
physics:
  kinematic_timestep: 0.1
  wheeled_timestep: 0.05
  aquatic_timestep: 0.01
jbot_compat:
  output_accumulation: false
  exact_triangulation: false
  unlimited_communication: false
