# post-evaluation of runs/replication/pilot_a_output_accumulation/fixed_h6/run_2/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/fixed_h6/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.288084166968964, sd: 4.731742048624844, median: 22.008022288742826, min: 4.0119198078761205, max: 33.01001716055009}
preys: {mean: 21.28, sd: 4.7313269328439524, median: 22, min: 4, max: 33}
bootstrap: {mean: 0.008096396968972719, sd: 0.0020634223658547593, median: 0.008517326439405715, min: -0.002177342214174041, max: 0.011919807876120765}
collision_penalty: {mean: 1.2230000000000001e-05, sd: 8.954868378528378e-05, median: 0, min: 0, max: 0.000887}
collision_steps: {mean: 12.23, sd: 89.54868378528403, median: 0, min: 0, max: 887}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
