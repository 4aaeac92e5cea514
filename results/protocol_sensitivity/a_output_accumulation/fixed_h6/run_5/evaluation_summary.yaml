# post-evaluation of results/experiment_a_powered/fixed_h6/run_5/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.587462598551372, sd: 3.66742698739583, median: 21.507310421334147, min: 13.00010829829289, max: 31.00919770458923}
preys: {mean: 21.58, sd: 3.6657850179708844, median: 21.5, min: 13, max: 31}
bootstrap: {mean: 0.007553828551379715, sd: 0.002084473024834163, median: 0.008278493435406716, min: 0.0007133131376814658, max: 0.010245522033823774}
collision_penalty: {mean: 9.122999999999999e-05, sd: 0.00020336556401284527, median: 0, min: 0, max: 0.0009249999999999999}
collision_steps: {mean: 91.23, sd: 203.36556401284506, median: 0, min: 0, max: 925}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
