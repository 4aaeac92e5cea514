# post-evaluation of runs/replication/pilot_a_stop_while_picking/fixed_h6/run_1/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/fixed_h6/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 11.899152021953709, sd: 3.338986803873768, median: 13.008587507029873, min: 4.011208882814293, max: 18.009905903267274}
preys: {mean: 11.89, sd: 3.339070819763176, median: 13, min: 4, max: 18}
bootstrap: {mean: 0.0091702119537134, sd: 0.0013769630176214175, median: 0.00938212701974887, min: 0.003927809734737618, max: 0.011645486160956052}
collision_penalty: {mean: 1.819e-05, sd: 4.395789882019918e-05, median: 0, min: 0, max: 0.000217}
collision_steps: {mean: 18.19, sd: 43.957898820199155, median: 0, min: 0, max: 217}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
