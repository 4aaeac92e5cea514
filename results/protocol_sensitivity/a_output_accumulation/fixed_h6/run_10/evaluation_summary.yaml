# post-evaluation of results/experiment_a_powered/fixed_h6/run_10/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_10/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.107930685092935, sd: 3.976263071173587, median: 21.008371743902266, min: 2.0116483578972164, max: 35.00986281745961}
preys: {mean: 21.1, sd: 3.9759377268866776, median: 21, min: 2, max: 35}
bootstrap: {mean: 0.007930685092933903, sd: 0.0013482875936611796, median: 0.00818462826843715, min: 0.004097542200273169, max: 0.011648357897216494}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
