# post-evaluation of results/experiment_a_powered/genome_h6/run_2/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.927148708305968, sd: 4.137064728349693, median: 22.0082254135338, min: 12.002569104856496, max: 36.00941190270858}
preys: {mean: 22.92, sd: 4.135776404092279, median: 22, min: 12, max: 36}
bootstrap: {mean: 0.007153438305982711, sd: 0.0016399212111043594, median: 0.007537487085348888, min: 0.0025691048564962207, max: 0.010140153088470704}
collision_penalty: {mean: 4.7300000000000005e-06, sd: 1.30499080843545e-05, median: 0, min: 0, max: 8.599999999999999e-05}
collision_steps: {mean: 4.73, sd: 13.049908084354506, median: 0, min: 0, max: 86}
mean_range: {mean: 1.4542073656380408, sd: 0, median: 1.4542073656380408, min: 1.4542073656380408, max: 1.4542073656380408}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
