# post-evaluation of results/experiment_c_powered/onboard/run_5/best.txt
config: "runs/replication/replication/experiment_c/onboard/run_5/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 1.965098593609826, sd: 3.56951050274247, median: 0.04072285096924108, min: 0.014823615096791172, max: 17.105078325023907}
foraged: {mean: 1.92, sd: 3.555277766926237, median: 0, min: 0, max: 17}
bootstrap_cluster: {mean: 0.02411111501050645, sd: 0.004450860905533997, median: 0.024069341668529774, min: 0.014823615096791172, max: 0.03460823577412406}
bootstrap_nest: {mean: 0.020987478599319567, sd: 0.020125935106762208, median: 0.018082329992954504, min: 0, max: 0.0741776474889157}
clusters_depleted: {mean: 0.08, sd: 0.2726599243442908, median: 0, min: 0, max: 1}
nest_distance: {mean: 35.513108083922276, sd: 3.846724458100576, median: 35.53963293917033, min: 25.274356793737017, max: 45.32509041612506}
carrying: {mean: 0.0582872, sd: 0.05308282512634328, median: 0.05154, min: 0, max: 0.18666}
