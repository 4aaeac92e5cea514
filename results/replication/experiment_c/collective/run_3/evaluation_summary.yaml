# post-evaluation of results/experiment_c_powered/collective/run_3/best.txt
config: "runs/replication/replication/experiment_c/collective/run_3/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 2.47831583587835, sd: 4.04829468075572, median: 0.031819693921793665, min: 0.01351300246507755, max: 14.162487656181154}
foraged: {mean: 2.42, sd: 4.005501267512019, median: 0, min: 0, max: 14}
bootstrap_cluster: {mean: 0.023096886055748583, sd: 0.003864537376135706, median: 0.022934160002942905, min: 0.01351300246507755, max: 0.032067608994353236}
bootstrap_nest: {mean: 0.035218949822600806, sd: 0.046280573358931584, median: 0.009336688544768284, min: 0, max: 0.1849402493005248}
clusters_depleted: {mean: 0.25, sd: 0.4351941398892446, median: 0, min: 0, max: 1}
nest_distance: {mean: 36.94349822383921, sd: 7.554891326593073, median: 39.855737701954, min: 18.765098405682963, max: 47.698119895404595}
carrying: {mean: 0.08962439999999998, sd: 0.11330763051074536, median: 0.037309999999999996, min: 0, max: 0.44966}
