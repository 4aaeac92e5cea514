# post-evaluation of runs/replication/pilot_a_stop_while_picking/genome_h6/run_2/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/genome_h6/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.25811048780884, sd: 4.248237144145311, median: 20.009344510077966, min: 5.001215198944489, max: 30.010194320361926}
preys: {mean: 19.25, sd: 4.245913067618999, median: 20, min: 5, max: 30}
bootstrap: {mean: 0.008111387808841141, sd: 0.003093839087534507, median: 0.009168174340473973, min: -0.007784953661126919, max: 0.011177192115957687}
collision_penalty: {mean: 9e-07, sd: 6.630965010441314e-06, median: 0, min: 0, max: 6.4e-05}
collision_steps: {mean: 0.9, sd: 6.630965010441315, median: 0, min: 0, max: 64}
mean_range: {mean: 2.0726031450540088, sd: 5.355917390974761e-15, median: 2.0726031450540034, min: 2.0726031450540034, max: 2.0726031450540034}
mean_opening_deg: {mean: 64.57228239891452, sd: 9.997712463152887e-14, median: 64.57228239891462, min: 64.57228239891462, max: 64.57228239891462}
