# post-evaluation of results/experiment_c_powered/collective/run_5/best.txt
config: "runs/replication/replication/experiment_c/collective/run_5/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 1.6384374866460774, sd: 3.814827581502147, median: 0.02935291617227955, min: 0.01571190550182713, max: 15.106750546986454}
foraged: {mean: 1.6, sd: 3.795265524840176, median: 0, min: 0, max: 15}
bootstrap_cluster: {mean: 0.02642064819504757, sd: 0.004841235842756821, median: 0.026347427822430398, min: 0.01571190550182713, max: 0.03756032157739425}
bootstrap_nest: {mean: 0.01201683845102979, sd: 0.02340466815321778, median: 0, min: 0, max: 0.10043790438324673}
clusters_depleted: {mean: 0.14, sd: 0.3765875486765088, median: 0, min: 0, max: 2}
nest_distance: {mean: 18.910532366932976, sd: 5.641020985245912, median: 17.518713592383655, min: 11.328630455524586, max: 42.62509081844451}
carrying: {mean: 0.0342326, sd: 0.06796066073334726, median: 0, min: 0, max: 0.29748}
