# post-evaluation of results/experiment_a_powered/dynamic_h3/run_21/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_21/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 25.07684585464326, sd: 5.122067698812754, median: 26.007835016364652, min: 8.996224421040983, max: 35.00930242217898}
preys: {mean: 25.07, sd: 5.119294064338533, median: 26, min: 9, max: 35}
bootstrap: {mean: 0.006851534643260664, sd: 0.003658689830066724, median: 0.007991005417633982, min: -0.013114708059002866, max: 0.00973284427926909}
collision_penalty: {mean: 5.680000000000001e-06, sd: 2.237597918403673e-05, median: 0, min: 0, max: 0.000174}
collision_steps: {mean: 5.68, sd: 22.37597918403671, median: 0, min: 0, max: 174}
mean_range: {mean: 1.5578970297523242, sd: 0.1983139967981756, median: 1.4934259078449277, min: 1.3068345678573878, max: 2.3479162473164705}
mean_opening_deg: {mean: 89.92587846680003, sd: 0.01118072150450155, median: 89.92928543862706, min: 89.88449664842909, max: 89.94161490755084}
