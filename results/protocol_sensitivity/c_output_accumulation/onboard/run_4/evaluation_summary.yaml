# post-evaluation of results/experiment_c_powered/onboard/run_4/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/onboard/run_4/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 0.6372457971228599, sd: 1.662513072918809, median: 0.029418099516410796, min: 0.01986894668073268, max: 9.092327266569809}
foraged: {mean: 0.6, sd: 1.645317813393725, median: 0, min: 0, max: 9}
bootstrap_cluster: {mean: 0.029375822008908425, sd: 0.0043359370544122965, median: 0.029351519628036407, min: 0.01986894668073268, max: 0.03932558441810046}
bootstrap_nest: {mean: 0.007869975113951318, sd: 0.018893537358235696, median: 0, min: 0, max: 0.07972176093532664}
clusters_depleted: {mean: 0.05, sd: 0.21904291355759034, median: 0, min: 0, max: 1}
nest_distance: {mean: 15.057864687311286, sd: 0.391629960368845, median: 15.026004958491837, min: 13.307214060839224, max: 16.722446402265756}
carrying: {mean: 0.0184574, sd: 0.044312114827036266, median: 0, min: 0, max: 0.1807}
