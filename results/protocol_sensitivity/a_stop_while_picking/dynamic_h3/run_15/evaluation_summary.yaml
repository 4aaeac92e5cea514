# post-evaluation of results/experiment_a_powered/dynamic_h3/run_15/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_15/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008148303016208384, sd: 0.0031018236894628545, median: 0.008567928719689899, min: -0.002320374368744976, max: 0.01340817398381499}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008148303016208384, sd: 0.0031018236894628545, median: 0.008567928719689899, min: -0.002320374368744976, max: 0.01340817398381499}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.9993291062371226, sd: 0.0003549792484169002, median: 2.9993079937262905, min: 2.9987639001174666, max: 2.99988103330063}
mean_opening_deg: {mean: 64.64937412898996, sd: 20.50548797333596, median: 74.58092566801665, min: 14.664563059249575, max: 83.88414945594693}
