# post-evaluation of results/experiment_a_powered/fixed_h6/run_13/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/fixed_h6/run_13/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.007859573385014161, sd: 0.0034076756748766665, median: 0.008022722845119441, min: -0.0016500140567126298, max: 0.0134525116062698}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.007859573385014161, sd: 0.0034076756748766665, median: 0.008022722845119441, min: -0.0016500140567126298, max: 0.0134525116062698}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
