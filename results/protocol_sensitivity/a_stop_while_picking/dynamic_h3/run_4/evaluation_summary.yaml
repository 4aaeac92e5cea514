# post-evaluation of results/experiment_a_powered/dynamic_h3/run_4/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008503816333559093, sd: 0.003187659219689954, median: 0.009029599298818742, min: -0.0010252447032258393, max: 0.013462555528808753}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008503816333559093, sd: 0.003187659219689954, median: 0.009029599298818742, min: -0.0010252447032258393, max: 0.013462555528808753}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.157773428691208, sd: 0.6102359770661587, median: 0.9160726303004283, min: 0.40068320789396905, max: 2.8137201514739365}
mean_opening_deg: {mean: 75.08718457795548, sd: 4.777600779076319, median: 74.04214061186079, min: 66.31061607409704, max: 83.58962793370536}
