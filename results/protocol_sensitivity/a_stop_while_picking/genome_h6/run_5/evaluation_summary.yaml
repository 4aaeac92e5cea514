# post-evaluation of results/experiment_a_powered/genome_h6/run_5/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.007636938013292699, sd: 0.003148091431831244, median: 0.008016570790198744, min: -1.6875336360318677e-05, max: 0.013311990447366993}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.007636938013292699, sd: 0.003148091431831244, median: 0.008016570790198744, min: -1.6875336360318677e-05, max: 0.013311990447366993}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.263963652648528, sd: 1.785305796991587e-15, median: 2.26396365264853, min: 2.26396365264853, max: 2.26396365264853}
mean_opening_deg: {mean: 47.451615255540155, sd: 4.2847339127798087e-14, median: 47.4516152555402, min: 47.4516152555402, max: 47.4516152555402}
