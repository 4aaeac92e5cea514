# post-evaluation of results/experiment_a_powered/dynamic_h3/run_12/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_12/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008154256364890325, sd: 0.002837472555831355, median: 0.008476530437879881, min: 0.0011397061155802644, max: 0.012951080502554347}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008154256364890325, sd: 0.002837472555831355, median: 0.008476530437879881, min: 0.0011397061155802644, max: 0.012951080502554347}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.27911146719523, sd: 0.4740353222791903, median: 2.3177005132440636, min: 1.0774900503537312, max: 2.9722750078830518}
mean_opening_deg: {mean: 52.39223587387316, sd: 10.709854675467426, median: 49.07185332456553, min: 39.54830711086629, max: 75.61114841360556}
