# post-evaluation of results/experiment_c_powered/onboard/run_3/best.txt
config: "runs/replication/replication/experiment_c/onboard/run_3/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 1.9603824073449985, sd: 3.4722438880707145, median: 0.03026805675919992, min: 0.01908698093718431, max: 13.10126584187946}
foraged: {mean: 1.92, sd: 3.4544072274312576, median: 0, min: 0, max: 13}
bootstrap_cluster: {mean: 0.029458217874726203, sd: 0.005129099065244851, median: 0.030090064828784333, min: 0.01908698093718431, max: 0.04054134812947538}
bootstrap_nest: {mean: 0.010924189470272738, sd: 0.018012451868236152, median: 0, min: 0, max: 0.0695470040976787}
clusters_depleted: {mean: 0.13, sd: 0.3379976689896309, median: 0, min: 0, max: 1}
nest_distance: {mean: 15.973017283822763, sd: 0.45693753854626484, median: 15.931306555088515, min: 15.024916104016178, max: 17.073085929518346}
carrying: {mean: 0.025305199999999996, sd: 0.04159201444527738, median: 0, min: 0, max: 0.16234}
