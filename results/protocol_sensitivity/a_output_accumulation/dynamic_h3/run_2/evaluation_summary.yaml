# post-evaluation of results/experiment_a_powered/dynamic_h3/run_2/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 24.15757757332688, sd: 4.111502251037637, median: 24.008236357845284, min: 14.003131614414427, max: 37.00965029871805}
preys: {mean: 24.15, sd: 4.110530944593976, median: 24, min: 14, max: 37}
bootstrap: {mean: 0.007577573326873961, sd: 0.0012904516916278793, median: 0.0077814438049466795, min: 0.0031316144144272265, max: 0.009650298718048383}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.284897567582913, sd: 0.04713042414818663, median: 2.2840504520171523, min: 2.1764990012701304, max: 2.4057557523342954}
mean_opening_deg: {mean: 89.99664744232592, sd: 0.00017130273165602225, median: 89.99664033357604, min: 89.99622475347444, max: 89.99699815154678}
