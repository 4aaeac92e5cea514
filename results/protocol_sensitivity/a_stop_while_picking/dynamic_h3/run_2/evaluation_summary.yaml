# post-evaluation of results/experiment_a_powered/dynamic_h3/run_2/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008668242835644052, sd: 0.0028890255956906703, median: 0.008923954934599333, min: 0.00147065010521093, max: 0.01315540551516597}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008668242835644052, sd: 0.0028890255956906703, median: 0.008923954934599333, min: 0.00147065010521093, max: 0.01315540551516597}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.6021196181121053, sd: 0.5090046891193267, median: 1.644994912865644, min: 0.6636048666439996, max: 2.3848438053181598}
mean_opening_deg: {mean: 89.9881154399162, sd: 0.004211080082079992, median: 89.98767369662124, min: 89.97905326332248, max: 89.99474703868928}
