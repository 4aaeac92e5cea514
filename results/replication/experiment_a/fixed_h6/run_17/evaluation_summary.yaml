# post-evaluation of results/experiment_a_powered/fixed_h6/run_17/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_17/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.147712185371166, sd: 4.004294219260862, median: 22.008694143428972, min: 6.996819228572227, max: 32.009929227272984}
preys: {mean: 22.14, sd: 4.002574928793471, median: 22, min: 7, max: 32}
bootstrap: {mean: 0.007733095371165722, sd: 0.0024111915812160684, median: 0.00834883277592215, min: -0.008387654285485964, max: 0.009929227272985666}
collision_penalty: {mean: 2.091e-05, sd: 5.760630840174332e-05, median: 0, min: 0, max: 0.00030199999999999997}
collision_steps: {mean: 20.91, sd: 57.6063084017434, median: 0, min: 0, max: 302}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
