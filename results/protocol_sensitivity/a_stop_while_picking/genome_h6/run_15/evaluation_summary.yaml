# post-evaluation of results/experiment_a_powered/genome_h6/run_15/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_15/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00814839407322924, sd: 0.003101835116408898, median: 0.008569010426358142, min: -0.002320374368744976, max: 0.01340817398381499}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00814839407322924, sd: 0.003101835116408898, median: 0.008569010426358142, min: -0.002320374368744976, max: 0.01340817398381499}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.8128067049401575, sd: 8.926528984957934e-16, median: 2.8128067049401566, min: 2.8128067049401566, max: 2.8128067049401566}
mean_opening_deg: {mean: 18.118380607683257, sd: 4.2847339127798087e-14, median: 18.118380607683214, min: 18.118380607683214, max: 18.118380607683214}
