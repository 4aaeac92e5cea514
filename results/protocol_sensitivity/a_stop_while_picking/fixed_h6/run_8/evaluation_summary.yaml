# post-evaluation of results/experiment_a_powered/fixed_h6/run_8/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/fixed_h6/run_8/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00736600546950135, sd: 0.0032298107011796513, median: 0.0075283726048415, min: -0.0007356933792208765, max: 0.013234107985098874}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00736600546950135, sd: 0.0032298107011796513, median: 0.0075283726048415, min: -0.0007356933792208765, max: 0.013234107985098874}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
