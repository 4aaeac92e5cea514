# post-evaluation of results/experiment_c_powered/collective/run_2/best.txt
config: "runs/replication/replication/experiment_c/collective/run_2/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 3.658013091895413, sd: 5.77736730495487, median: 0.028934223169538364, min: 0.0100723697854367, max: 27.117557294901722}
foraged: {mean: 3.62, sd: 5.757349277842255, median: 0, min: 0, max: 27}
bootstrap_cluster: {mean: 0.023645880520907915, sd: 0.005476726537516728, median: 0.02386179429450965, min: 0.007327343602293431, max: 0.033975195508782426}
bootstrap_nest: {mean: 0.014367211374506118, sd: 0.01901501106941769, median: 0.005031682348989213, min: 0, max: 0.0872152090252915}
clusters_depleted: {mean: 0.32, sd: 0.583960701597377, median: 0, min: 0, max: 2}
nest_distance: {mean: 39.93636485210154, sd: 13.086263459504154, median: 39.50165190913745, min: 15.208072718670227, max: 77.97872713483508}
carrying: {mean: 0.0349354, sd: 0.04460850721555252, median: 0.01579, min: 0, max: 0.19904}
