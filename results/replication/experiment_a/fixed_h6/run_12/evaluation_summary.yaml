# post-evaluation of results/experiment_a_powered/fixed_h6/run_12/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_12/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.36769460417645, sd: 3.8224796759623563, median: 23.008797053919537, min: 8.993212848405465, max: 33.00987309359753}
preys: {mean: 23.36, sd: 3.820518765346356, median: 23, min: 9, max: 33}
bootstrap: {mean: 0.007702924176453155, sd: 0.002681915965714436, median: 0.00832995616908499, min: -0.006787151594534909, max: 0.010071254693412416}
collision_penalty: {mean: 8.32e-06, sd: 3.0246756233127925e-05, median: 0, min: 0, max: 0.00020099999999999998}
collision_steps: {mean: 8.32, sd: 30.24675623312791, median: 0, min: 0, max: 201}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
