# post-evaluation of results/experiment_a_powered/dynamic_h3/run_8/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_8/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 9.598988232717932, sd: 4.109247752449792, median: 9.009745839826433, min: 0.01171716609833215, max: 22.007964407906822}
preys: {mean: 9.59, sd: 4.109842829209905, median: 9, min: 0, max: 22}
bootstrap: {mean: 0.00908040271793376, sd: 0.0018498820908140537, median: 0.00959790173520263, min: 0.00023912418613070027, max: 0.01171716609833215}
collision_penalty: {mean: 9.217000000000001e-05, sd: 0.00017506276248271873, median: 8.5e-06, min: 0, max: 0.0009699999999999999}
collision_steps: {mean: 92.17, sd: 175.06276248271877, median: 8.5, min: 0, max: 970}
mean_range: {mean: 2.9999758061016695, sd: 7.3251272335277e-05, median: 2.9999989595576633, min: 2.999499172623256, max: 2.9999993676075105}
mean_opening_deg: {mean: 89.62282789776074, sd: 0.15667581485795204, median: 89.62958399420023, min: 88.76095449920443, max: 89.95639419387297}
