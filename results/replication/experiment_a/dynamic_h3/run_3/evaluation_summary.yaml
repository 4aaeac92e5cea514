# post-evaluation of results/experiment_a_powered/dynamic_h3/run_3/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.86738302438024, sd: 3.822998863319054, median: 21.006224033743166, min: 11.004217811784464, max: 32.009946055954394}
preys: {mean: 20.86, sd: 3.8218404789400426, median: 21, min: 11, max: 32}
bootstrap: {mean: 0.0073938143802437985, sd: 0.0016521832804427463, median: 0.007646099737274262, min: 0.0008239793857644068, max: 0.010176585286449855}
collision_penalty: {mean: 1.0789999999999997e-05, sd: 3.24856751647413e-05, median: 0, min: 0, max: 0.00018999999999999998}
collision_steps: {mean: 10.79, sd: 32.48567516474134, median: 0, min: 0, max: 190}
mean_range: {mean: 2.3649740587692305, sd: 0.037218553799753674, median: 2.364322206767592, min: 2.2376988991716757, max: 2.443123848880176}
mean_opening_deg: {mean: 89.9071699534979, sd: 0.00908236705399787, median: 89.90786727871935, min: 89.86804593317969, max: 89.9252551843838}
