# post-evaluation of results/experiment_a_powered/genome_h6/run_15/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_15/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.87632706769822, sd: 4.445337976635457, median: 23.008957305045747, min: 6.991022548092483, max: 32.008871565791075}
preys: {mean: 22.87, sd: 4.441891943800981, median: 23, min: 7, max: 32}
bootstrap: {mean: 0.006327117698218642, sd: 0.004124013404948733, median: 0.007628147668155146, min: -0.014337372307265664, max: 0.009355399361038743}
collision_penalty: {mean: 5e-08, sd: 4.99999999999999e-07, median: 0, min: 0, max: 4.9999999999999996e-06}
collision_steps: {mean: 0.05, sd: 0.5000000000000009, median: 0, min: 0, max: 5}
mean_range: {mean: 2.8128067049401575, sd: 8.926528984957934e-16, median: 2.8128067049401566, min: 2.8128067049401566, max: 2.8128067049401566}
mean_opening_deg: {mean: 18.118380607683257, sd: 4.2847339127798087e-14, median: 18.118380607683214, min: 18.118380607683214, max: 18.118380607683214}
