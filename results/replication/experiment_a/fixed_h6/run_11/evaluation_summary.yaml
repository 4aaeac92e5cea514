# post-evaluation of results/experiment_a_powered/fixed_h6/run_11/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_11/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.548265168914103, sd: 3.161131553437625, median: 21.007644818755935, min: 10.998169897747957, max: 30.008877422523845}
preys: {mean: 20.54, sd: 3.1604244696373973, median: 21, min: 11, max: 30}
bootstrap: {mean: 0.00828670891410632, sd: 0.0013090511745729048, median: 0.00841368755828544, min: -0.0018301022520440563, max: 0.010022200563089865}
collision_penalty: {mean: 2.1539999999999997e-05, sd: 4.774922285051642e-05, median: 0, min: 0, max: 0.00028399999999999996}
collision_steps: {mean: 21.54, sd: 47.74922285051641, median: 0, min: 0, max: 284}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
