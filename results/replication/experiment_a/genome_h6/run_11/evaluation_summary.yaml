# post-evaluation of results/experiment_a_powered/genome_h6/run_11/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_11/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.11657763257887, sd: 4.308161345316342, median: 22.00828233388829, min: 9.996288549569252, max: 36.00913579556826}
preys: {mean: 22.11, sd: 4.306197084822446, median: 22, min: 10, max: 36}
bootstrap: {mean: 0.006577632578866914, sd: 0.002550598667331259, median: 0.007427783527384543, min: -0.003711450430748383, max: 0.009502475209424977}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 19.524192834701307, sd: 2.856489275186539e-14, median: 19.524192834701278, min: 19.524192834701278, max: 19.524192834701278}
