# post-evaluation of results/experiment_a_powered/genome_h6/run_6/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.93593097942538, sd: 5.086845929160934, median: 24.007537529816354, min: 3.9942122034559846, max: 33.009456667535744}
preys: {mean: 22.93, sd: 5.083653740523183, median: 24, min: 4, max: 33}
bootstrap: {mean: 0.005931559425376063, sd: 0.0036118600383102926, median: 0.007474182497195232, min: -0.007960604367084317, max: 0.009914130639770733}
collision_penalty: {mean: 5.8e-07, sd: 5.800000000000008e-06, median: 0, min: 0, max: 5.8e-05}
collision_steps: {mean: 0.58, sd: 5.80000000000001, median: 0, min: 0, max: 58}
mean_range: {mean: 2.1120389143342773, sd: 1.3389793477436902e-15, median: 2.112038914334276, min: 2.112038914334276, max: 2.112038914334276}
mean_opening_deg: {mean: 47.11659431503361, sd: 7.855345506762982e-14, median: 47.11659431503369, min: 47.11659431503369, max: 47.11659431503369}
