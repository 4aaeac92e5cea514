# post-evaluation of results/experiment_a_powered/dynamic_h3/run_12/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_12/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.49770608439887, sd: 4.228081497007181, median: 24.00811714580013, min: 5.010655996379217, max: 35.009371472518545}
preys: {mean: 23.49, sd: 4.2271250109957546, median: 24, min: 5, max: 35}
bootstrap: {mean: 0.0077265043988700155, sd: 0.0019965354164655055, median: 0.008094941251991096, min: -0.0042538235972456526, max: 0.010946199901862306}
collision_penalty: {mean: 2.042e-05, sd: 5.817844024285035e-05, median: 0, min: 0, max: 3e-04}
collision_steps: {mean: 20.42, sd: 58.17844024285036, median: 0, min: 0, max: 300}
mean_range: {mean: 2.2359280763866956, sd: 0.1083973652048393, median: 2.2363501466561404, min: 1.7546993842448926, max: 2.60098064632907}
mean_opening_deg: {mean: 76.19940468670795, sd: 3.334149458220163, median: 76.81347288817602, min: 52.66263896753218, max: 80.80923867844386}
