# post-evaluation of results/experiment_a_powered/dynamic_h3/run_18/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_18/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 25.43673751326557, sd: 4.679072405757889, median: 26.008945338131632, min: 9.992505722851046, max: 34.01027056761713}
preys: {mean: 25.43, sd: 4.675867553057655, median: 26, min: 10, max: 34}
bootstrap: {mean: 0.006743953265569558, sd: 0.0036938937613447613, median: 0.008091567856238102, min: -0.007494277148954649, max: 0.010270567617125326}
collision_penalty: {mean: 6.44e-06, sd: 4.530933411092859e-05, median: 0, min: 0, max: 0.00039099999999999996}
collision_steps: {mean: 6.44, sd: 45.30933411092859, median: 0, min: 0, max: 391}
mean_range: {mean: 2.100816106857599, sd: 0.15178066516884245, median: 2.066275964888894, min: 1.8819776500023397, max: 2.6493911947202666}
mean_opening_deg: {mean: 41.98799531697412, sd: 6.523408849857346, median: 39.55136948748668, min: 34.92690252049485, max: 68.32548918374538}
