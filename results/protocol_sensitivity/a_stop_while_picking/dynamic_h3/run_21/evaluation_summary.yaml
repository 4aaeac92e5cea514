# post-evaluation of results/experiment_a_powered/dynamic_h3/run_21/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_21/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.0077989566238848285, sd: 0.003115871798800497, median: 0.00816394971381218, min: 0.00047042856195496125, max: 0.013268794836010707}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.0077989566238848285, sd: 0.003115871798800497, median: 0.00816394971381218, min: 0.00047042856195496125, max: 0.013268794836010707}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.2292107378245207, sd: 0.42555521893549514, median: 1.1449381586185736, min: 0.3562194115344351, max: 2.2962407434405496}
mean_opening_deg: {mean: 89.7523745244155, sd: 0.34431928694830893, median: 89.9334967520669, min: 87.95289580731811, max: 89.99454364467667}
