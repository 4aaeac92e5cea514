# post-evaluation of results/experiment_a_powered/dynamic_h3/run_1/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.087375845448683, sd: 3.3286743729919, median: 22.00886146959766, min: 9.992462298474004, max: 29.009419932243144}
preys: {mean: 22.08, sd: 3.326295600851257, median: 22, min: 10, max: 29}
bootstrap: {mean: 0.007380015448673855, sd: 0.0033208043613442858, median: 0.008390022195272007, min: -0.009094832581414936, max: 0.009419932243144814}
collision_penalty: {mean: 4.169999999999999e-06, sd: 1.59519828728518e-05, median: 0, min: 0, max: 0.00013}
collision_steps: {mean: 4.17, sd: 15.95198287285184, median: 0, min: 0, max: 130}
mean_range: {mean: 2.99261854793783, sd: 0.0015243813839821792, median: 2.992605109774647, min: 2.985166099477489, max: 2.996482138328051}
mean_opening_deg: {mean: 48.83742033405409, sd: 5.821210601232077, median: 48.01438421189654, min: 38.24167427124247, max: 72.57439649705246}
