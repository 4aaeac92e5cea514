# post-evaluation of results/experiment_a_powered/genome_h6/run_8/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_8/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00736548978137854, sd: 0.0032300186817010123, median: 0.007530096704690036, min: -0.0007304385053168283, max: 0.013234107985098874}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00736548978137854, sd: 0.0032300186817010123, median: 0.007530096704690036, min: -0.0007304385053168283, max: 0.013234107985098874}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.046201982190723, sd: 3.124285144735277e-15, median: 2.04620198219072, min: 2.04620198219072, max: 2.04620198219072}
mean_opening_deg: {mean: 60.21271971211692, sd: 5.712978550373078e-14, median: 60.212719712116865, min: 60.212719712116865, max: 60.212719712116865}
