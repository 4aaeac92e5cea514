# post-evaluation of results/experiment_a_powered/dynamic_h3/run_5/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.007636938013292699, sd: 0.003148091431831244, median: 0.008016570790198744, min: -1.6875336360318677e-05, max: 0.013311990447366993}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.007636938013292699, sd: 0.003148091431831244, median: 0.008016570790198744, min: -1.6875336360318677e-05, max: 0.013311990447366993}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.6904440365342617, sd: 0.3633491161373171, median: 2.893330952758199, min: 1.4950287440980734, max: 2.985702981991168}
mean_opening_deg: {mean: 60.30154509050054, sd: 23.938899650464027, median: 70.07279965685933, min: 8.093113183757847, max: 85.36469381980065}
