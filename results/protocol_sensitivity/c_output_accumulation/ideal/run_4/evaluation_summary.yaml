# post-evaluation of results/experiment_c_powered/ideal/run_4/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/ideal/run_4/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 23.068788624920856, sd: 6.0573515761992605, median: 23.155313147285618, min: 11.114457818824883, max: 43.16513557838537}
foraged: {mean: 22.91, sd: 6.048783165048801, median: 23, min: 11, max: 43}
bootstrap_cluster: {mean: 0.023518885108361864, sd: 0.0020821041817822698, median: 0.02325623013127403, min: 0.01900939419436668, max: 0.028605531202042934}
bootstrap_nest: {mean: 0.1352697398124959, sd: 0.01734229817788899, median: 0.13453054652631458, min: 0.09259266756481573, max: 0.17303108471183706}
clusters_depleted: {mean: 2.33, sd: 0.7661394761854375, median: 2, min: 1, max: 4}
nest_distance: {mean: 29.866450781163042, sd: 5.130514125025286, median: 29.109522824080486, min: 18.836573474196893, max: 45.1139099676703}
carrying: {mean: 0.3556669999999999, sd: 0.04342501595982563, median: 0.3563, min: 0.25968, max: 0.45878}
