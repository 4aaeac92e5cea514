# post-evaluation of runs/replication/pilot_a_output_accumulation/dynamic_h3/run_4/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/dynamic_h3/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.396890417090866, sd: 4.841728478107513, median: 24.507835210540897, min: 7.9948087644805, max: 32.009258312962494}
preys: {mean: 23.39, sd: 4.838596924938076, median: 24.5, min: 8, max: 32}
bootstrap: {mean: 0.006890557090861632, sd: 0.003985301717216912, median: 0.008253801209782244, min: -0.010187265288915026, max: 0.010388724978081193}
collision_penalty: {mean: 1.4e-07, sd: 1.1372481406154645e-06, median: 0, min: 0, max: 1.1e-05}
collision_steps: {mean: 0.14, sd: 1.137248140615465, median: 0, min: 0, max: 11}
mean_range: {mean: 2.792493619078511, sd: 0.009863575124152235, median: 2.796103746313813, min: 2.7639659266737264, max: 2.806065855546343}
mean_opening_deg: {mean: 44.43511257016171, sd: 5.413205015440841, median: 42.26433016698781, min: 37.440866073178576, max: 63.27794642571422}
