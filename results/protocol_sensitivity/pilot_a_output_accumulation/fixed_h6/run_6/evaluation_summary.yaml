# post-evaluation of runs/replication/pilot_a_output_accumulation/fixed_h6/run_6/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/fixed_h6/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.847970846653208, sd: 3.6957932120771892, median: 23.008367069316733, min: 10.000272309229766, max: 33.009376990858385}
preys: {mean: 22.84, sd: 3.694713668325204, median: 23, min: 10, max: 33}
bootstrap: {mean: 0.008015536653191574, sd: 0.001527367569974446, median: 0.00848803112410754, min: 0.00027230922976664076, max: 0.009861126146652513}
collision_penalty: {mean: 4.469e-05, sd: 0.00011529432647434009, median: 0, min: 0, max: 7e-04}
collision_steps: {mean: 44.69, sd: 115.29432647434011, median: 0, min: 0, max: 700}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
