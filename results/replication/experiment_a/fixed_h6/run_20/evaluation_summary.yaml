# post-evaluation of results/experiment_a_powered/fixed_h6/run_20/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_20/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.187409100723844, sd: 3.7037668562607573, median: 21.00862338665756, min: 9.987583012602762, max: 34.009549166779905}
preys: {mean: 21.18, sd: 3.7019787228786805, median: 21, min: 10, max: 34}
bootstrap: {mean: 0.007424680723845987, sd: 0.002985067812490076, median: 0.008153291325884023, min: -0.012416987397238519, max: 0.009792602287750198}
collision_penalty: {mean: 1.5579999999999997e-05, sd: 6.231837123946196e-05, median: 0, min: 0, max: 0.000358}
collision_steps: {mean: 15.58, sd: 62.3183712394619, median: 0, min: 0, max: 358}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
