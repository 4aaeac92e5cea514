# post-evaluation of results/experiment_a_powered/fixed_h6/run_1/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.028142372339733, sd: 3.355395253810225, median: 22.008725371072916, min: 12.996739085853832, max: 32.00974483408681}
preys: {mean: 22.02, sd: 3.354418162978673, median: 22, min: 13, max: 32}
bootstrap: {mean: 0.00815639233974236, sd: 0.0016448791866823102, median: 0.008534534384935056, min: -0.003152914146167164, max: 0.010006480965993754}
collision_penalty: {mean: 1.402e-05, sd: 3.826145566884499e-05, median: 0, min: 0, max: 0.000226}
collision_steps: {mean: 14.02, sd: 38.26145566884497, median: 0, min: 0, max: 226}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
