# post-evaluation of results/experiment_a_powered/fixed_h6/run_5/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.46745561887803, sd: 3.5360996978887176, median: 21.009014024348915, min: 13.000146006526501, max: 29.009243453123325}
preys: {mean: 21.46, sd: 3.53459097114975, median: 21, min: 13, max: 29}
bootstrap: {mean: 0.007560988878030266, sd: 0.002128888184658552, median: 0.008307750930356333, min: 0.0005970367572143589, max: 0.009668670741247507}
collision_penalty: {mean: 0.00010536999999999999, sd: 0.00022663090872138058, median: 0, min: 0, max: 0.000959}
collision_steps: {mean: 105.37, sd: 226.6309087213808, median: 0, min: 0, max: 959}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
