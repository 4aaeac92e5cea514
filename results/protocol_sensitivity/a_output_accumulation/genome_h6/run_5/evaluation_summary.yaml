# post-evaluation of results/experiment_a_powered/genome_h6/run_5/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.755922281762338, sd: 4.925749706260251, median: 20.00770267956603, min: 0.991877291811371, max: 28.00900365649399}
preys: {mean: 19.75, sd: 4.922377269145263, median: 20, min: 1, max: 28}
bootstrap: {mean: 0.005951601762341997, sd: 0.0038372935665713487, median: 0.007554896458093626, min: -0.008122708188629087, max: 0.009998209914269623}
collision_penalty: {mean: 2.9319999999999994e-05, sd: 7.207261770063734e-05, median: 0, min: 0, max: 0.00043799999999999997}
collision_steps: {mean: 29.32, sd: 72.07261770063728, median: 0, min: 0, max: 438}
mean_range: {mean: 2.263963652648528, sd: 1.785305796991587e-15, median: 2.26396365264853, min: 2.26396365264853, max: 2.26396365264853}
mean_opening_deg: {mean: 47.451615255540155, sd: 4.2847339127798087e-14, median: 47.4516152555402, min: 47.4516152555402, max: 47.4516152555402}
