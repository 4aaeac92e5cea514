# post-evaluation of results/experiment_a_powered/genome_h6/run_3/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.564487449028448, sd: 6.826704781152279, median: 23.004414768675304, min: 5.992075454173548, max: 35.00918175357017}
preys: {mean: 21.56, sd: 6.822896686299684, median: 23, min: 6, max: 35}
bootstrap: {mean: 0.0044874490284431984, sd: 0.004117140177782054, median: 0.005632415296457565, min: -0.010492628369341101, max: 0.009236159878743811}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.790543195662187, sd: 3.570611593983174e-15, median: 2.7905431956621833, min: 2.7905431956621833, max: 2.7905431956621833}
mean_opening_deg: {mean: 19.006990412529834, sd: 2.1423669563899043e-14, median: 19.006990412529856, min: 19.006990412529856, max: 19.006990412529856}
