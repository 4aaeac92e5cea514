# post-evaluation of results/experiment_c_powered/ideal/run_3/best.txt
config: "runs/replication/replication/experiment_c/ideal/run_3/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 24.241694037587116, sd: 6.666861214498474, median: 23.17664420340455, min: 10.122733009194937, max: 46.20755288510257}
foraged: {mean: 24.07, sd: 6.656439124500562, median: 23, min: 10, max: 46}
bootstrap_cluster: {mean: 0.021792810688327474, sd: 0.0021291126784521194, median: 0.021666447371569628, min: 0.014922646973047134, max: 0.02613645100723569}
bootstrap_nest: {mean: 0.14990122689878396, sd: 0.017749736373886698, median: 0.14993990707014362, min: 0.10368217646077396, max: 0.18411406974438468}
clusters_depleted: {mean: 2.48, sd: 0.8930709700666339, median: 2, min: 1, max: 5}
nest_distance: {mean: 25.38450184091576, sd: 5.19717323508609, median: 25.7159684271371, min: 14.095554742338418, max: 42.52209913460114}
carrying: {mean: 0.4026592000000001, sd: 0.0440764510221396, median: 0.40303999999999995, min: 0.28602, max: 0.53142}
