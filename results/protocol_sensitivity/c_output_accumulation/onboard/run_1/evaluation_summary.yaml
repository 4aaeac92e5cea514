# post-evaluation of results/experiment_c_powered/onboard/run_1/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/onboard/run_1/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 2.4297774170837907, sd: 3.883901861971203, median: 0.02989584021877774, min: 0.01602275778451927, max: 15.10590111973202}
foraged: {mean: 2.39, sd: 3.8635698152319846, median: 0, min: 0, max: 15}
bootstrap_cluster: {mean: 0.026954237212339062, sd: 0.004783827319863373, median: 0.027625668114779157, min: 0.01602275778451927, max: 0.036473399643930114}
bootstrap_nest: {mean: 0.012823179871451894, sd: 0.018792732255170808, median: 0, min: 0, max: 0.07478748067718358}
clusters_depleted: {mean: 0.08, sd: 0.27265992434429087, median: 0, min: 0, max: 1}
nest_distance: {mean: 26.99686445073249, sd: 7.461140652696545, median: 24.483145735498766, min: 20.529312403397217, max: 67.50076048651736}
carrying: {mean: 0.030694000000000003, sd: 0.04475549173457981, median: 0, min: 0, max: 0.17464}
