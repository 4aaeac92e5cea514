# post-evaluation of results/experiment_c_powered/ideal/run_2/best.txt
config: "runs/replication/replication/experiment_c/ideal/run_2/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 27.96069729251708, sd: 6.798107364264993, median: 28.14432041772536, min: 15.143211805443125, max: 47.180178191312194}
foraged: {mean: 27.8, sd: 6.789772463124969, median: 28, min: 15, max: 47}
bootstrap_cluster: {mean: 0.023180188398592448, sd: 0.001550734460820593, median: 0.02342983053550718, min: 0.019035557586999305, max: 0.026297843936408605}
bootstrap_nest: {mean: 0.1375171041184876, sd: 0.011602428270225831, median: 0.13748209914085566, min: 0.10672271856095604, max: 0.17062721787779522}
clusters_depleted: {mean: 2.8, sd: 0.9211323729436767, median: 3, min: 1, max: 5}
nest_distance: {mean: 27.85401349799702, sd: 4.520312712422668, median: 28.16870224813072, min: 18.06564398517667, max: 37.05403307712184}
carrying: {mean: 0.3610559999999999, sd: 0.027131315389185885, median: 0.36135, min: 0.29194, max: 0.42042}
