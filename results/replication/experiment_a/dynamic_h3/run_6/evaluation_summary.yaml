# post-evaluation of results/experiment_a_powered/dynamic_h3/run_6/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.587556378167484, sd: 3.380126682520762, median: 23.008803891374818, min: 16.000529512223117, max: 35.00939593097886}
preys: {mean: 23.58, sd: 3.37902023932645, median: 23, min: 16, max: 35}
bootstrap: {mean: 0.007560818167475916, sd: 0.001692696137976901, median: 0.007919779162274035, min: 0.0005295122231175303, max: 0.0097820694107319}
collision_penalty: {mean: 4.44e-06, sd: 1.541763387629355e-05, median: 0, min: 0, max: 9.7e-05}
collision_steps: {mean: 4.44, sd: 15.41763387629353, median: 0, min: 0, max: 97}
mean_range: {mean: 1.9379792108045537, sd: 0.12655846221251288, median: 1.9354036737295104, min: 1.6853661973139724, max: 2.2497392395263773}
mean_opening_deg: {mean: 89.9928436021038, sd: 0.003112072174194923, median: 89.99344155532651, min: 89.9735464287801, max: 89.99738983043596}
