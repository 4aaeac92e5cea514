# post-evaluation of results/experiment_a_powered/dynamic_h3/run_7/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_7/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.287150504741803, sd: 4.185324495793415, median: 24.007258078332526, min: 9.989845751440262, max: 33.00953252018536}
preys: {mean: 23.28, sd: 4.182889629976586, median: 24, min: 10, max: 33}
bootstrap: {mean: 0.00715140474180111, sd: 0.0032511528350987772, median: 0.007972359756833775, min: -0.010154248559737428, max: 0.010063873409973941}
collision_penalty: {mean: 9e-07, sd: 6.5219133339345714e-06, median: 0, min: 0, max: 5.6e-05}
collision_steps: {mean: 0.9, sd: 6.521913333934579, median: 0, min: 0, max: 56}
mean_range: {mean: 2.584481021791, sd: 0.055993703055711816, median: 2.5825922374163377, min: 2.465390982926003, max: 2.8086039903569806}
mean_opening_deg: {mean: 48.55845007055057, sd: 3.313494610397699, median: 47.894927175031356, min: 44.031007299788186, max: 65.83998990562769}
