# post-evaluation of results/experiment_a_powered/fixed_h6/run_21/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_21/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 18.777086286425845, sd: 5.135727361247756, median: 19.00880930722687, min: 5.997631582811624, max: 31.00915911176162}
preys: {mean: 18.77, sd: 5.134267919646097, median: 19, min: 6, max: 31}
bootstrap: {mean: 0.007124896425861715, sd: 0.0023459664397714342, median: 0.007817748327062933, min: -0.003350624230268622, max: 0.009942580708009697}
collision_penalty: {mean: 3.8609999999999984e-05, sd: 8.90194502637066e-05, median: 0, min: 0, max: 0.000479}
collision_steps: {mean: 38.61, sd: 89.01945026370656, median: 0, min: 0, max: 479}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
