scenario: foraging
seed: 3
threads: 0
evolution:
  algorithm: ga
  population: 40
  elites: 5
  generations: 50
  samples: 3
  mutation_rate: 0.1
  mutation_sd: 1
  initial_sd: 2
  gene_limit: 10
setup: dynamic
fidelity: wheeled
water:
  density: 1000
  viscosity: 9e-04
  current_x: 0
  current_y: 0
  wave_amplitude: 0
  wave_period: 3
  wave_direction_deg: 0
controller:
  hidden: 3
  euler_step: 0.2
trial:
  steps: 1000
  control_dt: 0.1
arena:
  size: 8
  wall_thickness: 0.05
  wall_height: 0.1
  preys: 35
robot:
  kinematic_model: models/foraging_robot_kinematic.xml
  wheeled_model: models/foraging_robot_wheeled.xml
  aquatic_model: models/foraging_robot_aquatic.xml
  max_speed: 0.1
  wheel_noise: 0.05
  consume_radius: 0.15
sensors:
  prey:
    count: 4
    range: 3
    opening_deg: 90
    occlusion: false
  wall:
    count: 4
    range: 0.5
    opening_deg: 90
    rays: 7
    dynamic: false
  scanner:
    rays: 0
    bins: 4
    range: 3
    fov_deg: 360
    dynamic: true
    prey_radius: 0.025
fitness:
  bootstrap_distance: 1.5
  bootstrap_weight: 5e-06
  collision_penalty: 1e-06
physics:
  kinematic_timestep: 0.1
  wheeled_timestep: 0.01
  aquatic_timestep: 0.01
jbot_compat:
  output_accumulation: false
  stop_while_picking: false
