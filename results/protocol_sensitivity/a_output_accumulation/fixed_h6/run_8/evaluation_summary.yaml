# post-evaluation of results/experiment_a_powered/fixed_h6/run_8/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_8/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.57633297236344, sd: 5.7563445909059245, median: 23.008084415197224, min: 4.008109736325648, max: 30.00778052637184}
preys: {mean: 21.57, sd: 5.752917573376192, median: 23, min: 4, max: 30}
bootstrap: {mean: 0.006336022363430876, sd: 0.0045827491764029275, median: 0.008070467646966275, min: -0.009895153317817242, max: 0.010387041863900397}
collision_penalty: {mean: 3.0500000000000004e-06, sd: 1.2655796771408403e-05, median: 0, min: 0, max: 7.9e-05}
collision_steps: {mean: 3.05, sd: 12.655796771408419, median: 0, min: 0, max: 79}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
