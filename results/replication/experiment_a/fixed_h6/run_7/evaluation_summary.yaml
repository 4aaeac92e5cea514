# post-evaluation of results/experiment_a_powered/fixed_h6/run_7/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_7/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.68696464457693, sd: 4.332725510821282, median: 22.00920179654333, min: 6.987902218452803, max: 29.00919241809306}
preys: {mean: 21.68, sd: 4.329555462752556, median: 22, min: 7, max: 29}
bootstrap: {mean: 0.007045184576929704, sd: 0.003748927882026498, median: 0.008392334605875173, min: -0.012097781547197655, max: 0.009780309746016822}
collision_penalty: {mean: 8.053999999999998e-05, sd: 0.00015084545707177231, median: 0, min: 0, max: 0.000718}
collision_steps: {mean: 80.54, sd: 150.84545707177242, median: 0, min: 0, max: 718}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
