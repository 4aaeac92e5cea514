# post-evaluation of results/experiment_a_powered/fixed_h6/run_4/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.917768554961256, sd: 4.28757613402154, median: 22.00829628950312, min: 9.991937429059657, max: 31.009587903717676}
preys: {mean: 21.91, sd: 4.285505285909185, median: 22, min: 10, max: 31}
bootstrap: {mean: 0.007776214961258065, sd: 0.0029134601366626748, median: 0.008497367512470278, min: -0.008062570940343468, max: 0.010321074095806845}
collision_penalty: {mean: 7.66e-06, sd: 2.974919403033543e-05, median: 0, min: 0, max: 0.000215}
collision_steps: {mean: 7.66, sd: 29.74919403033544, median: 0, min: 0, max: 215}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
