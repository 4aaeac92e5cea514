# post-evaluation of results/experiment_a_powered/dynamic_h3/run_18/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_18/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 25.945282655725922, sd: 6.989121359758676, median: 28.007077881829332, min: 7.994089023900849, max: 37.00980107231266}
preys: {mean: 25.94, sd: 6.984571742364911, median: 28, min: 8, max: 37}
bootstrap: {mean: 0.005285575725929332, sd: 0.00488714723299498, median: 0.007628900862213668, min: -0.011909911442901001, max: 0.009801072312664022}
collision_penalty: {mean: 2.92e-06, sd: 2.264289305854278e-05, median: 0, min: 0, max: 0.000213}
collision_steps: {mean: 2.92, sd: 22.642893058542843, median: 0, min: 0, max: 213}
mean_range: {mean: 1.8794436549517386, sd: 0.24218349971025896, median: 1.7727886932637158, min: 1.5847118488924103, max: 2.528993560348922}
mean_opening_deg: {mean: 37.27610832074942, sd: 9.279451715134675, median: 32.86616731303218, min: 28.180010469512936, max: 62.547897674551066}
