# post-evaluation of results/experiment_a_powered/genome_h6/run_10/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_10/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 18.144010257993077, sd: 5.419940446727381, median: 20.000856104124495, min: 3.993777864039964, max: 27.00891285313125}
preys: {mean: 18.14, sd: 5.416062903414009, median: 20, min: 4, max: 27}
bootstrap: {mean: 0.00416391799307458, sd: 0.004377369641191205, median: 0.00610336805189481, min: -0.008203063593631056, max: 0.008976961163742374}
collision_penalty: {mean: 0.00015366, sd: 0.00033436752355466703, median: 0, min: 0, max: 0.0016619999999999998}
collision_steps: {mean: 153.66, sd: 334.36752355466734, median: 0, min: 0, max: 1662}
mean_range: {mean: 2.1314233127765783, sd: 4.463264492478967e-15, median: 2.1314233127765827, min: 2.1314233127765827, max: 2.1314233127765827}
mean_opening_deg: {mean: 23.44525950017946, sd: 3.5706115939831735e-14, median: 23.445259500179496, min: 23.445259500179496, max: 23.445259500179496}
