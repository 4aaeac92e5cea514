# post-evaluation of results/experiment_a_powered/genome_h6/run_7/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_7/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.295934463849207, sd: 5.7338089912036905, median: 25.00768499547337, min: 4.994336342343206, max: 32.00911157780293}
preys: {mean: 23.29, sd: 5.730117138788913, median: 25, min: 5, max: 32}
bootstrap: {mean: 0.005936003849206632, sd: 0.0042097046386063534, median: 0.007893875168644537, min: -0.007749732008431379, max: 0.00933303261323069}
collision_penalty: {mean: 1.54e-06, sd: 1.3035631046009147e-05, median: 0, min: 0, max: 0.000128}
collision_steps: {mean: 1.54, sd: 13.035631046009115, median: 0, min: 0, max: 128}
mean_range: {mean: 2.1987733223228934, sd: 1.785305796991587e-15, median: 2.198773322322895, min: 2.198773322322895, max: 2.198773322322895}
mean_opening_deg: {mean: 47.15737959305768, sd: 5.712978550373078e-14, median: 47.15737959305762, min: 47.15737959305762, max: 47.15737959305762}
