# post-evaluation of results/experiment_c_powered/collective/run_1/best.txt
config: "runs/replication/replication/experiment_c/collective/run_1/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 3.3673872898948813, sd: 4.4794980400528175, median: 0.03857546107266881, min: 0.015338374244690095, max: 15.14992253567111}
foraged: {mean: 3.31, sd: 4.44425630914939, median: 0, min: 0, max: 15}
bootstrap_cluster: {mean: 0.024804624919852757, sd: 0.003961245295055998, median: 0.025634603228270547, min: 0.014064841513448294, max: 0.035467684109268975}
bootstrap_nest: {mean: 0.03258266497502726, sd: 0.03754397253474681, median: 0.01418539825926683, min: 0, max: 0.12915368700958704}
clusters_depleted: {mean: 0.22, sd: 0.4163331998932268, median: 0, min: 0, max: 1}
nest_distance: {mean: 30.431726319672222, sd: 7.008776175802944, median: 31.01518909926451, min: 16.15627828516595, max: 44.831680241501395}
carrying: {mean: 0.0812098, sd: 0.0911198504133624, median: 0.0443, min: 0, max: 0.30852}
