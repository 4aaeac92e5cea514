# post-evaluation of results/experiment_c_powered/onboard/run_3/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/onboard/run_3/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 2.0187656666474023, sd: 3.3325319128747823, median: 0.03045466957119921, min: 0.01746071126044185, max: 11.077683911061419}
foraged: {mean: 1.98, sd: 3.318086341507248, median: 0, min: 0, max: 11}
bootstrap_cluster: {mean: 0.029525488928181506, sd: 0.005448428284913525, median: 0.029646508476154798, min: 0.01746071126044185, max: 0.041387085291882626}
bootstrap_nest: {mean: 0.009240177719220175, sd: 0.014039165875710347, median: 0, min: 0, max: 0.05595746075255362}
clusters_depleted: {mean: 0.12, sd: 0.3265986323710906, median: 0, min: 0, max: 1}
nest_distance: {mean: 17.404810546440448, sd: 0.4144493955465821, median: 17.361993301618035, min: 16.651263971799484, max: 18.38951623729987}
carrying: {mean: 0.0218012, sd: 0.03327638381431456, median: 0, min: 0, max: 0.12926}
