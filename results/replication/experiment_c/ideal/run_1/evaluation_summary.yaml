# post-evaluation of results/experiment_c_powered/ideal/run_1/best.txt
config: "runs/replication/replication/experiment_c/ideal/run_1/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 17.028066633145233, sd: 5.899143483893478, median: 17.150420442083387, min: 7.164462090988516, max: 35.18450129183478}
foraged: {mean: 16.88, sd: 5.890036099424624, median: 17, min: 7, max: 35}
bootstrap_cluster: {mean: 0.021213701630452983, sd: 0.002580437951688635, median: 0.02137450527804724, min: 0.014730514350830792, max: 0.0270500144052642}
bootstrap_nest: {mean: 0.12685293151477986, sd: 0.024012748106058232, median: 0.1254368347824227, min: 0.08149290450364875, max: 0.1898697181212934}
clusters_depleted: {mean: 1.79, sd: 0.7148497051899098, median: 2, min: 1, max: 3}
nest_distance: {mean: 31.491000845446187, sd: 6.542059888736546, median: 31.371511435193142, min: 17.523922581170197, max: 47.65147868909224}
carrying: {mean: 0.3547012, sd: 0.070887476338037, median: 0.34419999999999995, min: 0.20272, max: 0.54118}
