# post-evaluation of results/experiment_a_powered/fixed_h6/run_19/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_19/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.087919647662492, sd: 3.49907649247056, median: 23.008771124364024, min: 9.997074700197507, max: 33.0090526876366}
preys: {mean: 23.08, sd: 3.497993652933006, median: 23, min: 10, max: 33}
bootstrap: {mean: 0.007920327662492272, sd: 0.0017554894882061104, median: 0.008310904344097297, min: -0.0029032998024941083, max: 0.009648637930655828}
collision_penalty: {mean: 6.8e-07, sd: 5.078932521264251e-06, median: 0, min: 0, max: 4.6e-05}
collision_steps: {mean: 0.68, sd: 5.078932521264236, median: 0, min: 0, max: 46}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
