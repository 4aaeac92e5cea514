# post-evaluation of runs/replication/pilot_a_output_accumulation/fixed_h6/run_4/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/fixed_h6/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.9777589171554, sd: 3.460571461658362, median: 24.007674687078683, min: 17.002759962284134, max: 33.009379205636144}
preys: {mean: 23.97, sd: 3.459593600235129, median: 24, min: 17, max: 33}
bootstrap: {mean: 0.007759847155395272, sd: 0.0013396629659443847, median: 0.00792953733297994, min: 0.0027599622841341727, max: 0.00980115485015781}
collision_penalty: {mean: 9.3e-07, sd: 3.7043654291016244e-06, median: 0, min: 0, max: 2.4e-05}
collision_steps: {mean: 0.93, sd: 3.704365429101623, median: 0, min: 0, max: 24}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
