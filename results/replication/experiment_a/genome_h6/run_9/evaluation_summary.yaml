# post-evaluation of results/experiment_a_powered/genome_h6/run_9/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_9/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.616498477500485, sd: 4.920271209626618, median: 24.008847854412732, min: 8.990231280235655, max: 35.00957901260987}
preys: {mean: 23.61, sd: 4.917285528591661, median: 24, min: 9, max: 35}
bootstrap: {mean: 0.006519117500491587, sd: 0.0036978056039475866, median: 0.008244611191475886, min: -0.009768719764345598, max: 0.00971456385014807}
collision_penalty: {mean: 2.064e-05, sd: 5.662164343297102e-05, median: 0, min: 0, max: 0.000329}
collision_steps: {mean: 20.64, sd: 56.62164343297092, median: 0, min: 0, max: 329}
mean_range: {mean: 2.450855026515514, sd: 4.909590941726864e-15, median: 2.450855026515519, min: 2.450855026515519, max: 2.450855026515519}
mean_opening_deg: {mean: 33.57372360906188, sd: 5.712978550373078e-14, median: 33.573723609061936, min: 33.573723609061936, max: 33.573723609061936}
