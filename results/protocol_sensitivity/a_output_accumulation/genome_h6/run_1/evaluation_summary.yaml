# post-evaluation of results/experiment_a_powered/genome_h6/run_1/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.986054820422368, sd: 5.080531925578777, median: 21.00671332345524, min: 4.994444510410394, max: 29.008607407165616}
preys: {mean: 19.98, sd: 5.077142280591882, median: 21, min: 5, max: 29}
bootstrap: {mean: 0.006054900422373034, sd: 0.003962257631677862, median: 0.007674142295389657, min: -0.008411367932179862, max: 0.009365717967140658}
collision_penalty: {mean: 8e-08, sd: 7.999999999999993e-07, median: 0, min: 0, max: 8e-06}
collision_steps: {mean: 0.08, sd: 0.7999999999999998, median: 0, min: 0, max: 8}
mean_range: {mean: 2.4449523256672028, sd: 2.2316322462394834e-15, median: 2.444952325667205, min: 2.444952325667205, max: 2.444952325667205}
mean_opening_deg: {mean: 28.59945166437124, sd: 3.5706115939831735e-14, median: 28.599451664371205, min: 28.599451664371205, max: 28.599451664371205}
