# post-evaluation of results/experiment_a_powered/genome_h6/run_2/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.617216241855562, sd: 3.470557293745894, median: 22.008306524138025, min: 14.00319237591662, max: 32.009952728087704}
preys: {mean: 22.61, sd: 3.4696228654254098, median: 22, min: 14, max: 32}
bootstrap: {mean: 0.007223571855560687, sd: 0.0013498379217596012, median: 0.0075347453523459465, min: 0.0031923759166207475, max: 0.009952728087700688}
collision_penalty: {mean: 7.330000000000003e-06, sd: 1.61964299595418e-05, median: 0, min: 0, max: 9.6e-05}
collision_steps: {mean: 7.33, sd: 16.196429959541785, median: 0, min: 0, max: 96}
mean_range: {mean: 1.4542073656380408, sd: 0, median: 1.4542073656380408, min: 1.4542073656380408, max: 1.4542073656380408}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
