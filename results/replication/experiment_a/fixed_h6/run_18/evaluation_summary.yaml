# post-evaluation of results/experiment_a_powered/fixed_h6/run_18/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_18/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.126707416354517, sd: 4.892333517197735, median: 23.507377459594267, min: 7.996808648435336, max: 32.009548726918055}
preys: {mean: 23.12, sd: 4.889237820422164, median: 23.5, min: 8, max: 32}
bootstrap: {mean: 0.006709596354505938, sd: 0.003627270840042929, median: 0.00816008952508042, min: -0.007081921265701667, max: 0.009817929609607758}
collision_penalty: {mean: 2.1800000000000003e-06, sd: 6.5371973731064275e-06, median: 0, min: 0, max: 3.9999999999999996e-05}
collision_steps: {mean: 2.18, sd: 6.5371973731064195, median: 0, min: 0, max: 40}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
