# post-evaluation of results/experiment_a_powered/dynamic_h3/run_10/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_10/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.766572110307365, sd: 5.04476684533067, median: 23.007272462300143, min: 3.0068305250991303, max: 33.008869128091895}
preys: {mean: 21.76, sd: 5.041484469535305, median: 23, min: 3, max: 33}
bootstrap: {mean: 0.006613250307378689, sd: 0.004223963282916444, median: 0.008022134947424112, min: -0.01084327782668938, max: 0.009997624519557175}
collision_penalty: {mean: 4.114e-05, sd: 0.00011411760901310842, median: 0, min: 0, max: 0.0006929999999999999}
collision_steps: {mean: 41.14, sd: 114.11760901310839, median: 0, min: 0, max: 693}
mean_range: {mean: 2.97324941095403, sd: 0.013134864621772145, median: 2.978655636955874, min: 2.927106748426494, max: 2.985297786483909}
mean_opening_deg: {mean: 65.17514689049379, sd: 7.823334944084427, median: 67.68532207866735, min: 34.85727561608504, max: 73.46618819992112}
