# post-evaluation of results/experiment_a_powered/dynamic_h3/run_1/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_1/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.676741251402554, sd: 4.52046200615723, median: 24.008034750440167, min: 8.991344876387744, max: 32.00985169219874}
preys: {mean: 23.67, sd: 4.517206162569018, median: 24, min: 9, max: 32}
bootstrap: {mean: 0.006741941402559103, sd: 0.004110398038783742, median: 0.008068612399469372, min: -0.01656173280140916, max: 0.009851692198734444}
collision_penalty: {mean: 6.9e-07, sd: 6.900000000000019e-06, median: 0, min: 0, max: 6.9e-05}
collision_steps: {mean: 0.69, sd: 6.899999999999994, median: 0, min: 0, max: 69}
mean_range: {mean: 2.976526244341232, sd: 0.004555175012712322, median: 2.9763690708512716, min: 2.9537780398066666, max: 2.9878567295090845}
mean_opening_deg: {mean: 35.423519527046416, sd: 7.615859822845837, median: 33.559055871707216, min: 26.970854029211974, max: 66.18640325997484}
