# post-evaluation of results/experiment_c_powered/collective/run_4/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/collective/run_4/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 1.828114244841087, sd: 3.8693538395981477, median: 0.006743712341969211, min: 0.004433876847394047, max: 18.108098195289518}
foraged: {mean: 1.81, sd: 3.844699880578091, median: 0, min: 0, max: 18}
bootstrap_cluster: {mean: 0.007698042304591379, sd: 0.003958790040787586, median: 0.0064737725152668145, min: 0.004433876847394047, max: 0.023563856161267903}
bootstrap_nest: {mean: 0.010416202536495656, sd: 0.021984242900537732, median: 0, min: 0, max: 0.10609671117299063}
clusters_depleted: {mean: 0.1, sd: 0.3333333333333332, median: 0, min: 0, max: 2}
nest_distance: {mean: 171.80301292468093, sd: 36.271417857701834, median: 187.64316720443776, min: 35.45280291005299, max: 200.82335039768518}
carrying: {mean: 0.025707400000000002, sd: 0.05249098120937761, median: 0, min: 0, max: 0.2515}
