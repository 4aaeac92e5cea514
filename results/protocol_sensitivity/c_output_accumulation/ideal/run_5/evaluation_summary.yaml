# post-evaluation of results/experiment_c_powered/ideal/run_5/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/ideal/run_5/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 27.62284295452353, sd: 7.650509884916462, median: 26.168173744873496, min: 10.124979639312373, max: 47.193575332407775}
foraged: {mean: 27.45, sd: 7.640105504586445, median: 26, min: 10, max: 47}
bootstrap_cluster: {mean: 0.021928341624289693, sd: 0.0019871367733872995, median: 0.021992488468828487, min: 0.01721918333136727, max: 0.026707706640104686}
bootstrap_nest: {mean: 0.15091461289923486, sd: 0.0184687137245446, median: 0.15103426082993077, min: 0.10369237856917693, max: 0.1893994319104902}
clusters_depleted: {mean: 2.9, sd: 0.8348471099367222, median: 3, min: 1, max: 5}
nest_distance: {mean: 26.83519013449006, sd: 4.761562284658114, median: 26.673042422272133, min: 17.797534906164387, max: 38.33604605014954}
carrying: {mean: 0.3990912000000001, sd: 0.0468858192961444, median: 0.39965, min: 0.29584, max: 0.51896}
