# post-evaluation of results/experiment_c_powered/ideal/run_4/best.txt
config: "runs/replication/replication/experiment_c/ideal/run_4/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 22.99781150715911, sd: 5.831778879677926, median: 23.1599314432438, min: 11.117759013883543, max: 40.16314114215166}
foraged: {mean: 22.84, sd: 5.823532892801015, median: 23, min: 11, max: 40}
bootstrap_cluster: {mean: 0.023571935731552675, sd: 0.002002265807499792, median: 0.023443392275410486, min: 0.01923248407888511, max: 0.028163997817814375}
bootstrap_nest: {mean: 0.1342395714275627, sd: 0.01688790070686976, median: 0.133757152337524, min: 0.0963159910188302, max: 0.20148888730519093}
clusters_depleted: {mean: 2.28, sd: 0.725857208319024, median: 2, min: 1, max: 4}
nest_distance: {mean: 29.755448895825907, sd: 5.237534751797309, median: 29.062671853262692, min: 18.36595791808299, max: 46.540522400882935}
carrying: {mean: 0.3506389999999999, sd: 0.03854502489873944, median: 0.34953999999999996, min: 0.27182, max: 0.48952}
