# post-evaluation of results/experiment_a_powered/genome_h6/run_10/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_10/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.36445232198288, sd: 5.790766619797818, median: 21.005144420861438, min: 3.9940662327616643, max: 31.008043593846008}
preys: {mean: 19.36, sd: 5.78664432337538, median: 21, min: 4, max: 31}
bootstrap: {mean: 0.00459060198288055, sd: 0.004567519468231498, median: 0.006522575031480285, min: -0.009625167486084446, max: 0.0099687382584321}
collision_penalty: {mean: 0.00013827999999999998, sd: 0.00030047551808707614, median: 0, min: 0, max: 0.0017189999999999998}
collision_steps: {mean: 138.28, sd: 300.4755180870765, median: 0, min: 0, max: 1719}
mean_range: {mean: 2.1314233127765783, sd: 4.463264492478967e-15, median: 2.1314233127765827, min: 2.1314233127765827, max: 2.1314233127765827}
mean_opening_deg: {mean: 23.44525950017946, sd: 3.5706115939831735e-14, median: 23.445259500179496, min: 23.445259500179496, max: 23.445259500179496}
