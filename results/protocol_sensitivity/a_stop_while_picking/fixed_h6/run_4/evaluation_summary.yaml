# post-evaluation of results/experiment_a_powered/fixed_h6/run_4/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/fixed_h6/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008503816333559093, sd: 0.003187659219689954, median: 0.009029599298818742, min: -0.0010252447032258393, max: 0.013462555528808753}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008503816333559093, sd: 0.003187659219689954, median: 0.009029599298818742, min: -0.0010252447032258393, max: 0.013462555528808753}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
