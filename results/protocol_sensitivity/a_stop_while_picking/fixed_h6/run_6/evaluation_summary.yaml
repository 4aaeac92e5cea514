# post-evaluation of results/experiment_a_powered/fixed_h6/run_6/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/fixed_h6/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00784725096821263, sd: 0.0034671226506373678, median: 0.00803033703505509, min: -0.0018373452898621818, max: 0.013384352992787386}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00784725096821263, sd: 0.0034671226506373678, median: 0.00803033703505509, min: -0.0018373452898621818, max: 0.013384352992787386}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
