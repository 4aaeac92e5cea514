# post-evaluation of results/experiment_a_powered/fixed_h6/run_3/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.83813014347096, sd: 3.179131937979208, median: 23.008056650854, min: 16.00592128333169, max: 30.010250195925597}
preys: {mean: 22.83, sd: 3.1783834274865614, median: 23, min: 16, max: 30}
bootstrap: {mean: 0.008141733470950907, sd: 0.0011294616729458711, median: 0.008332739880076143, min: 0.00488753234360326, max: 0.01025019592559709}
collision_penalty: {mean: 1.1589999999999999e-05, sd: 3.1505681706606194e-05, median: 0, min: 0, max: 0.000183}
collision_steps: {mean: 11.59, sd: 31.505681706606172, median: 0, min: 0, max: 183}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
