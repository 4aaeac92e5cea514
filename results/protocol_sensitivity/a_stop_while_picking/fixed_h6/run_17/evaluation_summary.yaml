# post-evaluation of results/experiment_a_powered/fixed_h6/run_17/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/fixed_h6/run_17/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00835097547680287, sd: 0.0028881640477053396, median: 0.00875774034362173, min: 0.0010665458986947457, max: 0.013438929227194132}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00835097547680287, sd: 0.0028881640477053396, median: 0.00875774034362173, min: 0.0010665458986947457, max: 0.013438929227194132}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
