# post-evaluation of results/experiment_c_powered/ideal/run_2/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/ideal/run_2/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 26.80746633891559, sd: 6.037337350452408, median: 27.1631482419217, min: 14.134310314258805, max: 39.17765265704666}
foraged: {mean: 26.65, sd: 6.029179886270612, median: 27, min: 14, max: 39}
bootstrap_cluster: {mean: 0.023820979057442262, sd: 0.001569626721231403, median: 0.023721076121258816, min: 0.019330991256741474, max: 0.027616932537328193}
bootstrap_nest: {mean: 0.13364535985814585, sd: 0.014112477885235081, median: 0.13319217668727543, min: 0.09584963548082039, max: 0.18148702244795792}
clusters_depleted: {mean: 2.64, sd: 0.8470984344075703, median: 3, min: 1, max: 5}
nest_distance: {mean: 27.848358393902057, sd: 4.45514636942242, median: 27.905534099224397, min: 19.4431265545594, max: 38.45027196863608}
carrying: {mean: 0.345025, sd: 0.03187116760086496, median: 0.34531, min: 0.23604, max: 0.43272}
