# post-evaluation of results/experiment_a_powered/fixed_h6/run_16/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_16/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.63789191400756, sd: 4.173478112445447, median: 23.00831244894104, min: 9.995274035182218, max: 31.008952393533512}
preys: {mean: 22.63, sd: 4.172190278159866, median: 23, min: 10, max: 31}
bootstrap: {mean: 0.007936874007559767, sd: 0.001863108983175595, median: 0.008445143142793739, min: -0.004629964817782168, max: 0.00988025737910562}
collision_penalty: {mean: 4.495999999999998e-05, sd: 0.00013195200535487023, median: 0, min: 0, max: 0.0009239999999999999}
collision_steps: {mean: 44.96, sd: 131.95200535487027, median: 0, min: 0, max: 924}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
