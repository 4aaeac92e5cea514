# post-evaluation of results/experiment_a_powered/fixed_h6/run_14/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_14/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.787473115319457, sd: 3.8542745253423085, median: 22.508389974686118, min: 9.993096979114798, max: 30.008348391937492}
preys: {mean: 21.78, sd: 3.852272056851643, median: 22.5, min: 10, max: 30}
bootstrap: {mean: 0.007483825319454182, sd: 0.0029111774554596496, median: 0.008312194936304182, min: -0.006903020885202443, max: 0.009576948514663852}
collision_penalty: {mean: 1.071e-05, sd: 3.4374437001817525e-05, median: 0, min: 0, max: 0.00020099999999999998}
collision_steps: {mean: 10.71, sd: 34.37443700181751, median: 0, min: 0, max: 201}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
