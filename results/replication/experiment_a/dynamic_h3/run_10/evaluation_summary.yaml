# post-evaluation of results/experiment_a_powered/dynamic_h3/run_10/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_10/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.05581385727303, sd: 5.915967269262026, median: 22.507399090247315, min: 6.011791064460702, max: 34.00755861558153}
preys: {mean: 21.05, sd: 5.912450482420187, median: 22.5, min: 6, max: 34}
bootstrap: {mean: 0.005848847273024299, sd: 0.004883868157587931, median: 0.007953390399809947, min: -0.011791237605148143, max: 0.011791064460702116}
collision_penalty: {mean: 3.499e-05, sd: 7.049758144716026e-05, median: 0, min: 0, max: 0.00027499999999999996}
collision_steps: {mean: 34.99, sd: 70.49758144716019, median: 0, min: 0, max: 275}
mean_range: {mean: 2.9208767425148454, sd: 0.03597489962402411, median: 2.9340592603415416, min: 2.8174276287988183, max: 2.9598044133754144}
mean_opening_deg: {mean: 55.14850574795488, sd: 7.584377287270297, median: 58.22109061696628, min: 32.74127506993673, max: 64.20022569307254}
