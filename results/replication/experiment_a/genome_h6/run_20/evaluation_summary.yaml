# post-evaluation of results/experiment_a_powered/genome_h6/run_20/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_20/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.615121555892973, sd: 7.056553203473533, median: 21.508053764127368, min: 5.991261067091785, max: 37.00961407422932}
preys: {mean: 19.61, sd: 7.052322491580524, median: 21.5, min: 6, max: 37}
bootstrap: {mean: 0.005122655892973972, sd: 0.005151851779655632, median: 0.007482515973840901, min: -0.008738932908214887, max: 0.010858053016085762}
collision_penalty: {mean: 1.1e-06, sd: 5.967081414398547e-06, median: 0, min: 0, max: 4.8e-05}
collision_steps: {mean: 1.1, sd: 5.96708141439855, median: 0, min: 0, max: 48}
mean_range: {mean: 2.067043675510774, sd: 0, median: 2.067043675510774, min: 2.067043675510774, max: 2.067043675510774}
mean_opening_deg: {mean: 46.594269722931124, sd: 3.5706115939831735e-14, median: 46.59426972293109, min: 46.59426972293109, max: 46.59426972293109}
