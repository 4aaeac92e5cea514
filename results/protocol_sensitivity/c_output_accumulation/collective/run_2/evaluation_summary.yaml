# post-evaluation of results/experiment_c_powered/collective/run_2/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/collective/run_2/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 3.759801722406248, sd: 5.23410720336429, median: 0.03383460133688169, min: 0.013220607652866723, max: 19.077789311798156}
foraged: {mean: 3.72, sd: 5.214742117644494, median: 0, min: 0, max: 19}
bootstrap_cluster: {mean: 0.02429054929433488, sd: 0.004677664863795203, median: 0.02379816375668945, min: 0.013220607652866723, max: 0.03403863425156087}
bootstrap_nest: {mean: 0.015511173111913095, sd: 0.018590274850843757, median: 0.007346470344989631, min: 0, max: 0.08247255112387494}
clusters_depleted: {mean: 0.31, sd: 0.5630903187506485, median: 0, min: 0, max: 2}
nest_distance: {mean: 38.836090211401014, sd: 12.28764263565233, median: 37.36842515844951, min: 17.641988390248788, max: 69.76022393740466}
carrying: {mean: 0.03831059999999999, sd: 0.044698845528218664, median: 0.022510000000000002, min: 0, max: 0.20342}
