# post-evaluation of runs/replication/pilot_a_stop_while_picking/dynamic_h3/run_6/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/dynamic_h3/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 10.339462406395471, sd: 3.031867759298107, median: 11.00699968342953, min: 0.013932242650812339, max: 16.011248466887945}
preys: {mean: 10.33, sd: 3.0320010394177475, median: 11, min: 0, max: 16}
bootstrap: {mean: 0.009463276395469726, sd: 0.00141980570174448, median: 0.009569089671997245, min: 0.00446593409515984, max: 0.013932242650812339}
collision_penalty: {mean: 8.7e-07, sd: 2.7621357568725607e-06, median: 0, min: 0, max: 1.4e-05}
collision_steps: {mean: 0.87, sd: 2.762135756872554, median: 0, min: 0, max: 14}
mean_range: {mean: 2.676797630925192, sd: 0.10014359960483801, median: 2.6773343848717266, min: 2.3564130519138344, max: 2.93860476434093}
mean_opening_deg: {mean: 85.13587615628744, sd: 3.747256563890902, median: 86.59989705674255, min: 69.29474724493492, max: 88.34535751243932}
