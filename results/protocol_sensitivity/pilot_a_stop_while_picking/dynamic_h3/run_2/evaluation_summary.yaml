# post-evaluation of runs/replication/pilot_a_stop_while_picking/dynamic_h3/run_2/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/dynamic_h3/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 2.49791489210168, sd: 1.7438256383040391, median: 2.0088207324018947, min: 0.004419643269930536, max: 10.009648934723312}
preys: {mean: 2.49, sd: 1.7436464751500038, median: 2, min: 0, max: 10}
bootstrap: {mean: 0.007924932101679515, sd: 0.0012680144534624289, median: 0.007826234532075791, min: 0.004419643269930536, max: 0.012749387365245925}
collision_penalty: {mean: 1.0039999999999999e-05, sd: 3.431756625309191e-05, median: 0, min: 0, max: 0.000243}
collision_steps: {mean: 10.04, sd: 34.31756625309193, median: 0, min: 0, max: 243}
mean_range: {mean: 0.18520311659916444, sd: 0.0036399182966880576, median: 0.18489589749661725, min: 0.17669023223869534, max: 0.203735469803113}
mean_opening_deg: {mean: 89.99863128549869, sd: 4.6548592679098835e-05, median: 89.99863466796846, min: 89.99847934191642, max: 89.99883044685384}
