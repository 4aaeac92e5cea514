# post-evaluation of results/experiment_a_powered/genome_h6/run_4/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008503816333559093, sd: 0.003187659219689954, median: 0.009029599298818742, min: -0.0010252447032258393, max: 0.013462555528808753}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008503816333559093, sd: 0.003187659219689954, median: 0.009029599298818742, min: -0.0010252447032258393, max: 0.013462555528808753}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.8295846677347714, sd: 6.694896738718451e-16, median: 1.829584667734772, min: 1.829584667734772, max: 1.829584667734772}
mean_opening_deg: {mean: 81.05404528186754, sd: 1.1425957100746156e-13, median: 81.05404528186743, min: 81.05404528186743, max: 81.05404528186743}
