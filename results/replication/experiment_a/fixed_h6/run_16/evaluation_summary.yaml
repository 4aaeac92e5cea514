# post-evaluation of results/experiment_a_powered/fixed_h6/run_16/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_16/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.21825910285543, sd: 3.383074086421566, median: 23.008718834842508, min: 14.005655121460602, max: 30.010073103361623}
preys: {mean: 23.21, sd: 3.3823517011545423, median: 23, min: 14, max: 30}
bootstrap: {mean: 0.00826635285543147, sd: 0.001165313532754575, median: 0.008595956132559274, min: 0.0036557518822751627, max: 0.010081109000284966}
collision_penalty: {mean: 7.250000000000001e-06, sd: 2.9725809280383532e-05, median: 0, min: 0, max: 0.000232}
collision_steps: {mean: 7.25, sd: 29.72580928038356, median: 0, min: 0, max: 232}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
