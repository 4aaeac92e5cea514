# post-evaluation of results/experiment_a_powered/genome_h6/run_1/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.655331696863787, sd: 5.228680661778069, median: 21.00676899456401, min: 6.991107611561981, max: 30.009253054150488}
preys: {mean: 20.65, sd: 5.224988521566822, median: 21, min: 7, max: 30}
bootstrap: {mean: 0.005331896863771537, sd: 0.004223116788533871, median: 0.006968881586753382, min: -0.008892388438018635, max: 0.009323251871186804}
collision_penalty: {mean: 2e-07, sd: 1.9999999999999995e-06, median: 0, min: 0, max: 1.9999999999999998e-05}
collision_steps: {mean: 0.2, sd: 2, median: 0, min: 0, max: 20}
mean_range: {mean: 2.4449523256672028, sd: 2.2316322462394834e-15, median: 2.444952325667205, min: 2.444952325667205, max: 2.444952325667205}
mean_opening_deg: {mean: 28.59945166437124, sd: 3.5706115939831735e-14, median: 28.599451664371205, min: 28.599451664371205, max: 28.599451664371205}
