# post-evaluation of results/experiment_a_powered/genome_h6/run_4/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.44611465346881, sd: 4.323392213899464, median: 21.00712996874131, min: 10.00099330671538, max: 30.00953381133891}
preys: {mean: 20.44, sd: 4.321241871630343, median: 21, min: 10, max: 30}
bootstrap: {mean: 0.0062286534688173936, sd: 0.0025661466953094615, median: 0.006849730911179765, min: -0.004288892978743693, max: 0.010133003217657187}
collision_penalty: {mean: 0.00011399999999999997, sd: 9.884555854687881e-05, median: 9.05e-05, min: 0, max: 0.00043}
collision_steps: {mean: 114, sd: 98.8455585468788, median: 90.5, min: 0, max: 430}
mean_range: {mean: 1.8295846677347714, sd: 6.694896738718451e-16, median: 1.829584667734772, min: 1.829584667734772, max: 1.829584667734772}
mean_opening_deg: {mean: 81.05404528186754, sd: 1.1425957100746156e-13, median: 81.05404528186743, min: 81.05404528186743, max: 81.05404528186743}
