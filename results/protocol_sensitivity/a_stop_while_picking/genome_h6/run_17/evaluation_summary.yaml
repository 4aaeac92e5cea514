# post-evaluation of results/experiment_a_powered/genome_h6/run_17/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_17/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008350492814764788, sd: 0.0028881788458214614, median: 0.00877449624895789, min: 0.0010665458986947457, max: 0.013438929227194132}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008350492814764788, sd: 0.0028881788458214614, median: 0.00877449624895789, min: 0.0010665458986947457, max: 0.013438929227194132}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.1206372679388887, sd: 1.3389793477436902e-15, median: 2.1206372679388874, min: 2.1206372679388874, max: 2.1206372679388874}
mean_opening_deg: {mean: 18.185312069446567, sd: 2.1423669563899043e-14, median: 18.185312069446546, min: 18.185312069446546, max: 18.185312069446546}
