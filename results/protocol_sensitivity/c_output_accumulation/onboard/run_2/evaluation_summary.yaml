# post-evaluation of results/experiment_c_powered/onboard/run_2/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/onboard/run_2/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 0.7603483586651768, sd: 1.1024741815736738, median: 0.026949306586350544, min: 0.011988796243887505, max: 6.084326941899995}
foraged: {mean: 0.73, sd: 1.090408134135975, median: 0, min: 0, max: 6}
bootstrap_cluster: {mean: 0.022536304664932744, sd: 0.005226320707008425, median: 0.022354041368308333, min: 0.011639959942700345, max: 0.03408633003598515}
bootstrap_nest: {mean: 0.007812054000244021, sd: 0.01196129541619509, median: 0.00011728924903352481, min: 0, max: 0.0619359444871893}
clusters_depleted: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
nest_distance: {mean: 51.044706329897245, sd: 14.530314672618228, median: 48.09713159823221, min: 29.697699167086803, max: 107.82460132562038}
carrying: {mean: 0.020437200000000003, sd: 0.03069400125908854, median: 0.00034, min: 0, max: 0.14574}
