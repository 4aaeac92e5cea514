# post-evaluation of results/experiment_a_powered/fixed_h6/run_8/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_8/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.276911073456425, sd: 5.1052597210533825, median: 23.507729662773595, min: 0.01146387285841748, max: 32.00900900753168}
preys: {mean: 22.27, sd: 5.102692891745963, median: 23.5, min: 0, max: 32}
bootstrap: {mean: 0.006917033456420601, sd: 0.0038522510265748813, median: 0.008199203765495901, min: -0.007598546965754107, max: 0.01146387285841748}
collision_penalty: {mean: 5.9600000000000005e-06, sd: 2.005140867617511e-05, median: 0, min: 0, max: 0.000118}
collision_steps: {mean: 5.96, sd: 20.051408676175097, median: 0, min: 0, max: 118}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
