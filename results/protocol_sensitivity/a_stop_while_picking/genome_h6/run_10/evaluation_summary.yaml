# post-evaluation of results/experiment_a_powered/genome_h6/run_10/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_10/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.00809282077352804, sd: 0.0035697324020310395, median: 0.008652754853176976, min: -0.003920957624967495, max: 0.013485428985118765}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.00809282077352804, sd: 0.0035697324020310395, median: 0.008652754853176976, min: -0.003920957624967495, max: 0.013485428985118765}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.1314233127765783, sd: 4.463264492478967e-15, median: 2.1314233127765827, min: 2.1314233127765827, max: 2.1314233127765827}
mean_opening_deg: {mean: 23.44525950017946, sd: 3.5706115939831735e-14, median: 23.445259500179496, min: 23.445259500179496, max: 23.445259500179496}
