# post-evaluation of results/experiment_c_powered/collective/run_1/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/collective/run_1/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 2.47706791115174, sd: 2.768690947731365, median: 2.05958806243932, min: 0.012285221539755828, max: 12.123079144910312}
foraged: {mean: 2.41, sd: 2.7343494046421117, median: 2, min: 0, max: 12}
bootstrap_cluster: {mean: 0.024601338812465626, sd: 0.0044306616445181765, median: 0.024539603166759884, min: 0.012285221539755828, max: 0.03481614743315718}
bootstrap_nest: {mean: 0.0424665723392737, sd: 0.04290998859727545, median: 0.036069775098972114, min: 0, max: 0.14010020488423863}
clusters_depleted: {mean: 0.06, sd: 0.23868325657594183, median: 0, min: 0, max: 1}
nest_distance: {mean: 29.5373846637332, sd: 3.966073694986035, median: 29.404916011545033, min: 19.389234759660088, max: 43.80190463429469}
carrying: {mean: 0.10704000000000002, sd: 0.10727892406001636, median: 0.09807, min: 0, max: 0.38216}
