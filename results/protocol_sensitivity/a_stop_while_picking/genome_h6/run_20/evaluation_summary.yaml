# post-evaluation of results/experiment_a_powered/genome_h6/run_20/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_20/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00845866668051057, sd: 0.0029208186999048124, median: 0.008786357391385358, min: 0.0003733064505434112, max: 0.013468507777772162}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00845866668051057, sd: 0.0029208186999048124, median: 0.008786357391385358, min: 0.0003733064505434112, max: 0.013468507777772162}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.067043675510774, sd: 0, median: 2.067043675510774, min: 2.067043675510774, max: 2.067043675510774}
mean_opening_deg: {mean: 46.594269722931124, sd: 3.5706115939831735e-14, median: 46.59426972293109, min: 46.59426972293109, max: 46.59426972293109}
