# post-evaluation of results/experiment_a_powered/fixed_h6/run_1/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.10818585459076, sd: 3.678753467778676, median: 21.508037005207747, min: 12.994605605358691, max: 32.009727967510216}
preys: {mean: 22.1, sd: 3.6776694420859144, median: 21.5, min: 13, max: 32}
bootstrap: {mean: 0.008197814590764484, sd: 0.0019115961376891485, median: 0.008638672977870639, min: -0.005394394641308733, max: 0.009973984074582576}
collision_penalty: {mean: 1.1959999999999997e-05, sd: 2.9465240607203693e-05, median: 0, min: 0, max: 0.000145}
collision_steps: {mean: 11.96, sd: 29.46524060720363, median: 0, min: 0, max: 145}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
