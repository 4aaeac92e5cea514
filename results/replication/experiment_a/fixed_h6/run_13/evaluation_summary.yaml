# post-evaluation of results/experiment_a_powered/fixed_h6/run_13/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_13/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.487151268970706, sd: 4.078654359662723, median: 19.00865092460944, min: 7.990546802386595, max: 29.009979538683197}
preys: {mean: 19.48, sd: 4.0762430712308575, median: 19, min: 8, max: 29}
bootstrap: {mean: 0.0072453489707067905, sd: 0.0033019552987374914, median: 0.008306721006677023, min: -0.009453197613405611, max: 0.009979538683197437}
collision_penalty: {mean: 9.407999999999998e-05, sd: 0.00020189184423269, median: 0, min: 0, max: 0.0015539999999999998}
collision_steps: {mean: 94.08, sd: 201.89184423269, median: 0, min: 0, max: 1554}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
