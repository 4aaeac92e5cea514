# post-evaluation of results/experiment_a_powered/dynamic_h3/run_20/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_20/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00845866668051057, sd: 0.0029208186999048124, median: 0.008786357391385358, min: 0.0003733064505434112, max: 0.013468507777772162}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00845866668051057, sd: 0.0029208186999048124, median: 0.008786357391385358, min: 0.0003733064505434112, max: 0.013468507777772162}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.9820150888472967, sd: 0.027965874531662653, median: 2.993758056579498, min: 2.847588703290773, max: 2.9971472539206387}
mean_opening_deg: {mean: 19.983526431729814, sd: 6.061158459962744, median: 21.621223060128955, min: 6.559750587090144, max: 26.745745386460012}
