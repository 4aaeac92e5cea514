# post-evaluation of results/experiment_c_powered/onboard/run_4/best.txt
config: "runs/replication/replication/experiment_c/onboard/run_4/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 0.666047365754392, sd: 2.1150555164895466, median: 0.029419879341706867, min: 0.019416598241015253, max: 13.128189241296095}
foraged: {mean: 0.63, sd: 2.09691933728284, median: 0, min: 0, max: 13}
bootstrap_cluster: {mean: 0.029465886467555942, sd: 0.00440530444625876, median: 0.029419879341706867, min: 0.019416598241015253, max: 0.03772532563596058}
bootstrap_nest: {mean: 0.006581479286836301, sd: 0.01793751485417288, median: 0, min: 0, max: 0.09509819926848959}
clusters_depleted: {mean: 0.07, sd: 0.2564323999762428, median: 0, min: 0, max: 1}
nest_distance: {mean: 15.33111229601577, sd: 0.3482529897484305, median: 15.343672596026238, min: 13.809615749619569, max: 15.916111690862921}
carrying: {mean: 0.0151462, sd: 0.040917750532580136, median: 0, min: 0, max: 0.21418}
