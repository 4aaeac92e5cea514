# post-evaluation of results/experiment_a_powered/dynamic_h3/run_9/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_9/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.017155881459882, sd: 4.388650804024006, median: 23.008816612184468, min: 7.994353969775496, max: 34.00877144798201}
preys: {mean: 23.01, sd: 4.3866072575879445, median: 23, min: 8, max: 34}
bootstrap: {mean: 0.007192861459873036, sd: 0.002675427262979486, median: 0.008086223989815683, min: -0.007348812645920736, max: 0.009782906992284322}
collision_penalty: {mean: 3.698000000000001e-05, sd: 9.225447677402156e-05, median: 0, min: 0, max: 0.000423}
collision_steps: {mean: 36.98, sd: 92.25447677402164, median: 0, min: 0, max: 423}
mean_range: {mean: 2.8333335586872663, sd: 0.11884274339811964, median: 2.874784772635534, min: 2.381447876800287, max: 2.9638301638432876}
mean_opening_deg: {mean: 75.63854752072922, sd: 5.705338709449318, median: 76.85652750580556, min: 38.402732903118775, max: 81.82479598413252}
