# post-evaluation of results/experiment_a_powered/fixed_h6/run_9/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/fixed_h6/run_9/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008000060167274201, sd: 0.0032123062292166164, median: 0.008502291445868287, min: -0.0017546511563541057, max: 0.013123011907364647}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008000060167274201, sd: 0.0032123062292166164, median: 0.008502291445868287, min: -0.0017546511563541057, max: 0.013123011907364647}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
