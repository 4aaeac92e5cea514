# post-evaluation of results/experiment_a_powered/fixed_h6/run_20/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_20/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.687456062946673, sd: 2.9722727608411654, median: 20.00761152207624, min: 10.990686271064149, max: 26.00952570930625}
preys: {mean: 19.68, sd: 2.970834661481279, median: 20, min: 11, max: 26}
bootstrap: {mean: 0.007539182946677929, sd: 0.0023441132645098052, median: 0.008048348802610033, min: -0.007721728935850582, max: 0.009724623102527639}
collision_penalty: {mean: 8.311999999999998e-05, sd: 0.00023306193220349025, median: 0, min: 0, max: 0.0015919999999999999}
collision_steps: {mean: 83.12, sd: 233.0619322034902, median: 0, min: 0, max: 1592}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
