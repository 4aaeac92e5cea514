# post-evaluation of runs/replication/pilot_a_output_accumulation/dynamic_h3/run_6/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/dynamic_h3/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.64639901200387, sd: 5.307152209086841, median: 23.008311393187775, min: 5.993035102150271, max: 34.00867424055704}
preys: {mean: 22.64, sd: 5.303934122113243, median: 23, min: 6, max: 34}
bootstrap: {mean: 0.006456382003873991, sd: 0.004089522806760268, median: 0.007889901015878657, min: -0.017237845555924138, max: 0.009524848753971112}
collision_penalty: {mean: 5.737000000000001e-05, sd: 7.187371852173378e-05, median: 3.4e-05, min: 0, max: 0.000337}
collision_steps: {mean: 57.37, sd: 71.87371852173374, median: 34, min: 0, max: 337}
mean_range: {mean: 1.8647804523290878, sd: 0.14584520587334773, median: 1.8362305509421981, min: 1.5869545944780572, max: 2.379341526253595}
mean_opening_deg: {mean: 89.87639384907793, sd: 0.007327476676454727, median: 89.87761133501041, min: 89.85573736430096, max: 89.89603617744606}
