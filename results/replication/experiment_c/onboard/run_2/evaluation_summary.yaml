# post-evaluation of results/experiment_c_powered/onboard/run_2/best.txt
config: "runs/replication/replication/experiment_c/onboard/run_2/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 2.0448784058698966, sd: 3.6655137339400667, median: 0.026335274570138026, min: 0.010617252693631984, max: 14.103765419609605}
foraged: {mean: 2.01, sd: 3.647318095934231, median: 0, min: 0, max: 14}
bootstrap_cluster: {mean: 0.024302757511005572, sd: 0.005254219978835309, median: 0.02528434360603169, min: 0.010617252693631984, max: 0.03494204161896505}
bootstrap_nest: {mean: 0.010575648358890926, sd: 0.017100227025471194, median: 0, min: 0, max: 0.07300667381848586}
clusters_depleted: {mean: 0.12, sd: 0.3265986323710906, median: 0, min: 0, max: 1}
nest_distance: {mean: 36.00250609745724, sd: 8.946133229856931, median: 37.428431047249575, min: 14.258402786404218, max: 57.538376064447405}
carrying: {mean: 0.025788999999999996, sd: 0.04088889477794205, median: 0, min: 0, max: 0.17348}
