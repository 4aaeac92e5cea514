# post-evaluation of results/experiment_a_powered/dynamic_h3/run_10/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_10/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00809282077352804, sd: 0.0035697324020310395, median: 0.008652754853176976, min: -0.003920957624967495, max: 0.013485428985118765}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00809282077352804, sd: 0.0035697324020310395, median: 0.008652754853176976, min: -0.003920957624967495, max: 0.013485428985118765}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.838186817089857, sd: 0.09839219862532746, median: 2.799166637830329, min: 2.7051190429440966, max: 2.9989616701793445}
mean_opening_deg: {mean: 30.1251837538038, sd: 20.725688516954648, median: 20.940948813046298, min: 5.930780435109054, max: 75.00737840677522}
