# post-evaluation of results/experiment_a_powered/fixed_h6/run_3/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.27828423503451, sd: 2.909626356789418, median: 23.008363703594085, min: 16.005164239654377, max: 31.00931222230298}
preys: {mean: 23.27, sd: 2.90890308737111, median: 23, min: 16, max: 31}
bootstrap: {mean: 0.008296425034512188, sd: 0.0011675345982408586, median: 0.00847461947419418, min: 0.0033088189450881456, max: 0.010085407894908416}
collision_penalty: {mean: 1.2189999999999998e-05, sd: 3.075832645747562e-05, median: 0, min: 0, max: 0.000185}
collision_steps: {mean: 12.19, sd: 30.758326457475636, median: 0, min: 0, max: 185}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
