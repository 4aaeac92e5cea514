# post-evaluation of results/experiment_c_powered/onboard/run_1/best.txt
config: "runs/replication/replication/experiment_c/onboard/run_1/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 2.812011134252702, sd: 3.931544285545661, median: 0.030844327905617357, min: 0.014249598584709044, max: 14.077728306128183}
foraged: {mean: 2.77, sd: 3.910242959203432, median: 0, min: 0, max: 14}
bootstrap_cluster: {mean: 0.026418218267976874, sd: 0.004797315272774216, median: 0.026833234144435475, min: 0.014249598584709044, max: 0.035116473799694514}
bootstrap_nest: {mean: 0.015592915984723888, sd: 0.01980216588742218, median: 0.001507493387399136, min: 0, max: 0.061187137038419145}
clusters_depleted: {mean: 0.06, sd: 0.2386832565759419, median: 0, min: 0, max: 1}
nest_distance: {mean: 30.039349485877338, sd: 7.433651781877358, median: 27.76422812354182, min: 22.710897159317913, max: 65.98613387666448}
carrying: {mean: 0.0378144, sd: 0.04723492921578485, median: 0.00363, min: 0, max: 0.15494}
