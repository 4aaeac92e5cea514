# post-evaluation of results/experiment_a_powered/fixed_h6/run_17/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_17/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.127341494931887, sd: 3.6682369674394932, median: 21.008620227243835, min: 8.989855133281685, max: 30.009035740188747}
preys: {mean: 21.12, sd: 3.6660605559646733, median: 21, min: 9, max: 30}
bootstrap: {mean: 0.007379714931893454, sd: 0.003047892470530622, median: 0.008204030309340044, min: -0.010144866718315187, max: 0.009668390709417734}
collision_penalty: {mean: 3.8219999999999997e-05, sd: 8.542721871259584e-05, median: 0, min: 0, max: 0.00042199999999999996}
collision_steps: {mean: 38.22, sd: 85.42721871259582, median: 0, min: 0, max: 422}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
