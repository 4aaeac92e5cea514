# post-evaluation of results/experiment_a_powered/dynamic_h3/run_3/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.70768562647707, sd: 3.1198175538883635, median: 21.00710536430406, min: 14.003129889646553, max: 30.00960168615408}
preys: {mean: 20.7, sd: 3.118857599710626, median: 21, min: 14, max: 30}
bootstrap: {mean: 0.007690406477074098, sd: 0.0014742979789668339, median: 0.007954793656702482, min: 0.001122811000524736, max: 0.009741933869456126}
collision_penalty: {mean: 4.78e-06, sd: 1.8756052221869483e-05, median: 0, min: 0, max: 0.000126}
collision_steps: {mean: 4.78, sd: 18.75605222186947, median: 0, min: 0, max: 126}
mean_range: {mean: 2.6546824574788515, sd: 0.028174412800590704, median: 2.652668747051624, min: 2.584617019071711, max: 2.713023185947341}
mean_opening_deg: {mean: 89.96589192461066, sd: 0.0028431398058102746, median: 89.96609831994209, min: 89.95666157966852, max: 89.9718251531634}
