# post-evaluation of results/experiment_a_powered/genome_h6/run_14/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_14/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.83558593654905, sd: 5.783015908884519, median: 21.006324617221008, min: 4.991935513331462, max: 29.01007018810059}
preys: {mean: 19.83, sd: 5.778845084015534, median: 21, min: 5, max: 29}
bootstrap: {mean: 0.005589876549045278, sd: 0.004663866266977467, median: 0.007661872081745274, min: -0.008418344333812729, max: 0.010070188100588613}
collision_penalty: {mean: 3.9399999999999995e-06, sd: 1.4683062460955589e-05, median: 0, min: 0, max: 8.599999999999999e-05}
collision_steps: {mean: 3.94, sd: 14.683062460955593, median: 0, min: 0, max: 86}
mean_range: {mean: 2.334715474074962, sd: 4.01693804323107e-15, median: 2.334715474074966, min: 2.334715474074966, max: 2.334715474074966}
mean_opening_deg: {mean: 46.476171649099314, sd: 6.427100869169712e-14, median: 46.47617164909925, min: 46.47617164909925, max: 46.47617164909925}
