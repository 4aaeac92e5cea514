# post-evaluation of results/experiment_c_powered/ideal/run_5/best.txt
config: "runs/replication/replication/experiment_c/ideal/run_5/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 27.083584836283553, sd: 7.0672385332398315, median: 25.680913057902796, min: 12.14287303151769, max: 44.19863339668807}
foraged: {mean: 26.91, sd: 7.0583355693889365, median: 25.5, min: 12, max: 44}
bootstrap_cluster: {mean: 0.02181580998216416, sd: 0.0020326498931572596, median: 0.021491524939182344, min: 0.01793852106286926, max: 0.026329581834462497}
bootstrap_nest: {mean: 0.15176902630139122, sd: 0.017035207837893723, median: 0.15182534321700222, min: 0.10434092896300164, max: 0.193594292916462}
clusters_depleted: {mean: 2.79, sd: 0.8680059581790572, median: 3, min: 1, max: 5}
nest_distance: {mean: 26.555389042461655, sd: 4.4495871159738245, median: 27.19269665691673, min: 17.449466195819507, max: 37.78251828316333}
carrying: {mean: 0.4019400000000001, sd: 0.04583048890347247, median: 0.40974, min: 0.26624, max: 0.51268}
